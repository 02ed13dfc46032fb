// Benchmark of the tetrahedron stretch (issue 4, spec §6): tets per second of
// compute_tet_stretch + stretch_sums on 1 and 2 threads (ratio 2/1), and the per-tet closed
// form against a baseline in the same process: Eigen::JacobiSVD of J per tet, one thread.
// Shells: the k = 4 shell of the closed 30k bunny (Poisson offset, h = 10% of the diagonal)
// and of a Loop-subdivided bunny near 1M vertices (normal offset, to keep generation short;
// the stretch cost does not depend on the method). Not a test: prints figures only.
//
// usage: bench_stretch [mesh.obj] [loop_levels (default 3 on the 10k bunny)] [--skip-big]
#include <Eigen/Dense>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "core/mesh/loop_subdivision.h"
#include "core/generation/shell_generation.h"
#include "core/stretch/tet_stretch.h"
#include "readers/read_mesh.h"

using namespace shellmaps;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Best of `reps` runs of the full stretch evaluation, in seconds.
double time_stretch(const Shell& s, int threads, int reps, GlobalStretch* g) {
  double best = 1e300;
  for (int r = 0; r < reps; ++r) {
    const double t0 = now();
    const TetStretch st = compute_tet_stretch(s, {}, threads);
    const StretchSums sums = stretch_sums(st, threads);
    best = std::min(best, now() - t0);
    if (g) *g = finalize_stretch(sums);
  }
  return best;
}

// Baseline: J = Q P^-1 and Eigen::JacobiSVD per tet, one thread.
double time_jacobi_svd(const Shell& s, double* checksum) {
  const double t0 = now();
  double acc = 0;
  for (int t = 0; t < s.num_tets(); ++t) {
    Eigen::Matrix3d P, Q;
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        P(k, j) = s.texture_corners(t, 3 * (j + 1) + k) - s.texture_corners(t, k);
        Q(k, j) = s.X(s.T(t, j + 1), k) - s.X(s.T(t, 0), k);
      }
    const Eigen::Matrix3d J = Q * P.inverse();
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(J);
    acc += svd.singularValues()[0];
  }
  *checksum = acc;
  return now() - t0;
}

void bench(const Shell& s, const char* label, bool baseline) {
  const double tets = s.num_tets();
  GlobalStretch g1, g2;
  const int reps = tets > 5e6 ? 3 : 7;
  time_stretch(s, 2, 1, nullptr);  // warm up (page in the arrays)
  const double t1 = time_stretch(s, 1, reps, &g1);
  const double t2 = time_stretch(s, 2, reps, &g2);
  std::printf("%s: %.0f tets; 1 thread %.3f s = %.2f M tets/s; 2 threads %.3f s = %.2f M tets/s; ratio %.2f\n",
              label, tets, t1, tets / t1 / 1e6, t2, tets / t2 / 1e6, t1 / t2);
  std::printf("%s: L2n %.6f L2 raw %.6f Linf %.6f inverted %lld; 1 vs 2 threads bit-identical: %s\n", label, g1.l2,
              g1.l2_raw, g1.linf, g1.inverted,
              std::memcmp(&g1.l2, &g2.l2, sizeof(double)) == 0 && g1.inverted == g2.inverted ? "yes" : "NO");
  if (baseline) {
    double cs = 0;
    const double tb = time_jacobi_svd(s, &cs);
    std::printf("%s: baseline JacobiSVD per tet (1 thread) %.3f s = %.2f M tets/s; closed form speed-up %.1fx "
                "(checksum %.6g)\n",
                label, tb, tets / tb / 1e6, tb / t1, cs);
  }
  std::fflush(stdout);
}

bool make_shell(const TriMesh& m, OffsetMethod method, Shell& out, const char* label) {
  ShellOptions o;
  o.method = method;
  o.height = 0.1;
  o.layers = 4;
  const double t0 = now();
  ShellResult r = generate_shell(m, o);
  if (!r.status.ok()) {
    std::printf("%s: generation (%s) failed: %s\n", label, to_string(method), r.status.message.c_str());
    return false;
  }
  std::printf("%s: %d vertices, %s shell k = 4 generated in %.1f s\n", label, m.num_vertices(), to_string(method),
              now() - t0);
  out = std::move(r.shell);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string path = std::string(SHELLMAPS_SHARED_MESHES) + "/bunny_closed_30k.obj";
  std::string big_path = std::string(SHELLMAPS_SHARED_MESHES) + "/bunny_closed_10k_decimated.obj";
  int levels = 3;
  bool skip_big = false;
  int pos = 0;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--skip-big") == 0) skip_big = true;
    else if (pos++ == 0) path = argv[i];
    else levels = std::atoi(argv[i]);
  }
  TriMesh mesh;
  Status s = read_mesh(path, mesh);
  if (!s.ok()) {
    std::printf("cannot read %s: %s\n", path.c_str(), s.message.c_str());
    return 1;
  }
  Shell shell;
  if (make_shell(mesh, OffsetMethod::Poisson, shell, "bunny30k") ||
      make_shell(mesh, OffsetMethod::Normal, shell, "bunny30k"))
    bench(shell, "bunny30k k=4", true);
  if (skip_big) return 0;
  TriMesh base;
  s = read_mesh(big_path, base);
  if (!s.ok()) {
    std::printf("cannot read %s: %s\n", big_path.c_str(), s.message.c_str());
    return 1;
  }
  const TriMesh big = loop_subdivide(base, levels, &s);
  if (!s.ok()) {
    std::printf("Loop subdivision failed: %s\n", s.message.c_str());
    return 1;
  }
  Shell big_shell;
  if (make_shell(big, OffsetMethod::Normal, big_shell, "bunny-loop")) {
    shell = Shell();
    bench(big_shell, "bunny-loop k=4", false);
  }
  return 0;
}
