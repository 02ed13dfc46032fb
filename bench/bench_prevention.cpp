// Prevention benchmark (issue 18, item 3): Poisson with self-intersection prevention (spec §5)
// against plain Poisson (no prevention) of the same mesh in the same process, on bunny 10k,
// bunny 30k, gargoyle 10k (../shared/data/meshes, skipped when absent) and the built-in blob,
// at 10% and 2% of the bounding-box diagonal (and 5% for the blob): rounds (offset solves) in all
// and up to the first valid shell (the lowering; the rest raised it) with its mean fraction, why
// the loop stopped, mean / min achieved height fraction, L2n and Linf (spec §6), validity by a
// fresh exact detection and the ceiling, the wall and CPU time ratios to plain Poisson (goal 5x,
// must 10x). Plain Poisson is timed before and after the prevention run and the mean taken.
// Timings are one process: run it on a quiet machine.
// Usage: bench_prevention [--quick] [--hold H] [MESH...]   (--quick: bunny 10k and the blob only;
// --hold: PreventionOptions::hold, default its default; 0 lowers through the heights alone)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "core/generation/intersection_prevention.h"
#include "core/generation/shell_generation.h"
#include "core/mesh/procedural_meshes.h"
#include "core/shell/height_ceiling.h"
#include "core/stretch/tet_stretch.h"
#include "core/validity/shell_intersections.h"
#include "readers/read_mesh.h"

using namespace shellmaps;

namespace {

double wall() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
double cpu() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

std::string mesh_path(const char* name) { return (std::filesystem::path(SHELLMAPS_SHARED_MESHES) / name).string(); }

struct Timed {
  double wall = 0, cpu = 0;
};

Timed plain_poisson(const TriMesh& mesh, double frac) {
  ShellOptions o;
  o.height = frac;
  o.method = OffsetMethod::Poisson;
  o.prevent_intersections = false;
  const double w = wall(), c = cpu();
  const ShellResult r = generate_shell(mesh, o);
  Timed t{wall() - w, cpu() - c};
  if (!r.status.ok()) std::printf("  plain poisson FAILED: %s\n", r.status.message.c_str());
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  double hold = PreventionOptions{}.hold;
  struct Input {
    std::string label, file;
    std::vector<double> fractions;
  };
  std::vector<Input> inputs;
  for (int a = 1; a < argc; ++a) {
    if (std::strcmp(argv[a], "--quick") == 0) quick = true;
    else if (std::strcmp(argv[a], "--hold") == 0 && a + 1 < argc) hold = std::atof(argv[++a]);
    else if (argv[a][0] != '-') inputs.push_back({std::filesystem::path(argv[a]).stem().string(), argv[a], {0.10, 0.02}});
    else {
      std::fprintf(stderr, "usage: bench_prevention [--quick] [--hold H] [MESH...]\n");
      return 2;
    }
  }
  if (inputs.empty()) {
    inputs = {{"bunny10k", mesh_path("bunny_closed_10k_decimated.obj"), {0.10, 0.02}},
              {"blob", "", {0.10, 0.05, 0.02}},
              {"bunny30k", mesh_path("bunny_closed_30k.obj"), {0.10, 0.02}},
              {"gargoyle10k", mesh_path("gargoyle_10k.off"), {0.10, 0.02}}};
    if (quick) inputs.resize(2);
  }
  std::printf("bench_prevention: poisson-valid (prevention on, spec §5, hold %g) / plain poisson, same process\n", hold);
  int failures = 0;
  for (const Input& in : inputs) {
    TriMesh mesh;
    if (in.file.empty()) {
      mesh = make_named_mesh(in.label);
    } else {
      const Status st = read_mesh(in.file, mesh);
      if (!st.ok()) {
        std::printf("bench_prevention: %s not available (%s), skipped\n", in.file.c_str(), st.message.c_str());
        continue;
      }
    }
    std::printf("%s: %d vertices, %d faces\n", in.label.c_str(), mesh.num_vertices(), mesh.num_faces());
    for (double frac : in.fractions) {
      const Timed before = plain_poisson(mesh, frac);
      ShellOptions o;
      o.height = frac;
      o.method = OffsetMethod::Poisson;
      o.prevention.hold = hold;
      const double w = wall(), c = cpu();
      const PreventionResult p = generate_valid_shell(mesh, o);
      const Timed valid{wall() - w, cpu() - c};
      const Timed after = plain_poisson(mesh, frac);
      const double plain_wall = 0.5 * (before.wall + after.wall), plain_cpu = 0.5 * (before.cpu + after.cpu);
      if (!p.result.status.ok()) {
        std::printf("  %-12s %4.0f%%  FAILED: %s\n", in.label.c_str(), 100 * frac, p.result.status.message.c_str());
        ++failures;
        continue;
      }
      // Independent checks of the returned shell: a fresh detection, and the ceiling.
      const ShellIntersections fresh = detect_shell_intersections(p.result.shell, 2);
      const OffsetPerHeight oh = offset_per_height(p.result.shell, p.result.requested_vertex_height);
      const bool valid_shell = fresh.valid() && oh.max <= 1 + 1e-6;
      const GlobalStretch g = global_stretch(p.result.shell);
      const double ratio_wall = valid.wall / plain_wall, ratio_cpu = valid.cpu / plain_cpu;
      std::printf("  %-12s %4.0f%%  rounds %3d  (%s; first valid %d at %.4f)  mean frac %.4f  min frac %.5f  L2n %.4f  "
                  "Linf %7.3f  %s  solve %.2fs  detect %.2fs  prevention %.2fs wall  plain %.3fs  ratio wall %5.1fx  cpu %5.1fx\n",
                  in.label.c_str(), 100 * frac, p.iterations, p.stop_reason.c_str(), p.first_valid_iteration,
                  p.first_valid_mean_fraction, p.achieved.mean_fraction,
                  p.achieved.min_fraction, g.l2, g.linf, valid_shell ? "valid" : "INVALID", p.solve_seconds, p.detect_seconds,
                  valid.wall, plain_wall, ratio_wall, ratio_cpu);
      if (!valid_shell || ratio_wall > 10) ++failures;
    }
  }
  std::printf("bench_prevention: %d failures (invalid, or over 10x plain Poisson by wall time)\n", failures);
  return 0;
}
