// Tests of core/geometry/regularized_distance.h: over a plane phi = z^2 + const, so grad phi = 2 z e_z
// exactly (a quadratic's central differences and a linear field's trilinear interpolation
// are exact); around a sphere grad phi is radial and outward; across the medial plane
// between two parallel planes it turns continuously (no jump of the direction); outside the
// grid it is zero.
#include "core/geometry/regularized_distance.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh/procedural_meshes.h"

namespace shellmaps {
namespace {

TEST(RegularizedDistance, ExactOverAPlane) {
  const TriMesh m = make_planar_patch(8, 8, 10.0, 10.0);
  const ClosestPointQuery q(m.V, m.F);
  const RegularizedDistance phi(q, {0, 0, 0}, {10, 10, 0}, 1.0, 0.3, 0.15);
  EXPECT_GE(phi.sigma(), 0.3);
  for (double z : {0.05, 0.4, 0.93})
    for (double x : {4.1, 5.0, 6.3}) {
      const Eigen::Vector3d g = phi.gradient({x, 5.2, z});
      EXPECT_NEAR((g - Eigen::Vector3d(0, 0, 2 * z)).norm(), 0.0, 1e-9) << x << " " << z;
    }
  EXPECT_EQ(phi.gradient({-50, 0, 0}), Eigen::Vector3d::Zero());
}

TEST(RegularizedDistance, RadialAroundASphere) {
  const TriMesh m = make_icosphere(3);
  const ClosestPointQuery q(m.V, m.F);
  const RegularizedDistance phi(q, {-1, -1, -1}, {1, 1, 1}, 0.3, 0.1, 0.05, 40);
  for (const Eigen::Vector3d& dir : {Eigen::Vector3d(1, 0.3, -0.2), Eigen::Vector3d(-0.5, 0.8, 0.4)}) {
    const Eigen::Vector3d x = 1.25 * dir.normalized();
    const Eigen::Vector3d g = phi.gradient(x);
    EXPECT_GT(g.normalized().dot(x.normalized()), 0.999);
    EXPECT_NEAR(g.norm(), 2 * 0.25, 0.05);  // 2 d, up to the sphere's curvature at scale sigma
  }
}

TEST(RegularizedDistance, TurnsContinuouslyAcrossAMedialPlane) {
  // Two parallel planes z = 0 (normal +z) and z = 1 (normal -z): grad d jumps from +z to -z
  // at z = 0.5; grad phi passes through zero there linearly instead.
  TriMesh a = make_planar_patch(6, 6, 6.0, 6.0), b = a;
  b.V.col(2).setConstant(1.0);
  for (int f = 0; f < b.num_faces(); ++f) std::swap(b.F(f, 1), b.F(f, 2));
  TriMesh m = a;
  m.V.conservativeResize(a.num_vertices() * 2, 3);
  m.V.bottomRows(a.num_vertices()) = b.V;
  m.F.conservativeResize(a.num_faces() * 2, 3);
  m.F.bottomRows(a.num_faces()) = b.F.array() + a.num_vertices();
  const ClosestPointQuery q(m.V, m.F);
  const RegularizedDistance phi(q, {0, 0, 0}, {6, 6, 1}, 0.5, 0.2, 0.05);
  double last = phi.gradient({3, 3, 0.3}).z();
  EXPECT_GT(last, 0.0);
  for (double z = 0.32; z <= 0.7; z += 0.02) {
    const double g = phi.gradient({3, 3, z}).z();
    EXPECT_LT(std::abs(g - last), 0.1) << z;  // no jump (grad d^2 = 2 d grad d jumps by 2)
    last = g;
  }
  EXPECT_LT(last, 0.0);
  EXPECT_NEAR(phi.gradient({3, 3, 0.5}).z(), 0.0, 1e-9);
}

}  // namespace
}  // namespace shellmaps
