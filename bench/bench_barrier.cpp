// Barrier benchmark (issue 9): the barrier method side by side with plain Poisson (energy
// reading, no prevention) and the normal offset in the same run, on bunny 10k, bunny 30k,
// gargoyle 10k, tweety Loop-subdivided to ~12k vertices and camelhead 11k, at 10% and 2% of
// the bounding-box diagonal: L2n and Linf (intrinsic texture space, spec §6), mean offset / h,
// inverted tets, self-intersections (exact detection, spec §5), iterations, time, and the
// barrier's L2n and time as ratios to Poisson's. The barrier runs its default two stages (ARAP
// warm start, then the Stretch energy); the row arap-only is the warm-start energy alone.
// Needs ../shared/data/meshes.
// Usage: bench_barrier [--quick]   (--quick: bunny 10k only)
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "core/loop_subdivision.h"
#include "core/prism_split.h"
#include "core/shell_generation.h"
#include "core/shell_intersections.h"
#include "core/tet_stretch.h"
#include "core/texture_space.h"
#include "readers/read_mesh.h"

using namespace shellmaps;

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

std::string mesh_path(const char* name) { return (std::filesystem::path(SHELLMAPS_SHARED_MESHES) / name).string(); }

double mean_offset_over_h(const Shell& s, const Eigen::VectorXd& requested) {
  const int n = s.base_vertices;
  double sum = 0;
  for (int i = 0; i < n; ++i) sum += (s.X.row(s.layers * n + i) - s.X.row(i)).norm() / requested[i];
  return n ? sum / n : 0;
}

struct Row {
  double l2n = 0, linf = 0, offset = 0, seconds = 0;
  long long inverted = 0;
  int self = 0, iterations = 0;
  bool ok = false;
};

Row measure(const Shell& s, const Eigen::VectorXd& h, double seconds, int iterations) {
  Row r;
  const GlobalStretch g = finalize_stretch(stretch_sums(compute_tet_stretch(s)));
  r.l2n = g.l2;
  r.linf = g.linf;
  r.inverted = g.inverted;
  r.offset = mean_offset_over_h(s, h);
  const ShellIntersections f = detect_shell_intersections(s, 2);
  r.self = f.offset_self_intersections() + f.offset_base_intersections() + static_cast<int>(f.degenerate_faces.size());
  r.seconds = seconds;
  r.iterations = iterations;
  r.ok = true;
  return r;
}

void print(const char* mesh, double frac, const char* method, const Row& r) {
  std::printf("  %-12s %4.0f%%  %-9s L2n %.4f  Linf %7.3f  offset %.3fh  inverted %6lld  self-int %5d  iters %3d  %7.3fs  %s\n",
              mesh, 100 * frac, method, r.l2n, r.linf, r.offset, r.inverted, r.self, r.iterations, r.seconds,
              r.inverted == 0 && r.self == 0 ? "valid" : "INVALID");
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  for (int a = 1; a < argc; ++a) {
    if (std::strcmp(argv[a], "--quick") == 0) quick = true;
    else {
      std::fprintf(stderr, "usage: bench_barrier [--quick]\n");
      return 2;
    }
  }
  struct Input {
    const char* label;
    const char* file;
    int loop;
  };
  std::vector<Input> inputs = {{"bunny10k", "bunny_closed_10k_decimated.obj", 0},
                               {"bunny30k", "bunny_closed_30k.obj", 0},
                               {"gargoyle10k", "gargoyle_10k.off", 0},
                               {"tweety-loop", "tweety_192.off", 3},
                               {"camelhead", "camelhead_11k.off", 0}};
  if (quick) inputs.resize(1);
  std::printf("bench_barrier: poisson = energy reading without prevention; barrier = ARAP then Stretch\n");
  int failures = 0;
  for (const Input& in : inputs) {
    TriMesh mesh;
    const Status st = read_mesh(mesh_path(in.file), mesh);
    if (!st.ok()) {
      std::printf("bench_barrier: %s not available (%s), skipped\n", in.file, st.message.c_str());
      continue;
    }
    if (in.loop > 0) mesh = loop_subdivide(mesh, in.loop);
    std::printf("%s: %d vertices, %d faces\n", in.label, mesh.num_vertices(), mesh.num_faces());
    for (double frac : {0.10, 0.02}) {
      ShellOptions o;
      o.height = frac;
      Row rows[4];
      const char* names[4] = {"normal", "poisson", "barrier", "arap-only"};
      const OffsetMethod methods[4] = {OffsetMethod::Normal, OffsetMethod::Poisson, OffsetMethod::Barrier,
                                       OffsetMethod::Barrier};
      for (int m = 0; m < 4; ++m) {
        o.method = methods[m];
        o.barrier_stretch_refinement = m != 3;  // the last row: the warm-start energy alone
        const double t0 = now();
        const ShellResult r = generate_shell(mesh, o);
        const double secs = now() - t0;
        if (!r.status.ok()) {
          std::printf("  %-12s %4.0f%%  %-9s FAILED: %s\n", in.label, 100 * frac, names[m], r.status.message.c_str());
          ++failures;
          continue;
        }
        rows[m] = measure(r.shell, r.vertex_height, secs, r.iterations);
        print(in.label, frac, names[m], rows[m]);
      }
      if (rows[1].ok && rows[2].ok) {
        const bool must = rows[2].inverted == 0 && rows[2].self == 0 && rows[2].l2n < rows[1].l2n &&
                          rows[2].offset > rows[1].offset;
        std::printf("  %-12s %4.0f%%  barrier/poisson: L2n ratio %.4f, offset ratio %.3f, time ratio %.2f  -> must %s\n",
                    in.label, 100 * frac, rows[2].l2n / rows[1].l2n, rows[2].offset / rows[1].offset,
                    rows[2].seconds / rows[1].seconds, must ? "met" : "NOT met");
        if (!must) ++failures;
      }
    }
  }
  std::printf("bench_barrier: %d failures of the must-criteria\n", failures);
  return 0;
}
