#include "distributed/distributed_poisson.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <mpi.h>

#include "mpi_ranks.h"

#include "core/mesh/mesh_checks.h"
#include "core/offset/poisson_offset.h"
#include "core/mesh/procedural_meshes.h"
#include "core/mesh/vertex_normals.h"
#include "distributed/mesh_partition.h"
#include "readers/parse/obj_parse.h"
#include "test_paths.h"

namespace shellmaps {
namespace {

using test::comm_rank;
using test::comm_size;

double bbox_diagonal(const TriMesh& m) { return (m.V.colwise().maxCoeff() - m.V.colwise().minCoeff()).norm(); }

// This rank's slab of `mesh` solved over all ranks, against the serial direct solve
// (CHOLMOD) of the whole mesh: the largest distance over the piece's shell vertices, / h.
double distance_to_serial(const TriMesh& mesh, double h, int layers, DistributedPoissonResult* out = nullptr,
                          DistributedPoissonOptions options = {}) {
  const Eigen::VectorXd hv = Eigen::VectorXd::Constant(mesh.num_vertices(), h);
  const PoissonOffsetResult serial = poisson_offset(mesh, hv, layers);
  EXPECT_TRUE(serial.status.ok()) << serial.status.message;
  const MeshPiece piece = extract_piece(mesh, slab_partition(mesh, comm_size()), comm_rank());
  EXPECT_GT(piece.mesh.num_faces(), 0) << "rank " << comm_rank() << " holds no face";
  const Eigen::VectorXd hp = Eigen::VectorXd::Constant(piece.mesh.num_vertices(), h);
  DistributedPoissonResult res = distributed_poisson_offset(MPI_COMM_WORLD, piece.mesh, piece.global_ids, hp, layers, options);
  EXPECT_TRUE(res.status.ok()) << res.status.message;
  double worst = 0;
  const int n = mesh.num_vertices(), np = piece.mesh.num_vertices();
  if (res.status.ok())
    for (int l = 0; l < layers; ++l)
      for (int v = 0; v < np; ++v)
        worst = std::max(worst, (res.layer_points.row(static_cast<Eigen::Index>(l) * np + v) -
                                 serial.layer_points.row(static_cast<Eigen::Index>(l) * n + piece.global_ids[v]))
                                    .norm());
  if (out) *out = res;
  return worst / h;
}

// Spec §3.5: a planar patch offsets to exactly v + (l / k) h n in every layer.
TEST(DistributedPoisson, PlanarPatchGivesTheClosedForm) {
  const TriMesh mesh = make_planar_patch(24, 17, 2.0, 1.5);
  const double h = 0.2;
  const int k = 3;
  const MeshPiece piece = extract_piece(mesh, slab_partition(mesh, comm_size()), comm_rank());
  const Eigen::VectorXd hp = Eigen::VectorXd::Constant(piece.mesh.num_vertices(), h);
  const Eigen::Vector3d n = face_normals(mesh).row(0).transpose();
  // A poor start (the base plane itself) so that CG has to reach the closed form itself.
  DistributedPoissonOptions options;
  options.start_from_detached_mean = false;
  const DistributedPoissonResult res =
      distributed_poisson_offset(MPI_COMM_WORLD, piece.mesh, piece.global_ids, hp, k, options);
  ASSERT_TRUE(res.status.ok()) << res.status.message;
  EXPECT_EQ(res.unknowns, static_cast<long long>(k) * mesh.num_vertices());
  EXPECT_GT(res.iterations[2], 0);
  const int np = piece.mesh.num_vertices();
  double worst = 0;
  for (int l = 1; l <= k; ++l)
    for (int v = 0; v < np; ++v) {
      const Eigen::Vector3d want = piece.mesh.V.row(v).transpose() + (double(l) / k) * h * n;
      worst = std::max(worst, (res.layer_points.row(static_cast<Eigen::Index>(l - 1) * np + v).transpose() - want).norm());
    }
  EXPECT_LT(worst, 1e-8 * h);
}

// The same offset, to within 1e-8 of h, from a start that is not the solution: CG's
// tolerance reaches the serial direct solve (bumpy sphere, one and two layers).
TEST(DistributedPoisson, EqualsTheSerialDirectSolveOnAGeneratedMesh) {
  const TriMesh mesh = make_bumpy_sphere(3);
  ASSERT_TRUE(validate_for_shell(mesh).ok());
  DistributedPoissonResult res;
  EXPECT_LT(distance_to_serial(mesh, 0.08 * bbox_diagonal(mesh), 1, &res), 1e-8);
  EXPECT_GT(res.iterations[0], 0);
  if (comm_size() > 1) {
    EXPECT_GT(res.ghost_values, 0);  // the pieces meet: the matrix-vector product communicates
  }
  EXPECT_LT(distance_to_serial(mesh, 0.05 * bbox_diagonal(mesh), 2), 1e-8);
}

TEST(DistributedPoisson, BoomerAMGReachesTheSameSolution) {
  const TriMesh mesh = make_implicit_blob(16);
  DistributedPoissonOptions options;
  options.preconditioner = DistributedPreconditioner::BoomerAMG;
  EXPECT_LT(distance_to_serial(mesh, 0.05 * bbox_diagonal(mesh), 1, nullptr, options), 1e-8);
}

TEST(DistributedPoisson, EqualsTheSerialSolveOnTheSharedBunny30k) {
  const std::string path = test::shared_mesh("bunny_closed_30k.obj");
  if (path.empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  TriMesh mesh;
  ASSERT_TRUE(parse_obj(text.str(), mesh).ok());
  mesh.UV.resize(0, 6);
  EXPECT_LT(distance_to_serial(mesh, 0.05 * bbox_diagonal(mesh), 1), 1e-8);
}

// Spec §5's rounds: a second solve at lowered heights reuses the first solve's multigrid for the
// changed matrix and still reaches the serial solve at those heights within 1e-8 h; with
// reuse_growth 0 it sets the multigrid up again.
TEST(DistributedPoisson, KeptMultigridReachesTheSerialSolveAtNewHeights) {
  const TriMesh mesh = make_implicit_blob(16);
  const double h = 0.05 * bbox_diagonal(mesh);
  Eigen::VectorXd lowered(mesh.num_vertices());  // 0.6 .. 1 of h, varying over the mesh
  for (int v = 0; v < mesh.num_vertices(); ++v) lowered[v] = h * (0.8 + 0.2 * std::sin(7.0 * mesh.V(v, 0) + 3.0 * mesh.V(v, 2)));
  const PoissonOffsetResult serial = poisson_offset(mesh, lowered, 1);
  ASSERT_TRUE(serial.status.ok()) << serial.status.message;
  const MeshPiece piece = extract_piece(mesh, slab_partition(mesh, comm_size()), comm_rank());
  const int np = piece.mesh.num_vertices();
  Eigen::VectorXd hp(np), lp(np);
  for (int v = 0; v < np; ++v) {
    hp[v] = h;
    lp[v] = lowered[piece.global_ids[v]];
  }
  for (double growth : {1e9, 0.0}) {
    DistributedPoissonOptions options;
    options.reuse_growth = growth;
    DistributedPoissonSolver solver;
    const DistributedPoissonResult full = solver.solve(MPI_COMM_WORLD, piece.mesh, piece.global_ids, hp, 1, options);
    ASSERT_TRUE(full.status.ok()) << full.status.message;
    EXPECT_FALSE(full.multigrid_reused);
    const DistributedPoissonResult low = solver.solve(MPI_COMM_WORLD, piece.mesh, piece.global_ids, lp, 1, options);
    ASSERT_TRUE(low.status.ok()) << low.status.message;
    EXPECT_EQ(low.multigrid_reused, growth > 0);
    double worst = 0;
    for (int v = 0; v < np; ++v)
      worst = std::max(worst, (low.layer_points.row(v) - serial.layer_points.row(piece.global_ids[v])).norm());
    EXPECT_LT(worst / h, 1e-8) << "reuse_growth " << growth;
  }
}

// The abort flag is asked inside CG: raised on rank 0 after a few iterations, it ends the solve on
// every rank (status Aborted) long before CG would converge.
TEST(DistributedPoisson, AbortInsideCGEndsEveryRank) {
  const TriMesh mesh = make_implicit_blob(16);
  const MeshPiece piece = extract_piece(mesh, slab_partition(mesh, comm_size()), comm_rank());
  const Eigen::VectorXd hp = Eigen::VectorXd::Constant(piece.mesh.num_vertices(), 0.05 * bbox_diagonal(mesh));
  DistributedPoissonOptions options;
  options.start_from_detached_mean = false;  // a start far from the solution: many iterations
  const DistributedPoissonResult full = distributed_poisson_offset(MPI_COMM_WORLD, piece.mesh, piece.global_ids, hp, 1, options);
  ASSERT_TRUE(full.status.ok()) << full.status.message;
  ASSERT_GT(full.iterations[0], 6);
  int asked = 0;
  options.aborted = [&] { return ++asked > 3 && comm_rank() == 0; };
  const DistributedPoissonResult res = distributed_poisson_offset(MPI_COMM_WORLD, piece.mesh, piece.global_ids, hp, 1, options);
  EXPECT_EQ(res.status.code, StatusCode::Aborted) << res.status.message;
  EXPECT_EQ(res.iterations[0], 3);  // asked at iterations 0, 1, 2 (no) and 3 (yes on rank 0)
  EXPECT_EQ(res.iterations[1], 0);
  EXPECT_EQ(res.layer_points.rows(), 0);
}

// A bad height on one rank fails every rank (no rank left waiting in a collective call);
// the rank that holds it names the vertex.
TEST(DistributedPoisson, BadHeightOnOneRankFailsEveryRank) {
  const TriMesh mesh = make_icosphere(2);
  const MeshPiece piece = extract_piece(mesh, slab_partition(mesh, comm_size()), comm_rank());
  Eigen::VectorXd hp = Eigen::VectorXd::Constant(piece.mesh.num_vertices(), 0.1);
  const bool holder = comm_rank() == comm_size() - 1;
  if (holder) hp[2] = -1.0;
  const DistributedPoissonResult res = distributed_poisson_offset(MPI_COMM_WORLD, piece.mesh, piece.global_ids, hp, 1);
  ASSERT_FALSE(res.status.ok());
  if (holder) {
    EXPECT_EQ(res.status.vertex, 2);
    EXPECT_NE(res.status.message.find("vertex 2"), std::string::npos) << res.status.message;
  }
  EXPECT_EQ(res.layer_points.rows(), 0);
}

}  // namespace
}  // namespace shellmaps
