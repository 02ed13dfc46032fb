// Tests of core/texture/cross_field.h: on a flat patch with jittered vertices the smoothest
// cross field is parallel (one direction mod 90 degrees in world coordinates) with no
// singularity; on a torus of revolution the field aligned with the principal curvatures has no
// singularity and follows the parallels and meridians (the symmetry of the surface), and is
// less smooth than the eigenvector, whose indices add up to 0; on genus-0 shapes its indices add up to 2 (Poincaré-
// Hopf: 8 quarter turns), each a quarter turn, and recounting them from the field's turns
// across edges and the angle defects (cross_field_turn) gives the same vertices.
#include "core/texture/cross_field.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <complex>
#include <random>

#include "core/mesh/procedural_meshes.h"

namespace shellmaps {
namespace {

TEST(CrossField, AFlatPatchGetsAParallelField) {
  TriMesh m = make_planar_patch(12, 9, 1.2, 0.9);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.03, 0.03);
  for (int v = 0; v < m.num_vertices(); ++v)
    if (m.V(v, 0) > 1e-9 && m.V(v, 0) < 1.2 - 1e-9 && m.V(v, 1) > 1e-9 && m.V(v, 1) < 0.9 - 1e-9) {
      m.V(v, 0) += jitter(rng);
      m.V(v, 1) += jitter(rng);
    }
  const CrossField c = smoothest_cross_field(m);
  ASSERT_TRUE(c.status.ok()) << c.status.message;
  EXPECT_TRUE(c.singularities.empty());
  EXPECT_EQ(c.index_sum, 0);
  EXPECT_LT(c.smoothness, 1e-6);
  const std::complex<double> first = std::polar(1.0, 4 * std::atan2(c.direction(0, 1), c.direction(0, 0)));
  for (int f = 0; f < m.num_faces(); ++f) {
    EXPECT_NEAR(c.direction.row(f).norm(), 1, 1e-12);
    EXPECT_NEAR(c.direction(f, 2), 0, 1e-12);
    EXPECT_LT(std::abs(std::polar(1.0, 4 * std::atan2(c.direction(f, 1), c.direction(f, 0))) - first), 1e-4) << f;
  }
}

TEST(CrossField, ATorusHasNoSingularityAndFollowsItsParallels) {
  const TriMesh m = make_torus(1.0, 0.4, 40, 16);
  // The smoothest field of a thick torus pairs singularities (+ and - quarters, adding up to 0);
  // aligned with the principal curvatures it has none and follows the parallels.
  const CrossField smoothest = smoothest_cross_field(m);
  ASSERT_TRUE(smoothest.status.ok()) << smoothest.status.message;
  EXPECT_EQ(smoothest.index_sum, 0);
  CrossFieldOptions aligned;
  aligned.align_to_curvature = true;
  const CrossField c = smoothest_cross_field(m, aligned);
  ASSERT_TRUE(c.status.ok()) << c.status.message;
  EXPECT_TRUE(c.singularities.empty());
  EXPECT_EQ(c.index_sum, 0);
  EXPECT_GT(c.smoothness, smoothest.smoothness);  // the eigenvector is the smoothest unit field
  double worst = 0, mean = 0;  // the angle to the nearest of the parallel and the meridian
  for (int f = 0; f < m.num_faces(); ++f) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int j = 0; j < 3; ++j) centre += m.V.row(m.F(f, j)).transpose() / 3;
    const Eigen::Vector3d parallel = Eigen::Vector3d(-centre.y(), centre.x(), 0).normalized();
    const Eigen::Vector3d d = c.direction.row(f);
    const double a = std::atan2(d.cross(parallel).norm(), d.dot(parallel));
    const double off = std::abs(a - M_PI / 2 * std::round(a / (M_PI / 2)));
    worst = std::max(worst, off);
    mean += off / m.num_faces();
  }
  EXPECT_LT(worst, 0.1);  // radians; the triangles' diagonals tilt it by a few degrees
  EXPECT_LT(mean, 0.05);
}

TEST(CrossField, GenusZeroIndicesAddUpToTwo) {
  for (const TriMesh& m : {make_icosphere(2), make_bumpy_sphere(2)}) {
    const CrossField c = smoothest_cross_field(m);
    ASSERT_TRUE(c.status.ok()) << c.status.message;
    EXPECT_EQ(c.index_sum, 8);
    // Recount: around each vertex, the turns across its edges plus its angle defect.
    std::vector<double> sum(static_cast<size_t>(m.num_vertices()), 0.0);
    std::vector<int> count(static_cast<size_t>(m.num_vertices()), 0);
    for (int f = 0; f < m.num_faces(); ++f)
      for (int g = 0; g < m.num_faces(); ++g) {
        if (g == f) continue;
        for (int j = 0; j < 3; ++j) {
          const int v = m.F(f, j), w = m.F(f, (j + 2) % 3);  // f's edge (w, v), crossed ccw about v
          for (int l = 0; l < 3; ++l)
            if (m.F(g, l) == v && m.F(g, (l + 1) % 3) == w) sum[static_cast<size_t>(v)] += cross_field_turn(m, c.angle, f, g, v, w);
        }
      }
    for (int f = 0; f < m.num_faces(); ++f)
      for (int j = 0; j < 3; ++j) {
        const Eigen::Vector3d p = m.V.row(m.F(f, j)), a = m.V.row(m.F(f, (j + 1) % 3)), b = m.V.row(m.F(f, (j + 2) % 3));
        sum[static_cast<size_t>(m.F(f, j))] -= std::acos(std::clamp((a - p).normalized().dot((b - p).normalized()), -1.0, 1.0));
        ++count[static_cast<size_t>(m.F(f, j))];
      }
    int singular = 0;
    for (int v = 0; v < m.num_vertices(); ++v) {
      const double quarters = (2 * M_PI + sum[static_cast<size_t>(v)]) / (M_PI / 2);
      EXPECT_NEAR(quarters, std::round(quarters), 1e-6) << v;
      EXPECT_EQ(static_cast<int>(std::lround(quarters)), c.index[v]) << v;
      EXPECT_LE(std::abs(c.index[v]), 1) << v;
      singular += c.index[v] != 0;
    }
    EXPECT_EQ(singular, static_cast<int>(c.singularities.size()));
    EXPECT_GE(singular, 8);
  }
}

}  // namespace
}  // namespace shellmaps
