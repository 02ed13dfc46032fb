// Validity benchmark (spec §5): detection time on the bunny 30k Poisson offset (target
// < 0.5 s on 2 cores; ratio against 1 thread and against the offset solve measured here),
// and prevention per method for bunny 10k, bunny 30k, gargoyle 10k at 10% and 2% of the
// bounding-box diagonal: iterations, time, mean offset / h, share of faces at full height,
// L2n after prevention (core/stretch/tet_stretch.h), valid. Needs ../shared/data/meshes.
// Usage: bench_validity [--quick]   (--quick: bunny 10k only)
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "core/generation/intersection_prevention.h"
#include "core/generation/shell_generation.h"
#include "core/stretch/tet_stretch.h"
#include "readers/read_mesh.h"

using namespace shellmaps;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string mesh_path(const char* name) { return (std::filesystem::path(SHELLMAPS_SHARED_MESHES) / name).string(); }

// Mean over base vertices of |x_(k,i) - v_i| / h_i (requested h_i).
double mean_offset_over_h(const Shell& s, const Eigen::VectorXd& requested) {
  const int n = s.base_vertices;
  double sum = 0;
  for (int i = 0; i < n; ++i) sum += (s.X.row(s.layers * n + i) - s.X.row(i)).norm() / requested[i];
  return n ? sum / n : 0;
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  TriMesh bunny30;
  if (!read_mesh(mesh_path("bunny_closed_30k.obj"), bunny30).ok()) {
    std::printf("bench_validity: ../shared/data/meshes not available, nothing to measure\n");
    return 0;
  }
  // 1. Detection time on the bunny 30k offset (Poisson, 10%).
  if (!quick) {
    ShellOptions o;
    o.height = 0.1;
    double t = now();
    const ShellResult r = generate_shell(bunny30, o);
    const double t_solve = now() - t;
    if (!r.status.ok()) {
      std::printf("generate_shell failed: %s\n", r.status.message.c_str());
      return 1;
    }
    double best1 = 1e9, best2 = 1e9;
    ShellIntersections d;
    for (int rep = 0; rep < 3; ++rep) {
      t = now();
      d = detect_shell_intersections(r.shell, 1);
      best1 = std::min(best1, now() - t);
      t = now();
      d = detect_shell_intersections(r.shell, 2);
      best2 = std::min(best2, now() - t);
    }
    std::printf("detection, bunny 30k (F=%d) Poisson 10%%: %.3f s on 2 threads (target < 0.5 s), %.3f s on 1 "
                "(speed-up %.2f), %d candidate pairs; Poisson solve %.3f s (detection / solve %.2f)\n",
                bunny30.num_faces(), best2, best1, best1 / best2, d.candidate_pairs, t_solve, best2 / t_solve);
    std::printf("  findings: %d offset-offset pairs, %d offset-base pairs, %d inverted tets, %zu degenerate faces\n",
                d.offset_self_intersections(), d.offset_base_intersections(), d.num_inverted_tets(),
                d.degenerate_faces.size());
  }
  // 2. Prevention per method.
  struct M {
    const char* label;
    const char* file;
  };
  const M meshes[] = {{"bunny 10k", "bunny_closed_10k_decimated.obj"},
                      {"bunny 30k", "bunny_closed_30k.obj"},
                      {"gargoyle 10k", "gargoyle_10k.off"}};
  std::printf("\n%-13s %-5s %-18s %5s %8s %9s %9s %8s %8s %6s  %s\n", "mesh", "h", "method", "iters", "time s",
              "initial", "mean/h", "full", "L2n", "valid", "stop");
  for (const M& m : meshes) {
    if (quick && std::strcmp(m.label, "bunny 10k") != 0) continue;
    TriMesh mesh;
    Status st = read_mesh(mesh_path(m.file), mesh);
    if (!st.ok()) {
      std::printf("%s: %s\n", m.label, st.message.c_str());
      continue;
    }
    for (double h : {0.1, 0.02})
      for (OffsetMethod method :
           {OffsetMethod::Poisson, OffsetMethod::PoissonLsq, OffsetMethod::Normal, OffsetMethod::DistanceGradient}) {
        ShellOptions o;
        o.method = method;
        o.height = h;
        o.prevention.max_seconds = 120;
        const double t = now();
        const PreventionResult p = generate_valid_shell(mesh, o);
        const double secs = now() - t;
        if (!p.result.status.ok() && p.result.shell.num_tets() == 0) {
          std::printf("%-13s %-5.2f %-18s %5d %8.2f  failed: %s\n", m.label, h, to_string(method), p.iterations, secs,
                      p.result.status.message.c_str());
          continue;
        }
        const TetStretch ts = compute_tet_stretch(p.result.shell);
        const GlobalStretch g = finalize_stretch(stretch_sums(ts));
        const int initial = p.initial.offset_self_intersections() + p.initial.offset_base_intersections() +
                            p.initial.num_inverted_tets();
        std::printf("%-13s %-5.2f %-18s %5d %8.2f %9d %9.4f %8.4f %8.4f %6s  %s\n", m.label, h, to_string(method),
                    p.iterations, secs, initial, mean_offset_over_h(p.result.shell, p.achieved.vertex.cwiseQuotient(p.achieved.vertex_fraction)),
                    p.achieved.full_height_face_share, g.l2, p.final_check.valid() ? "yes" : "NO",
                    p.stop_reason.c_str());
        std::fflush(stdout);
      }
  }
  return 0;
}
