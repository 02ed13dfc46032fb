// The distributed orientation fix flips the faces orient_faces flips on the whole mesh (same
// windings, same counts), for components that cross the boundary of a 2-slab split, on 1 and 2
// ranks: the majority kept, a tie keeping the lowest face's winding, a closed component turned
// outward; a Moebius strip across the pieces is refused on every rank.
#include "distributed/distributed_orientation.h"

#include <algorithm>
#include <vector>

#include <gtest/gtest.h>
#include <mpi.h>

#include "moebius_strip.h"
#include "mpi_ranks.h"
#include "rank_pieces.h"

#include "core/mesh/mesh_orientation.h"
#include "core/mesh/procedural_meshes.h"

namespace shellmaps {
namespace {

// A face's corners by global id, rotated to start at the lowest (same winding <=> same array).
std::array<long long, 3> winding(long long a, long long b, long long c) {
  std::array<long long, 3> w{a, b, c};
  std::rotate(w.begin(), std::min_element(w.begin(), w.end()), w.end());
  return w;
}

void expect_as_serial(const TriMesh& mesh, const std::vector<int>& part) {
  TriMesh serial = mesh;
  const OrientationRepair s = orient_faces(serial);
  ASSERT_TRUE(s.status.ok()) << s.status.message;
  test::RankPiece r = test::rank_piece(mesh, part);
  const OrientationRepair d = distributed_orient_faces(MPI_COMM_WORLD, r.piece.mesh, r.piece.global_ids, r.face_gid);
  ASSERT_TRUE(d.status.ok()) << d.status.message;
  EXPECT_GT(s.flipped_faces, 0);
  EXPECT_EQ(d.flipped_faces, s.flipped_faces);
  EXPECT_EQ(d.minority_faces, s.minority_faces);
  EXPECT_EQ(d.inverted_components, s.inverted_components);
  int differ = 0;
  const auto& g = r.piece.global_ids;
  for (int f = 0; f < r.piece.mesh.num_faces(); ++f) {
    const auto& F = r.piece.mesh.F;
    const long long w = r.face_gid[f];
    differ += winding(g[F(f, 0)], g[F(f, 1)], g[F(f, 2)]) != winding(serial.F(w, 0), serial.F(w, 1), serial.F(w, 2));
  }
  EXPECT_EQ(differ, 0);
  if (r.piece.mesh.has_uv()) {  // the corner UVs follow their corners
    for (int f = 0; f < r.piece.mesh.num_faces(); ++f) EXPECT_EQ(r.piece.mesh.UV.row(f), serial.UV.row(r.face_gid[f]));
  }
}

TEST(DistributedOrientation, HalfTurnedPatchKeepsTheLowestFacesWinding) {
  TriMesh mesh = make_planar_patch(6, 4);  // 48 faces: 24 per slab, a tie
  const std::vector<int> part = test::two_slabs(mesh);
  const int keep = part[0];
  for (int f = 0; f < mesh.num_faces(); ++f)
    if (part[f] != keep) {
      std::swap(mesh.F(f, 1), mesh.F(f, 2));
      for (int c = 2; c < 4; ++c) std::swap(mesh.UV(f, c), mesh.UV(f, c + 2));
    }
  expect_as_serial(mesh, part);
}

TEST(DistributedOrientation, InwardSphereTurnedOutward) {
  TriMesh mesh = make_icosphere(2);
  for (int f = 0; f < mesh.num_faces(); ++f)
    if (f % 5 != 0) std::swap(mesh.F(f, 1), mesh.F(f, 2));  // mostly inward, a minority outward
  expect_as_serial(mesh, test::two_slabs(mesh));
}

TEST(DistributedOrientation, TwoComponentsEachOverBothPieces) {
  TriMesh sphere = make_icosphere(1), patch = make_planar_patch(4, 2, 3.0, 1.0);
  patch.V.col(2).array() += 2.0;
  TriMesh mesh;
  mesh.V.resize(sphere.num_vertices() + patch.num_vertices(), 3);
  mesh.V << sphere.V, patch.V;
  mesh.F.resize(sphere.num_faces() + patch.num_faces(), 3);
  mesh.F << sphere.F, (patch.F.array() + sphere.num_vertices()).matrix();
  for (int f = 0; f < mesh.num_faces(); ++f)
    if (f % 3 == 1 || f < sphere.num_faces()) std::swap(mesh.F(f, 1), mesh.F(f, 2));
  expect_as_serial(mesh, test::two_slabs(mesh));
}

TEST(DistributedOrientation, MoebiusStripAcrossThePiecesIsRefused) {
  const TriMesh mesh = test::moebius_strip(16);
  TriMesh serial = mesh;
  const OrientationRepair s = orient_faces(serial);
  ASSERT_FALSE(s.status.ok());
  test::RankPiece r = test::rank_piece(mesh, test::two_slabs(mesh));
  const MatrixX3i before = r.piece.mesh.F;
  const OrientationRepair d = distributed_orient_faces(MPI_COMM_WORLD, r.piece.mesh, r.piece.global_ids, r.face_gid);
  EXPECT_EQ(d.status.code, StatusCode::InvalidMesh);
  EXPECT_NE(d.status.message.find("the mesh is not orientable (a Moebius-like band)"), std::string::npos)
      << d.status.message;
  EXPECT_EQ(r.piece.mesh.F, before);
  EXPECT_EQ(d.flipped_faces, 0);
}

}  // namespace
}  // namespace shellmaps
