// The distributed mesh checks refuse what validate_for_shell refuses on the whole mesh, with the
// same message, for defects planted across the boundary of a 2-slab split (which the pieces'
// own checks miss), on 1 and 2 ranks; meshes without defects pass.
#include "distributed/distributed_mesh_checks.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <mpi.h>

#include "mpi_ranks.h"
#include "rank_pieces.h"

#include "core/mesh/mesh_checks.h"
#include "core/mesh/procedural_meshes.h"

namespace shellmaps {
namespace {

using test::comm_size;

struct Verdicts {
  Status serial, distributed;
  bool pieces_pass = true;  // every rank's piece passes validate_for_shell alone
};

Verdicts check_both_ways(const TriMesh& mesh, const std::vector<int>& part) {
  Verdicts v;
  v.serial = validate_for_shell(mesh);
  const test::RankPiece r = test::rank_piece(mesh, part);
  v.distributed = distributed_validate_for_shell(MPI_COMM_WORLD, r.piece.mesh, r.piece.global_ids, r.face_gid);
  int mine = r.piece.mesh.num_faces() == 0 || validate_for_shell(r.piece.mesh).ok(), all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  v.pieces_pass = all != 0;
  return v;
}

void expect_same_refusal(const Verdicts& v, const std::string& what) {
  ASSERT_FALSE(v.serial.ok()) << "the planted defect (" << what << ") is no defect";
  EXPECT_NE(v.serial.message.find(what), std::string::npos) << v.serial.message;
  EXPECT_EQ(v.distributed.message, v.serial.message);
  EXPECT_EQ(v.distributed.code, v.serial.code);
  EXPECT_EQ(v.distributed.face, v.serial.face);
  EXPECT_EQ(v.distributed.vertex, v.serial.vertex);
  EXPECT_EQ(v.distributed.edge, v.serial.edge);
  if (comm_size() == 2) {
    EXPECT_TRUE(v.pieces_pass) << "the defect does not straddle the pieces";
  }
}

TriMesh with_face(TriMesh mesh, int a, int b, int c) {
  mesh.UV.resize(0, 6);
  mesh.F.conservativeResize(mesh.num_faces() + 1, 3);
  mesh.F.row(mesh.num_faces() - 1) << a, b, c;
  return mesh;
}

TEST(DistributedMeshChecks, ValidMeshesPassOnEveryRank) {
  for (const TriMesh& mesh : {make_icosphere(2), make_planar_patch(6, 3), make_torus(2.0, 0.6, 12, 8)}) {
    const Verdicts v = check_both_ways(mesh, test::two_slabs(mesh));
    EXPECT_TRUE(v.serial.ok()) << v.serial.message;
    EXPECT_TRUE(v.distributed.ok()) << v.distributed.message;
  }
}

TEST(DistributedMeshChecks, EdgeWithThreeFacesOnTwoRanks) {
  TriMesh mesh = make_planar_patch(6, 3);
  std::vector<int> part = test::two_slabs(mesh);
  const auto e = test::edge_across(mesh, part);
  ASSERT_GE(e[0], 0);
  mesh.V.conservativeResize(mesh.num_vertices() + 1, 3);
  mesh.V.row(mesh.num_vertices() - 1) = 0.5 * (mesh.V.row(e[0]) + mesh.V.row(e[1])) + Eigen::RowVector3d(0, 0, 0.3);
  // Against part 1's face on that edge, so that part 1 alone is consistently oriented.
  bool forward = false;
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int c = 0; c < 3; ++c)
      if (part[f] == 1 && mesh.F(f, c) == e[0] && mesh.F(f, (c + 1) % 3) == e[1]) forward = true;
  const int w = mesh.num_vertices() - 1;
  mesh = forward ? with_face(mesh, e[1], e[0], w) : with_face(mesh, e[0], e[1], w);
  part.push_back(1);
  expect_same_refusal(check_both_ways(mesh, part), "shared by 3 faces (non-manifold)");
}

TEST(DistributedMeshChecks, FacesOrientedOppositelyAcrossThePieces) {
  TriMesh mesh = make_planar_patch(6, 3);
  const std::vector<int> part = test::two_slabs(mesh);
  for (int f = 0; f < mesh.num_faces(); ++f)  // part 1 turned over: only the cut is inconsistent
    if (part[f] == 1) std::swap(mesh.F(f, 1), mesh.F(f, 2));
  expect_same_refusal(check_both_ways(mesh, part), "(inconsistent orientation)");
}

TEST(DistributedMeshChecks, VertexJoiningFansOnTwoRanks) {
  // Two patches touching at one corner: [0,1]^2 (part 0) and [1,2]^2 (part 1).
  const TriMesh a = make_planar_patch(3, 3);
  TriMesh mesh = a;
  const int na = a.num_vertices(), corner = na - 1;  // (1, 1)
  mesh.V.conservativeResize(2 * na - 1, 3);
  Eigen::VectorXi map(na);
  for (int v = 0, next = na; v < na; ++v) {
    if (v == 0) {
      map[v] = corner;
      continue;
    }
    mesh.V.row(next) = a.V.row(v) + Eigen::RowVector3d(1, 1, 0);
    map[v] = next++;
  }
  mesh.F.conservativeResize(2 * a.num_faces(), 3);
  for (int f = 0; f < a.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) mesh.F(a.num_faces() + f, c) = map[a.F(f, c)];
  mesh.UV.resize(0, 6);
  std::vector<int> part(static_cast<size_t>(mesh.num_faces()), 0);
  for (int f = a.num_faces(); f < mesh.num_faces(); ++f) part[f] = 1;
  expect_same_refusal(check_both_ways(mesh, part), "(non-manifold vertex)");
}

TEST(DistributedMeshChecks, DuplicateFaceOnTheOtherRankComesBeforeItsEdges) {
  TriMesh mesh = make_planar_patch(6, 3);
  std::vector<int> part = test::two_slabs(mesh);
  int f = 0;
  while (part[f] != 0) ++f;
  mesh = with_face(mesh, mesh.F(f, 0), mesh.F(f, 2), mesh.F(f, 1));
  part.push_back(1);
  expect_same_refusal(check_both_ways(mesh, part), "duplicates face");
}

TEST(DistributedMeshChecks, ZeroAreaFaceNamedByItsGlobalId) {
  TriMesh mesh = make_planar_patch(6, 3);
  const std::vector<int> part = test::two_slabs(mesh);
  int f = mesh.num_faces() - 1;
  while (part[f] != 1) --f;
  mesh.V.row(mesh.F(f, 2)) = 0.5 * (mesh.V.row(mesh.F(f, 0)) + mesh.V.row(mesh.F(f, 1)));
  const Verdicts v = check_both_ways(mesh, part);
  ASSERT_FALSE(v.serial.ok());
  EXPECT_EQ(v.distributed.message, v.serial.message);
  EXPECT_EQ(v.distributed.face, v.serial.face);
}

}  // namespace
}  // namespace shellmaps
