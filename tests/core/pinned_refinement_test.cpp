// Refinement around pinned vertices (spec §10): no face keeps two pinned corners, the refined
// mesh covers the same surface (areas per input face, conforming edges), UVs follow per face.
#include "core/mesh/pinned_refinement.h"

#include <map>
#include <utility>

#include <gtest/gtest.h>

#include "core/mesh/mesh_checks.h"
#include "core/mesh/procedural_meshes.h"
#include "core/mesh/vertex_normals.h"

using namespace shellmaps;

namespace {

int pinned_corners(const TriMesh& m, int f, const std::vector<char>& pin) {
  int c = 0;
  for (int j = 0; j < 3; ++j) c += m.F(f, j) < static_cast<int>(pin.size()) && pin[m.F(f, j)];
  return c;
}

// Every directed edge used once and matched by its reverse, except boundary edges.
void expect_conforming(const TriMesh& m, int boundary_edges) {
  std::map<std::pair<int, int>, int> e;
  for (int f = 0; f < m.num_faces(); ++f)
    for (int j = 0; j < 3; ++j) ++e[{m.F(f, j), m.F(f, (j + 1) % 3)}];
  int unmatched = 0;
  for (const auto& [k, c] : e) {
    EXPECT_EQ(c, 1);
    if (!e.count({k.second, k.first})) ++unmatched;
  }
  EXPECT_EQ(unmatched, boundary_edges);
}

}  // namespace

TEST(PinnedRefinement, OnePinnedCornerPerFaceAndTheSameSurface) {
  const TriMesh mesh = make_icosphere(1);
  const std::vector<int> pinned{0, 1, 5};  // 0 and 1 share an edge (face with two pinned corners)
  const PinnedRefinement r = refine_around_pinned(mesh, pinned);
  std::vector<char> pin(r.mesh.num_vertices(), 0);
  for (int p : pinned) pin[p] = 1;
  EXPECT_TRUE(validate_for_shell(r.mesh).ok());
  expect_conforming(r.mesh, 0);
  for (int f = 0; f < r.mesh.num_faces(); ++f) EXPECT_LE(pinned_corners(r.mesh, f, pin), 1) << f;
  // Input vertices kept, midpoints halve their edge, and each input face's area is kept by its pieces.
  EXPECT_EQ(r.mesh.V.topRows(mesh.num_vertices()), mesh.V);
  for (int q = 0; q < r.midpoint_edge.rows(); ++q)
    EXPECT_LT((r.mesh.V.row(mesh.num_vertices() + q) -
               0.5 * (mesh.V.row(r.midpoint_edge(q, 0)) + mesh.V.row(r.midpoint_edge(q, 1))))
                  .norm(),
              1e-15);
  const Eigen::VectorXd a0 = face_areas(mesh), a1 = face_areas(r.mesh);
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(mesh.num_faces());
  for (int f = 0; f < r.mesh.num_faces(); ++f) sum[r.face_parent[f]] += a1[f];
  EXPECT_LT((sum - a0).cwiseAbs().maxCoeff(), 1e-12);
  // Same orientation: every piece's normal equals its parent's.
  const MatrixX3d n0 = face_normals(mesh), n1 = face_normals(r.mesh);
  for (int f = 0; f < r.mesh.num_faces(); ++f) EXPECT_GT(n1.row(f).dot(n0.row(r.face_parent[f])), 1 - 1e-12);
  // Faces with a pinned corner are the ones split; the others are copied.
  int touched = 0;
  std::vector<char> in_pin(mesh.num_vertices(), 0);
  for (int p : pinned) in_pin[p] = 1;
  for (int f = 0; f < mesh.num_faces(); ++f) touched += pinned_corners(mesh, f, in_pin) > 0;
  EXPECT_EQ(r.refined_faces, touched);
}

TEST(PinnedRefinement, InterpolatesUVsPerFaceAndFields) {
  TriMesh mesh = make_planar_patch(3, 3);
  mesh.UV.resize(mesh.num_faces(), 6);
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int j = 0; j < 3; ++j) {
      mesh.UV(f, 2 * j) = 2 * mesh.V(mesh.F(f, j), 0) + f;  // per-face offsets: a seam on every edge
      mesh.UV(f, 2 * j + 1) = 3 * mesh.V(mesh.F(f, j), 1);
    }
  const int center = 5;  // an interior vertex of the 3 x 3 patch (4 x 4 points)
  const PinnedRefinement r = refine_around_pinned(mesh, {center});
  expect_conforming(r.mesh, 12);
  ASSERT_TRUE(r.mesh.has_uv());
  for (int f = 0; f < r.mesh.num_faces(); ++f)
    for (int j = 0; j < 3; ++j) {
      const Eigen::RowVector3d x = r.mesh.V.row(r.mesh.F(f, j));
      EXPECT_NEAR(r.mesh.UV(f, 2 * j), 2 * x(0) + r.face_parent[f], 1e-12);
      EXPECT_NEAR(r.mesh.UV(f, 2 * j + 1), 3 * x(1), 1e-12);
    }
  Eigen::VectorXd field = mesh.V.col(0) + 2 * mesh.V.col(1);  // linear: midpoints reproduce it
  const Eigen::VectorXd refined = refine_vertex_field(r, field);
  EXPECT_LT((refined - (r.mesh.V.col(0) + 2 * r.mesh.V.col(1))).cwiseAbs().maxCoeff(), 1e-12);
}
