// Tests of core/mesh/procedural_meshes.h: every generated mesh is what its comment says
// (closed, manifold, consistently oriented, outward) and the documented counts hold.
#include "core/mesh/procedural_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "core/mesh/mesh_checks.h"

namespace shellmaps {
namespace {

void expect_closed_outward_genus(const TriMesh& m, int genus, const char* what) {
  const MeshReport r = check_mesh(m);
  EXPECT_TRUE(r.closed()) << what;
  EXPECT_TRUE(r.manifold()) << what;
  EXPECT_TRUE(r.oriented) << what;
  EXPECT_EQ(r.components, 1) << what;
  EXPECT_EQ(r.genus, genus) << what;
  EXPECT_TRUE(r.degenerate_faces.empty()) << what;
  EXPECT_TRUE(r.duplicate_faces.empty()) << what;
  EXPECT_TRUE(r.unreferenced_vertices.empty()) << what;
  EXPECT_GT(r.signed_volume, 0.0) << what;
  EXPECT_TRUE(validate_for_shell(m).ok()) << what << ": " << validate_for_shell(m).message;
}

// Largest height of a vertex above the plane of some face, relative to the mesh size:
// zero for a convex polyhedron, clearly positive for a concave one.
double concavity(const TriMesh& m) {
  const double size = (m.V.colwise().maxCoeff() - m.V.colwise().minCoeff()).norm();
  double worst = 0;
  for (int f = 0; f < m.num_faces(); ++f) {
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    worst = std::max(worst, ((m.V.rowwise() - a.transpose()) * n).maxCoeff());
  }
  return worst / size;
}

TEST(ProceduralMeshes, IcosphereCounts) {
  for (int s = 0; s <= 4; ++s) {
    const TriMesh m = make_icosphere(s, 2.0);
    const int p = 1 << (2 * s);
    EXPECT_EQ(m.num_vertices(), 10 * p + 2) << s;
    EXPECT_EQ(m.num_faces(), 20 * p) << s;
    EXPECT_NEAR((m.V.rowwise().norm().array() - 2.0).abs().maxCoeff(), 0.0, 1e-12);
    expect_closed_outward_genus(m, 0, "icosphere");
  }
  // The inscribed polyhedron's volume approaches the ball's from below.
  const double v4 = check_mesh(make_icosphere(4)).signed_volume;
  EXPECT_LT(v4, 4.0 / 3.0 * M_PI);
  EXPECT_GT(v4, 0.99 * 4.0 / 3.0 * M_PI);
}

TEST(ProceduralMeshes, TorusIsGenusOneWithTheRightVolume) {
  const double R = 1.0, r = 0.3;
  const TriMesh m = make_torus(R, r, 96, 48);
  EXPECT_EQ(m.num_vertices(), 96 * 48);
  expect_closed_outward_genus(m, 1, "torus");
  const double exact = 2 * M_PI * M_PI * R * r * r;
  EXPECT_NEAR(check_mesh(m).signed_volume / exact, 1.0, 0.01);
}

TEST(ProceduralMeshes, TorusKnotIsAClosedGenusOneTubeOfTheRightVolume) {
  const double r = 0.4;
  const TriMesh m = make_torus_knot(r, 240, 24);
  EXPECT_EQ(m.num_vertices(), 240 * 24);
  expect_closed_outward_genus(m, 1, "torus knot");
  // A tube of radius r around a curve of length L (r below its curvature radius) has volume
  // pi r^2 L; L from the knot's own formula, sampled finely.
  double length = 0;
  const auto c = [](double t) {
    return Eigen::Vector3d((2 + std::cos(3 * t)) * std::cos(2 * t), (2 + std::cos(3 * t)) * std::sin(2 * t),
                           -std::sin(3 * t));
  };
  for (int i = 0; i < 100000; ++i) length += (c(2 * M_PI * (i + 1) / 100000) - c(2 * M_PI * i / 100000)).norm();
  EXPECT_NEAR(check_mesh(m).signed_volume / (M_PI * r * r * length), 1.0, 0.03);
  // Every vertex lies at distance r from the curve's sampled points (nearest), within the sampling.
  double worst = 0;
  for (int i = 0; i < m.num_vertices(); i += 97) {
    double nearest = 1e300;
    for (int j = 0; j < 20000; ++j) nearest = std::min(nearest, (m.V.row(i).transpose() - c(2 * M_PI * j / 20000)).norm());
    worst = std::max(worst, std::abs(nearest - r));
  }
  EXPECT_LT(worst, 1e-3);
}

TEST(ProceduralMeshes, BumpySphereHasDeepConcavities) {
  const double amp = 0.4;
  const TriMesh m = make_bumpy_sphere(4, amp, 3.0, 1.5);
  const TriMesh ico = make_icosphere(4);
  EXPECT_EQ(m.num_vertices(), ico.num_vertices());
  EXPECT_EQ(m.F, ico.F);
  expect_closed_outward_genus(m, 0, "bumpy sphere");
  const Eigen::ArrayXd radius = m.V.rowwise().norm().array() / 1.5;
  EXPECT_GE(radius.minCoeff(), 1 - amp - 1e-12);
  EXPECT_LE(radius.maxCoeff(), 1 + amp + 1e-12);
  EXPECT_LT(radius.minCoeff(), 0.7);  // deep dents ...
  EXPECT_GT(radius.maxCoeff(), 1.3);  // ... and high bumps
  // Each vertex is moved along its own direction: the same direction as the icosphere's.
  for (int v = 0; v < m.num_vertices(); ++v)
    EXPECT_NEAR(m.V.row(v).normalized().dot(ico.V.row(v).normalized()), 1.0, 1e-12);
  EXPECT_GT(concavity(m), 0.1);
  EXPECT_LT(concavity(make_icosphere(3)), 1e-12);  // the probe itself: a convex mesh has none
}

TEST(ProceduralMeshes, ImplicitBlobIsClosedManifoldAndConcave) {
  const TriMesh m = make_implicit_blob(20);
  expect_closed_outward_genus(m, 0, "blob");
  EXPECT_GT(concavity(m), 0.03);
  // Refining the grid changes the enclosed volume little (the polygonization converges).
  const double v20 = check_mesh(m).signed_volume, v32 = check_mesh(make_implicit_blob(32)).signed_volume;
  EXPECT_NEAR(v20 / v32, 1.0, 0.01);
  // The big body alone is the unit ball; the lobes add to it: volume well above 4/3 pi.
  EXPECT_GT(v32, 1.2 * 4.0 / 3.0 * M_PI);
}

TEST(ProceduralMeshes, ImplicitBlobAtCoarseResolutionsStaysValid) {
  for (int res : {6, 9, 13}) {
    const MeshReport r = check_mesh(make_implicit_blob(res));
    EXPECT_TRUE(r.closed()) << res;
    EXPECT_TRUE(r.manifold()) << res;
    EXPECT_TRUE(r.oriented) << res;
    EXPECT_GT(r.signed_volume, 0.0) << res;
  }
}

TEST(ProceduralMeshes, UChannelIsOpenAndFacesIntoTheChannel) {
  const double gap = 0.2, depth = 1.0, length = 2.0;
  const TriMesh m = make_u_channel(gap, depth, length, 6, 10, 12);
  const MeshReport r = check_mesh(m);
  EXPECT_EQ(r.boundary_loops, 1);
  EXPECT_TRUE(r.manifold());
  EXPECT_TRUE(r.oriented);
  EXPECT_EQ(r.genus, 0);
  EXPECT_TRUE(validate_for_shell(m).ok());
  EXPECT_NEAR(m.V.col(0).minCoeff(), -gap / 2, 1e-15);
  EXPECT_NEAR(m.V.col(0).maxCoeff(), gap / 2, 1e-15);
  EXPECT_NEAR(m.V.col(2).maxCoeff(), depth, 1e-15);
  EXPECT_NEAR(m.V.col(1).maxCoeff(), length, 1e-15);
  // Area-weighted vertex normals point into the channel: towards the axis x = 0.
  MatrixX3d vn = MatrixX3d::Zero(m.num_vertices(), 3);
  for (int f = 0; f < m.num_faces(); ++f) {
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    for (int k = 0; k < 3; ++k) vn.row(m.F(f, k)) += n.transpose();
    const Eigen::Vector3d centroid = (a + b + c) / 3;
    Eigen::Vector3d inward(-centroid[0], 0, centroid[2] < 0 ? -centroid[2] : 0);
    EXPECT_GT(n.normalized().dot(inward.normalized()), 0.9) << f;
  }
  vn.rowwise().normalize();
  // A normal offset above gap/2 makes the walls cross; below gap/2 it does not. At
  // mid-height: the rightmost offset point of the left wall against the leftmost of the right.
  auto crossing = [&](double h) {
    double left_max = -1e9, right_min = 1e9;
    for (int v = 0; v < m.num_vertices(); ++v) {
      if (std::abs(m.V(v, 2) - 0.5) > 0.2) continue;
      const double x = m.V(v, 0) + h * vn(v, 0);
      if (m.V(v, 0) < 0)
        left_max = std::max(left_max, x);
      else
        right_min = std::min(right_min, x);
    }
    return left_max - right_min;  // > 0: the offset walls have crossed
  };
  EXPECT_GT(crossing(0.55 * gap), 0.0);
  EXPECT_LT(crossing(0.45 * gap), 0.0);
}

TEST(ProceduralMeshes, NamedMeshes) {
  const auto names = named_meshes();
  EXPECT_EQ(names.size(), 6u);
  for (const auto& name : names) {
    Status s = Status::Error(StatusCode::InvalidMesh, "not touched");
    const TriMesh m = make_named_mesh(name, &s);
    EXPECT_TRUE(s.ok()) << name;
    EXPECT_GE(m.num_faces(), 1000) << name;
    EXPECT_LE(m.num_faces(), 10000) << name;
    const MeshReport r = check_mesh(m);
    EXPECT_TRUE(r.manifold()) << name;
    EXPECT_TRUE(r.oriented) << name;
    EXPECT_TRUE(validate_for_shell(m).ok()) << name;
    if (r.closed()) {
      EXPECT_GT(r.signed_volume, 0.0) << name;
    }
  }
  EXPECT_TRUE(make_named_mesh("plane").has_uv());
  Status s;
  const TriMesh bad = make_named_mesh("teapot", &s);
  EXPECT_EQ(s.code, StatusCode::InvalidArgument);
  EXPECT_NE(s.message.find("teapot"), std::string::npos);
  EXPECT_NE(s.message.find("bumpy-sphere"), std::string::npos);
  EXPECT_EQ(bad.num_faces(), 0);
}

}  // namespace
}  // namespace shellmaps
