// Sparse Cholesky benchmark (issue 18, item 3): the numeric factorization of the barrier's
// Newton system (projected Hessian of the ARAP + inverse barrier at the certified thin start,
// 3 x 3 blocks over the offset vertices, the METIS order of the descent) with CHOLMOD's default
// supernodal amalgamation and with SparseCholesky::Amalgamation::Wide, on the built-in blob and
// bumpy sphere (Loop-subdivided with --loop N) and bunny 10k / 30k and gargoyle 10k
// (../shared/data/meshes, skipped when absent) at 10% of the bounding-box diagonal: best and
// mean of 12 factorizations, the time ratio Wide / Default, the stored entries of both factors
// and the largest difference of their solutions (relative). Same process, one BLAS thread (as
// the descent runs): run it on a quiet machine.
// Second, the Poisson energy system L_UU (spec §3.4, k = 1) that the prevention loop of spec §5
// factors once per round: the analysis and one factorization with the AMD and the METIS
// orderings, and the number of factorizations after which METIS's analysis has paid for itself.
// Usage: bench_cholesky [--loop N] [--poisson-only] [MESH...]   (--poisson-only: the second part only)
#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "core/base/blas_threads.h"
#include "core/mesh/loop_subdivision.h"
#include "core/mesh/procedural_meshes.h"
#include "core/mesh/vertex_normals.h"
#include "core/offset/barrier/barrier_problem.h"
#include "core/offset/barrier/barrier_start.h"
#include "core/offset/barrier/newton_ordering.h"
#include "core/shell/tet_laplacian.h"
#include "readers/read_mesh.h"

using namespace shellmaps;
using namespace shellmaps::barrier_detail;

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

struct Timing {
  double best = 1e300, mean = 0, stored = 0;
  Eigen::MatrixXd x;
};

