// Benchmark of point location and the shell map (issue 7, spec §8): on the shell of the
// closed 10k bunny (Poisson offset, h = 10% of the diagonal, intrinsic texture space) it
// prints the index build time, the throughput (points/s) of 1M points located in the shell
// tets (inverse map) and mapped texture -> shell (forward map) on 1 and 2 threads, and the
// ratio against a brute-force search (every tet, same rule) on a subset in the same process,
// with the agreement count. Not a test: prints figures only.
//
// usage: bench_point_location [mesh] [points (default 1000000)] [layers (default 1)]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "core/geometry/point_location.h"
#include "core/generation/shell_generation.h"
#include "core/mapping/shell_map.h"
#include "readers/read_mesh.h"

using namespace shellmaps;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// n points uniformly in random tets of C (a tet chosen with probability ~ its volume would be
// "uniform in the shell"; equal probability per tet stresses thin tets as much as big ones).
MatrixX3d points_in_tets(const MatrixX12d& C, long long n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<long long> pick(0, C.rows() - 1);
  std::gamma_distribution<double> g(1.0, 1.0);
  MatrixX3d P(n, 3);
  for (long long i = 0; i < n; ++i) {
    const long long t = pick(rng);
    double l[4], s = 0;
    for (double& x : l) s += (x = g(rng));
    for (int k = 0; k < 3; ++k) {
      double v = 0;
      for (int j = 0; j < 4; ++j) v += l[j] / s * C(t, 3 * j + k);
      P(i, k) = v;
    }
  }
  return P;
}

void location_figures(const char* label, const MatrixX12d& C, long long n, unsigned seed) {
  double t0 = now();
  TetLocator index;
  const Status st = index.build(C);
  const double build = now() - t0;
  if (!st.ok()) {
    std::printf("%s: build failed: %s\n", label, st.message.c_str());
    return;
  }
  std::printf("%s: %d tets (%d flat), %lld cells, %lld entries, build %.3f s\n", label, index.num_tets(), index.flat_tets(),
              index.num_cells(), index.num_entries(), build);
  // Half inside tets, half uniform in the bounding box (mostly outside for a thin shell).
  MatrixX3d P = points_in_tets(C, n, seed);
  std::mt19937_64 rng(seed + 1);
  const Eigen::RowVector3d lo = C.leftCols<3>().colwise().minCoeff(), hi = C.leftCols<3>().colwise().maxCoeff();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (long long i = 1; i < n; i += 2)
    for (int k = 0; k < 3; ++k) P(i, k) = lo[k] + (hi[k] - lo[k]) * u(rng);
  double rate[3] = {0, 0, 0};
  PointLocations r;
  for (int threads : {1, 2}) {
    double best = 1e300;
    for (int rep = 0; rep < 3; ++rep) {
      t0 = now();
      r = index.locate(P, {}, threads);
      best = std::min(best, now() - t0);
    }
    rate[threads] = static_cast<double>(n) / best;
    std::printf("%s: %lld points, %d thread(s): %.3f s = %.2f M points/s (outside %lld)\n", label, n, threads, best,
                rate[threads] / 1e6, r.outside);
  }
  // Brute force on a subset, same rule.
  const long long m = std::min<long long>(n, 500);
  int agree = 0;
  t0 = now();
  for (long long i = 0; i < m; ++i) {
    double l[4];
    agree += locate_brute_force(C, &P(i, 0), index.eps(), l) == r.tet[i];
  }
  const double brute = static_cast<double>(m) / (now() - t0);
  std::printf("%s: brute force (1 thread) %.0f points/s on %lld points; index speed-up %.0fx (1 thread), "
              "agreement %d/%lld\n",
              label, brute, m, rate[1] / brute, agree, m);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  std::string path = std::string(SHELLMAPS_SHARED_MESHES) + "/bunny_closed_10k_decimated.obj";
  long long n = 1000000;
  int layers = 1;
  if (argc > 1) path = argv[1];
  if (argc > 2) n = std::atoll(argv[2]);
  if (argc > 3) layers = std::atoi(argv[3]);
  TriMesh mesh;
  Status s = read_mesh(path, mesh);
  if (!s.ok()) {
    std::printf("cannot read %s: %s\n", path.c_str(), s.message.c_str());
    return 1;
  }
  ShellOptions o;
  o.method = OffsetMethod::Poisson;
  o.height = 0.1;
  o.layers = layers;
  double t0 = now();
  const ShellResult r = generate_shell(mesh, o);
  if (!r.status.ok()) {
    std::printf("generation failed: %s\n", r.status.message.c_str());
    return 1;
  }
  const Shell& shell = r.shell;
  std::printf("%s: %d vertices, poisson shell k = %d, %d tets, generated in %.1f s\n", path.c_str(),
              mesh.num_vertices(), layers, shell.num_tets(), now() - t0);
  location_figures("shell tets (inverse)", tet_corners(shell.X, shell.T), n, 7);
  location_figures("texture tets (forward)", shell.texture_corners, n, 8);

  // The whole forward map: points inside texture tets, located and mapped to the shell.
  ShellMap map;
  t0 = now();
  if (!map.build(shell, true, false).ok()) return 1;
  std::printf("shell map: forward index built in %.3f s\n", now() - t0);
  const MatrixX3d P = points_in_tets(shell.texture_corners, n, 9);
  for (int threads : {1, 2}) {
    double best = 1e300;
    MappedPoints m;
    for (int rep = 0; rep < 3; ++rep) {
      t0 = now();
      m = map.to_shell(P, {}, threads);
      best = std::min(best, now() - t0);
    }
    std::printf("shell map texture -> shell: %lld points, %d thread(s): %.3f s = %.2f M points/s (outside %lld)\n", n,
                threads, best, static_cast<double>(n) / best / 1e6, m.outside);
  }
  return 0;
}
