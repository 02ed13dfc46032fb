// Spec §5 across ranks: the distributed prevention loop lowers the same vertices to the same
// fractions in the same rounds as the serial loop (core/generation/intersection_prevention.h),
// its points lie within 1e-8 h of the serial ones, and its shell passes the distributed and the
// serial detection.
#include "distributed/distributed_prevention.h"

#include <vector>

#include <gtest/gtest.h>
#include <mpi.h>

#include "mpi_ranks.h"

#include "core/generation/intersection_prevention.h"
#include "core/mesh/procedural_meshes.h"
#include "core/validity/shell_intersections.h"
#include "distributed/mesh_partition.h"

namespace shellmaps {
namespace {

using test::comm_rank;
using test::comm_size;

struct Comparison {
  PreventionResult serial;
  DistributedPreventionResult dist;
  MeshPiece piece;
};

Comparison prevent_both_ways(const TriMesh& mesh, double h, int layers, const std::vector<int>& part) {
  Comparison c;
  ShellOptions o;
  o.method = OffsetMethod::Poisson;
  o.height = h;
  o.height_is_fraction = false;
  o.layers = layers;
  c.serial = generate_valid_shell(mesh, o);
  c.piece = extract_piece(mesh, part, comm_rank());
  const std::vector<long long> face_gid(c.piece.faces.begin(), c.piece.faces.end());
  c.dist = distributed_valid_shell(MPI_COMM_WORLD, c.piece.mesh, c.piece.global_ids, face_gid, mesh.num_faces(),
                                   Eigen::VectorXd::Constant(c.piece.mesh.num_vertices(), h), layers);
  return c;
}

// The whole shell of the distributed points (every rank's piece summed into one array), with the
// serial shell's tets: for the serial detection.
Shell gathered_shell(const Comparison& c, int layers) {
  Shell s = c.serial.result.shell;
  const Eigen::Index N = s.base_vertices, n = c.piece.mesh.num_vertices();
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(s.X.rows(), 4), all(s.X.rows(), 4);
  for (int l = 0; l <= layers; ++l)
    for (Eigen::Index v = 0; v < n; ++v) {
      const Eigen::Index row = l * N + c.piece.global_ids[v];
      const Eigen::RowVector3d p = l == 0 ? Eigen::RowVector3d(c.piece.mesh.V.row(v))
                                          : Eigen::RowVector3d(c.dist.layer_points.row((l - 1) * n + v));
      sum.block(row, 0, 1, 3) += p;
      sum(row, 3) += 1;
    }
  MPI_Allreduce(sum.data(), all.data(), static_cast<int>(all.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  for (Eigen::Index r = 0; r < s.X.rows(); ++r) s.X.row(r) = all.block(r, 0, 1, 3) / all(r, 3);
  return s;
}

void expect_equal_to_serial(const Comparison& c, double h, int layers) {
  ASSERT_TRUE(c.serial.result.status.ok()) << c.serial.result.status.message;
  ASSERT_TRUE(c.dist.status.ok()) << c.dist.status.message;
  EXPECT_EQ(c.dist.figures.iterations, c.serial.iterations);
  EXPECT_EQ(c.dist.figures.stop_reason, c.serial.stop_reason);
  EXPECT_EQ(c.dist.figures.redirected_vertices, c.serial.redirected_vertices);
  // (Finding counts are not compared: on a symmetric mesh the offset triangles touch exactly, and
  // the solves' 1e-13 difference decides such contacts; the decisions below must still agree.)
  EXPECT_FALSE(c.dist.initial.valid());
  const Eigen::Index N = c.serial.result.shell.base_vertices, n = c.piece.mesh.num_vertices();
  long long lowered = 0;
  for (Eigen::Index i = 0; i < N; ++i) lowered += c.serial.achieved.vertex_fraction[i] < 1.0;
  EXPECT_EQ(c.dist.figures.lowered_vertices, lowered);
  int fraction_mismatch = 0;
  double worst = 0;
  for (Eigen::Index v = 0; v < n; ++v) {
    const long long g = c.piece.global_ids[v];
    fraction_mismatch += c.dist.fraction[v] != c.serial.achieved.vertex_fraction[g];  // the same dyadic steps
    for (int l = 1; l <= layers; ++l)
      worst = std::max(worst, (c.dist.layer_points.row((l - 1) * n + v) - c.serial.result.shell.X.row(l * N + g)).norm());
  }
  EXPECT_EQ(fraction_mismatch, 0) << "rank " << comm_rank();
  EXPECT_LT(worst, 1e-8 * h) << "rank " << comm_rank();
  EXPECT_TRUE(c.dist.final_check.valid());
  EXPECT_TRUE(detect_shell_intersections(gathered_shell(c, layers)).valid());
}

// The concave blob: the plain Poisson offset at 0.1 of the diagonal inverts tets where the lobes
// meet; the loop lowers a few vertices there to 1/4096 of h, in slab pieces.
TEST(DistributedPrevention, BlobEqualsTheSerialLoop) {
  const TriMesh mesh = make_implicit_blob(12);
  const double h = 0.1 * (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).norm();
  const Comparison c = prevent_both_ways(mesh, h, 1, slab_partition(mesh, comm_size()));
  ASSERT_FALSE(c.serial.initial.valid());
  ASSERT_GT(c.piece.mesh.num_faces(), 0);
  expect_equal_to_serial(c, h, 1);
  EXPECT_GT(c.dist.figures.iterations, 1);
  EXPECT_GT(c.dist.figures.lowered_vertices, 0);
  if (comm_rank() == 0)
    std::printf("blob: %d rounds, %lld lowered, %lld initial inverted tets, stop %s\n", c.dist.figures.iterations,
                c.dist.figures.lowered_vertices, c.dist.initial.inverted, c.dist.figures.stop_reason.c_str());
}

// The walls of a U-channel narrower than 2h, on two ranks (split at x = 0): the offsets cross each
// other and the opposite wall's base, pairs across the partition, and lowering them needs the
// marks of the other rank's faces.
TEST(DistributedPrevention, UChannelWallsOnTwoRanksEqualTheSerialLoop) {
  const TriMesh mesh = make_u_channel(0.1, 0.5, 0.5, 6, 6, 6);
  const double h = 0.15;
  std::vector<int> part(static_cast<size_t>(mesh.num_faces()), 0);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const double x = mesh.V(mesh.F(f, 0), 0) + mesh.V(mesh.F(f, 1), 0) + mesh.V(mesh.F(f, 2), 0);
    part[f] = comm_size() > 1 && x > 0 ? 1 : 0;
  }
  const Comparison c = prevent_both_ways(mesh, h, 2, part);
  ASSERT_FALSE(c.serial.initial.valid());
  expect_equal_to_serial(c, h, 2);
  EXPECT_GT(c.dist.initial.offset_base_intersections, 0);
  if (comm_size() > 1) {
    EXPECT_GT(c.dist.initial.cross_rank_pairs, 0);
  }
  if (comm_rank() == 0)
    std::printf("u-channel: %d rounds, %lld lowered, initial %lld self-, %lld base intersections, %lld cross-rank, "
                "stop %s\n",
                c.dist.figures.iterations, c.dist.figures.lowered_vertices, c.dist.initial.offset_self_intersections,
                c.dist.initial.offset_base_intersections, c.dist.initial.cross_rank_pairs, c.dist.figures.stop_reason.c_str());
}

// One rank's abort (the last rank's flag, as vtkAlgorithm::CheckAbort there) ends every rank's
// loop before its next solve, with status Aborted everywhere.
TEST(DistributedPrevention, OneRanksAbortEndsEveryRank) {
  const TriMesh mesh = make_u_channel(0.1, 0.5, 0.5, 6, 6, 6);
  const MeshPiece piece = extract_piece(mesh, slab_partition(mesh, comm_size()), comm_rank());
  const std::vector<long long> face_gid(piece.faces.begin(), piece.faces.end());
  Progress progress;
  progress.aborted = [] { return comm_rank() == comm_size() - 1; };
  const DistributedPreventionResult r =
      distributed_valid_shell(MPI_COMM_WORLD, piece.mesh, piece.global_ids, face_gid, mesh.num_faces(),
                              Eigen::VectorXd::Constant(piece.mesh.num_vertices(), 0.08), 1, {}, progress);
  EXPECT_EQ(r.status.code, StatusCode::Aborted) << r.status.message;
  EXPECT_EQ(r.figures.stop_reason, "aborted");
  EXPECT_EQ(r.figures.iterations, 1);  // the full-height solve only
  EXPECT_EQ(r.layer_points.rows(), 0);
}

}  // namespace
}  // namespace shellmaps
