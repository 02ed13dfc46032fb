// Barrier benchmark (issues 9, 18): the default shell (barrier under the height ceiling of
// spec §10) beside the barrier without a ceiling (R = inf), Poisson with prevention (the valid
// Poisson shell, spec §5) and plain Poisson (energy reading, no prevention), in the same run, on
// bunny 10k, bunny 30k, gargoyle 10k, tweety Loop-subdivided to ~12k vertices and camelhead 11k
// (or the meshes given), at 10% and 2% of the bounding-box diagonal: L2n and Linf (intrinsic
// texture space, spec §6), largest and mean offset / h (spec §10), inverted tets,
// self-intersections (exact detection, spec §5), iterations, time and time / plain Poisson.
// The default's descent starts from the valid Poisson shell when its energy is the lower start
// (tagged), else from the thin extrusion. Checks: the default stays under its ceiling and its L2n is at most the valid Poisson's, at a
// mean offset at least as large; time ratios (default <= 30x plain Poisson, valid Poisson <= 10x)
// are printed beside the goals (10x, 5x). Timings are one process: run it on a quiet machine.
// Needs ../shared/data/meshes unless meshes are given.
// Usage: bench_barrier [--quick] [--loop N] [--heights F,F...] [--no-free] [MESH...]   (--quick: bunny 10k
// only; --heights: fractions of the diagonal, default 0.1,0.02; --no-free: without the R = inf row)
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <limits>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "core/shell/height_ceiling.h"
#include "core/mesh/loop_subdivision.h"
#include "core/shell/prism_split.h"
#include "core/generation/shell_generation.h"
#include "core/validity/shell_intersections.h"
#include "core/stretch/tet_stretch.h"
#include "core/texture/texture_space.h"
#include "readers/read_mesh.h"

using namespace shellmaps;

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

std::string mesh_path(const char* name) { return (std::filesystem::path(SHELLMAPS_SHARED_MESHES) / name).string(); }

struct Row {
  double l2n = 0, linf = 0, offset = 0, max_offset = 0, seconds = 0;
  long long inverted = 0;
  int self = 0, iterations = 0;
  bool ok = false, from_poisson = false;
};

Row measure(const Shell& s, const Eigen::VectorXd& h, double seconds, int iterations) {
  Row r;
  const GlobalStretch g = global_stretch(s);
  r.l2n = g.l2;
  r.linf = g.linf;
  r.inverted = g.inverted;
  const OffsetPerHeight oh = offset_per_height(s, h);
  r.offset = oh.mean;
  r.max_offset = oh.max;
  const ShellIntersections f = detect_shell_intersections(s, 2);
  r.self = f.offset_self_intersections() + f.offset_base_intersections() + static_cast<int>(f.degenerate_faces.size());
  r.seconds = seconds;
  r.iterations = iterations;
  r.ok = true;
  return r;
}