Timing factor(const SparseMatrixL& H, const std::vector<std::int64_t>& perm, SparseCholesky::Amalgamation a,
              const Eigen::MatrixXd& b) {
  SparseCholesky chol;
  chol.set_amalgamation(a);
  Timing t;
  if (!chol.analyze(H, SparseCholesky::Triangle::Upper, perm).ok()) return t;
  t.stored = chol.factor_stored_entries();
  const int reps = 12;
  for (int r = 0; r < reps; ++r) {
    const double t0 = now();
    if (!chol.factorize(H, SparseCholesky::Triangle::Upper).ok()) return Timing{};
    const double s = now() - t0;
    t.best = std::min(t.best, s);
    t.mean += s / reps;
  }
  chol.solve(b, t.x);
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  int loop = 0;
  bool poisson_only = false;
  struct Input {
    std::string label, file;
  };
  std::vector<Input> inputs;
  for (int a = 1; a < argc; ++a) {
    if (std::strcmp(argv[a], "--loop") == 0 && a + 1 < argc) loop = std::atoi(argv[++a]);
    else if (std::strcmp(argv[a], "--poisson-only") == 0) poisson_only = true;
    else if (argv[a][0] != '-') inputs.push_back({std::filesystem::path(argv[a]).stem().string(), argv[a]});
    else {
      std::fprintf(stderr, "usage: bench_cholesky [--loop N] [--poisson-only] [MESH...]\n");
      return 2;
    }
  }
  if (inputs.empty()) {
    const std::filesystem::path shared(SHELLMAPS_SHARED_MESHES);
    inputs = {{"blob", ""},
              {"bumpy-sphere", ""},
              {"bunny10k", (shared / "bunny_closed_10k_decimated.obj").string()},
              {"bunny30k", (shared / "bunny_closed_30k.obj").string()},
              {"gargoyle10k", (shared / "gargoyle_10k.off").string()}};
  }
  const ScopedBlasThreads one(1);
  std::printf("bench_cholesky: barrier Newton system, CHOLMOD supernodal, default vs wide amalgamation\n");
  for (const Input& in : inputs) {
    TriMesh mesh;
    if (in.file.empty()) mesh = make_named_mesh(in.label);
    else if (!read_mesh(in.file, mesh).ok()) {
      std::printf("bench_cholesky: %s not available, skipped\n", in.file.c_str());
      continue;
    }
    if (loop > 0) mesh = loop_subdivide(mesh, loop);
    const int n = mesh.num_vertices();
    const double diag = (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).norm();
    const Eigen::VectorXd h = Eigen::VectorXd::Constant(n, 0.1 * diag);
    // The Poisson system: analysis + factorization per ordering.
    ShellSystem sys;
    if (assemble_shell_laplacian(mesh, h, 1, ShellLaplacianPart::EnergyUnknowns, sys).ok()) {
      double an[2] = {1e300, 1e300}, fa[2] = {1e300, 1e300};
      for (int rep = 0; rep < 3; ++rep)
        for (int o = 0; o < 2; ++o) {
          SparseCholesky chol;
          chol.set_ordering(o == 0 ? SparseCholesky::Ordering::AMD : SparseCholesky::Ordering::METIS);
          double t0 = now();
          if (!chol.analyze(sys.M, SparseCholesky::Triangle::Upper).ok()) continue;
          an[o] = std::min(an[o], now() - t0);
          for (int r = 0; r < 4; ++r) {
            t0 = now();
            if (chol.factorize(sys.M, SparseCholesky::Triangle::Upper).ok()) fa[o] = std::min(fa[o], now() - t0);
          }
        }
      const double gain = fa[0] - fa[1];
      std::printf("  %-12s %7d unknowns  poisson: AMD analyze %.4fs factor %.4fs  METIS analyze %.4fs factor %.4fs  "
                  "METIS pays after %s factorizations\n",
                  in.label.c_str(), n, an[0], fa[0], an[1], fa[1],
                  gain > 0 ? std::to_string(static_cast<int>(std::ceil((an[1] - an[0]) / gain))).c_str() : "no");
    }
    if (poisson_only) continue;
    const BarrierStart start = barrier_start(mesh, h, 1, BarrierOptions{}, 2, {});
    if (!start.status.ok()) {
      std::printf("  %-12s no start: %s\n", in.label.c_str(), start.status.message.c_str());
      continue;
    }
    BarrierProblem problem(start.shell, Density{BarrierEnergy::ArapInverse, 0.02}, 2);
    if (!problem.set_reference(mesh, face_normals(mesh), h).ok()) continue;
    Eigen::MatrixXd G;
    problem.newton_system(start.shell.X, G);
    problem.add_diagonal(1e-8 * problem.mean_diagonal());
    const SparseMatrixL& H = problem.hessian();
    std::vector<std::int64_t> perm;  // the descent's order
    if (!newton_ordering(H, n, 1, perm).ok()) continue;
    Eigen::MatrixXd b(H.rows(), 1);
    for (Eigen::Index u = 0; u < G.rows(); ++u)
      for (int c = 0; c < 3; ++c) b(3 * u + c, 0) = -G(u, c);
    const Timing d = factor(H, perm, SparseCholesky::Amalgamation::Default, b);
    const Timing w = factor(H, perm, SparseCholesky::Amalgamation::Wide, b);
    if (d.x.size() == 0 || w.x.size() == 0) {
      std::printf("  %-12s factorization failed\n", in.label.c_str());
      continue;
    }
    const double diff = (d.x - w.x).cwiseAbs().maxCoeff() / std::max(d.x.cwiseAbs().maxCoeff(), 1e-300);
    std::printf("  %-12s %7d unknowns  default best %.4fs mean %.4fs  wide best %.4fs mean %.4fs  ratio %.3f (mean %.3f)  "
                "stored %.2fM -> %.2fM (%+.1f%%)  solution diff %.1e\n",
                in.label.c_str(), 3 * n, d.best, d.mean, w.best, w.mean, w.best / d.best, w.mean / d.mean, d.stored / 1e6,
                w.stored / 1e6, 100 * (w.stored / d.stored - 1), diff);
  }
  return 0;
}
