// Tests for analysis/average_distance.h (spec §9): concentric spheres, symmetry.
#include "analysis/average_distance.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh/procedural_meshes.h"

namespace shellmaps {
namespace {

TEST(AverageDistance, ConcentricSpheres) {
  const TriMesh s = make_icosphere(3, 1.0);
  for (double r2 : {1.1, 1.5, 0.8}) {
    const MatrixX3d V2 = s.V * r2;
    const AverageDistance d = average_distance(s.V, V2, s.F);
    // Vertices lie on the spheres; the chords' sagitta makes distances at most |r1-r2| and
    // close to it (icosphere 3: the flat facets sit within 0.5% of the radius).
    EXPECT_NEAR(d.mean, std::abs(r2 - 1.0), 0.01 * std::max(1.0, r2)) << r2;
    EXPECT_LE(d.max, std::abs(r2 - 1.0) + 1e-12) << r2;
    // Outward and inward: the vertex of the outer sphere sees the inner one at exactly |r1-r2|
    // (the vertex of the inner mesh is its closest point).
    if (r2 > 1.0) EXPECT_NEAR(d.mean_to_base, r2 - 1.0, 1e-9);
    else EXPECT_NEAR(d.mean_to_offset, 1.0 - r2, 1e-9);
  }
}

TEST(AverageDistance, SymmetricAndZeroOnItself) {
  const TriMesh s = make_torus(2.0, 0.5, 24, 12);
  MatrixX3d V2 = s.V;
  V2.col(2).array() += 0.05;
  const AverageDistance a = average_distance(s.V, V2, s.F), b = average_distance(V2, s.V, s.F);
  EXPECT_NEAR(a.mean, b.mean, 1e-12);
  EXPECT_GT(a.mean, 0.0);
  EXPECT_LE(a.max, 0.05 + 1e-12);
  EXPECT_NEAR(average_distance(s.V, s.V, s.F).mean, 0.0, 1e-12);
}

TEST(AverageDistance, ShellLayersZeroAndK) {
  const TriMesh s = make_icosphere(2, 1.0);
  Shell sh;
  sh.base_vertices = s.num_vertices();
  sh.layers = 2;
  sh.X.resize(3 * s.num_vertices(), 3);
  sh.X.topRows(s.num_vertices()) = s.V;
  sh.X.middleRows(s.num_vertices(), s.num_vertices()) = s.V * 1.05;
  sh.X.bottomRows(s.num_vertices()) = s.V * 1.2;
  EXPECT_NEAR(shell_average_distance(sh, s.F).mean_to_base, 0.2, 1e-9);
}

}  // namespace
}  // namespace shellmaps
