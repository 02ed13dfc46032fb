// The refusal message at a vertex without an extrusion direction: the fan winding number on
// flat fans wound once and twice, and each kind of obstruction named with the vertex position.
#include "core/offset/extrusion_obstruction.h"

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/offset/extrusion_directions.h"
#include "core/mesh/vertex_normals.h"

using namespace shellmaps;

namespace {

// Apex 0 at the origin, rim of m points at angles turns * 2 pi j / m, radius 1 + j / m, height z_j.
TriMesh wound_fan(int m, int turns, const std::vector<double>& z = {}) {
  TriMesh mesh;
  mesh.V.resize(m + 1, 3);
  mesh.V.row(0) << 0, 0, 0;
  for (int j = 0; j < m; ++j) {
    const double a = turns * 2 * M_PI * j / m, r = 1 + double(j) / m;
    mesh.V.row(j + 1) << r * std::cos(a), r * std::sin(a), z.empty() ? 0.0 : z[j];
  }
  mesh.F.resize(m, 3);
  for (int j = 0; j < m; ++j) mesh.F.row(j) << 0, 1 + j, 1 + (j + 1) % m;
  return mesh;
}

std::vector<int> all_faces(const TriMesh& mesh) {
  std::vector<int> f(mesh.num_faces());
  for (int t = 0; t < mesh.num_faces(); ++t) f[t] = t;
  return f;
}

}  // namespace

TEST(ExtrusionObstruction, FanWindingCountsTurns) {
  EXPECT_EQ(fan_winding(wound_fan(7, 1), 0, all_faces(wound_fan(7, 1)), Eigen::Vector3d::UnitZ()), 1);
  EXPECT_EQ(fan_winding(wound_fan(13, 2), 0, all_faces(wound_fan(13, 2)), Eigen::Vector3d::UnitZ()), 2);
  EXPECT_EQ(fan_winding(wound_fan(13, 2), 0, all_faces(wound_fan(13, 2)), -Eigen::Vector3d::UnitZ()), -2);
}

TEST(ExtrusionObstruction, NamesOppositeFacesWithThePosition) {
  // Two faces around vertex 0 folded flat onto each other: normals 180 degrees apart.
  TriMesh mesh;
  mesh.V.resize(4, 3);
  mesh.V << 0.5, 0.25, 0, 1.5, 0.25, 0, 0.5, 1.25, 0, 0.5, -0.75, 0;
  mesh.F.resize(2, 3);
  mesh.F << 0, 1, 2, 0, 1, 3;
  const Status s = extrusion_obstruction(mesh, face_normals(mesh), {0, 1}, {0});
  EXPECT_EQ(s.code, StatusCode::InvalidMesh);
  EXPECT_EQ(s.vertex, 0);
  EXPECT_NE(s.message.find("base vertex 0 (0.5, 0.25, 0)"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("faces 0 and 1 are nearly opposite (their normals are 180.0 degrees"), std::string::npos)
      << s.message;
}

TEST(ExtrusionObstruction, NamesAHemisphereSpan) {
  // Four faces around the origin with normals (1, 0, -0.3), (0, 1, 0.3), (-1, 0, -0.3),
  // (0, -1, 0.3): their mean is 0, so no direction has them all on one side, and no two are
  // more than 146.6 degrees apart.
  TriMesh mesh;
  mesh.V.resize(5, 3);
  mesh.V << 0, 0, 0, 0.3, 0.3, 1, 0.3, -0.3, 1, 0.3, 0.3, -1, 0.3, -0.3, -1;
  mesh.F.resize(4, 3);
  mesh.F << 0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 1;
  const ExtrusionDirections ed = extrusion_directions(mesh);
  ASSERT_FALSE(ed.status.ok());
  EXPECT_EQ(ed.infeasible.front(), 0);
  EXPECT_NE(ed.status.message.find("base vertex 0 (0, 0, 0)"), std::string::npos) << ed.status.message;
  EXPECT_NE(ed.status.message.find("the normals of its 4 faces span more than a hemisphere"), std::string::npos)
      << ed.status.message;
  EXPECT_NE(ed.status.message.find("146.6 degrees apart"), std::string::npos) << ed.status.message;
}

TEST(ExtrusionObstruction, NamesAFanWindingTwice) {
  // A flat fan wound twice, with rim point 5 moved back behind rim point 4: face 4 faces down
  // (no direction), and the fan still turns twice around the vertex.
  TriMesh mesh = wound_fan(16, 2);
  const double a = 2 * 2 * M_PI * 3.7 / 16;
  mesh.V.row(6) << 1.3 * std::cos(a), 1.3 * std::sin(a), 0;  // rim point 5 (face 4 is (0, 5, 6))
  const MatrixX3d fn = face_normals(mesh);
  ASSERT_LT(fn(4, 2), 0);
  const ExtrusionDirections ed = extrusion_directions(mesh);
  ASSERT_FALSE(ed.status.ok());
  EXPECT_EQ(ed.infeasible.front(), 0);
  EXPECT_NE(ed.status.message.find("its fan of 16 faces winds 2 times around it"), std::string::npos)
      << ed.status.message;
}