void print(const char* mesh, double frac, const char* method, const Row& r, double plain_seconds) {
  std::printf("  %-12s %4.0f%%  %-13s L2n %.4f  Linf %7.3f  max %.3fh  mean %.3fh  inverted %6lld  self-int %5d  "
              "iters %3d  %7.3fs  %6.1fx  %s%s\n",
              mesh, 100 * frac, method, r.l2n, r.linf, r.max_offset, r.offset, r.inverted, r.self, r.iterations,
              r.seconds, plain_seconds > 0 ? r.seconds / plain_seconds : 0.0,
              r.inverted == 0 && r.self == 0 ? "valid" : "INVALID", r.from_poisson ? "  (descent from the valid Poisson shell)" : "");
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false, free_row = true;
  int loop = 0;
  std::vector<double> heights = {0.10, 0.02};
  struct Input {
    std::string label, file;
    int loop;
  };
  std::vector<Input> inputs;
  for (int a = 1; a < argc; ++a) {
    if (std::strcmp(argv[a], "--quick") == 0) quick = true;
    else if (std::strcmp(argv[a], "--loop") == 0 && a + 1 < argc) loop = std::atoi(argv[++a]);
    else if (std::strcmp(argv[a], "--no-free") == 0) free_row = false;
    else if (std::strcmp(argv[a], "--heights") == 0 && a + 1 < argc) {
      heights.clear();
      for (char* t = std::strtok(argv[++a], ","); t; t = std::strtok(nullptr, ",")) heights.push_back(std::atof(t));
    } else if (argv[a][0] != '-') inputs.push_back({std::filesystem::path(argv[a]).stem().string(), argv[a], -1});
    else {
      std::fprintf(stderr, "usage: bench_barrier [--quick] [--loop N] [--heights F,F...] [--no-free] [MESH...]\n");
      return 2;
    }
  }
  for (Input& in : inputs) in.loop = loop;
  if (inputs.empty()) {
    inputs = {{"bunny10k", mesh_path("bunny_closed_10k_decimated.obj"), 0},
              {"bunny30k", mesh_path("bunny_closed_30k.obj"), 0},
              {"gargoyle10k", mesh_path("gargoyle_10k.off"), 0},
              {"tweety-loop", mesh_path("tweety_192.off"), 3},
              {"camelhead", mesh_path("camelhead_11k.off"), 0}};
    if (quick) inputs.resize(1);
  }
  std::printf("bench_barrier: default = barrier under the ceiling R = 1; barrier-free = R = inf; "
              "poisson-valid = prevention on; poisson = plain (the time ratios' baseline)\n");
  int failures = 0;
  for (const Input& in : inputs) {
    TriMesh mesh;
    const Status st = read_mesh(in.file, mesh);
    if (!st.ok()) {
      std::printf("bench_barrier: %s not available (%s), skipped\n", in.file.c_str(), st.message.c_str());
      continue;
    }
    if (in.loop > 0) mesh = loop_subdivide(mesh, in.loop);
    std::printf("%s: %d vertices, %d faces\n", in.label.c_str(), mesh.num_vertices(), mesh.num_faces());
    for (double frac : heights) {
      enum { Plain, Valid, Default, Free, Count };
      Row rows[Count];
      const char* names[Count] = {"poisson", "poisson-valid", "default", "barrier-free"};
      for (int m = 0; m < Count; ++m) {
        if (m == Free && !free_row) continue;
        ShellOptions o;
        o.height = frac;
        o.method = m == Plain || m == Valid ? OffsetMethod::Poisson : OffsetMethod::Barrier;
        o.prevent_intersections = m == Valid;
        if (m == Free) o.max_height_ratio = std::numeric_limits<double>::infinity();
        // Plain Poisson, the ratios' baseline, is short: the fastest of three runs, so that one
        // slow run on a busy machine does not shrink every ratio (the others run once).
        double secs = std::numeric_limits<double>::infinity();
        ShellResult r;
        for (int rep = 0; rep < (m == Plain ? 3 : 1); ++rep) {
          const double t0 = now();
          r = generate_shell(mesh, o);
          secs = std::min(secs, now() - t0);
        }
        if (!r.status.ok()) {
          std::printf("  %-12s %4.0f%%  %-13s FAILED: %s\n", in.label.c_str(), 100 * frac, names[m],
                      r.status.message.c_str());
          ++failures;
          continue;
        }
        rows[m] = measure(r.shell, r.requested_vertex_height, secs, m == Valid ? r.prevention_iterations : r.iterations);
        rows[m].from_poisson = r.barrier_from_poisson;
        print(in.label.c_str(), frac, names[m], rows[m], rows[Plain].seconds);
      }
      if (rows[Valid].ok && rows[Default].ok && rows[Plain].ok) {
        const Row &d = rows[Default], &v = rows[Valid];
        const bool must = d.inverted == 0 && d.self == 0 && d.max_offset <= 1 + 1e-6 && d.l2n <= v.l2n &&
                          d.offset >= v.offset && d.seconds <= 30 * rows[Plain].seconds &&
                          v.seconds <= 10 * rows[Plain].seconds;
        std::printf("  %-12s %4.0f%%  default/poisson-valid: L2n %.4f, mean offset %.3f; time / plain: default %.1fx "
                    "(goal 10, must 30), poisson-valid %.1fx (goal 5, must 10)  -> must %s\n",
                    in.label.c_str(), 100 * frac, d.l2n / v.l2n, d.offset / v.offset, d.seconds / rows[Plain].seconds,
                    v.seconds / rows[Plain].seconds, must ? "met" : "NOT met");
        if (!must) ++failures;
      }
    }
  }
  std::printf("bench_barrier: %d failures of the must-criteria\n", failures);
  return 0;
}
