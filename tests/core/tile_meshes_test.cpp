// Tests of core/mesh/tile_meshes.h: every tile lies in the unit box and spans it in (u, v), is
// manifold and consistently oriented with outward normals, its parts keep clear of each
// other, and the weave is periodic (what leaves the box at u = 1 enters it at u = 0).
#include "core/mesh/tile_meshes.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "core/mesh/mesh_checks.h"

namespace shellmaps {
namespace {

void expect_in_unit_box(const TriMesh& m, const std::string& what) {
  ASSERT_GT(m.num_faces(), 0) << what;
  const Eigen::Vector3d lo = m.V.colwise().minCoeff(), hi = m.V.colwise().maxCoeff();
  for (int a = 0; a < 3; ++a) {
    EXPECT_GE(lo[a], -1e-12) << what << " axis " << a;
    EXPECT_LE(hi[a], 1.0 + 1e-12) << what << " axis " << a;
  }
  EXPECT_GT(hi.x() - lo.x(), 0.85) << what;  // it covers the tile, not a corner of it
  EXPECT_GT(hi.y() - lo.y(), 0.85) << what;
  EXPECT_GT(hi.z() - lo.z(), 0.3) << what;   // and has relief in w
}

// Smallest distance between vertices of different face-connected parts (brute force).
double part_clearance(const TriMesh& m, int parts) {
  const int per = m.num_vertices() / parts;  // parts are appended one after another
  double best = 1e9;
  for (int i = 0; i < m.num_vertices(); ++i)
    for (int j = (i / per + 1) * per; j < m.num_vertices(); ++j) best = std::min(best, (m.V.row(i) - m.V.row(j)).norm());
  return best;
}

TEST(TileMeshes, ClosedTilesAreClosedOutwardAndInTheBox) {
  const std::pair<const char*, int> closed[] = {{"tile-spikes", 4}, {"tile-rings", 1}, {"tile-scales", 4}};
  for (const auto& [name, parts] : closed) {
    Status st;
    const TriMesh m = make_tile_mesh(name, &st);
    ASSERT_TRUE(st.ok()) << name;
    expect_in_unit_box(m, name);
    const MeshReport r = check_mesh(m);
    EXPECT_TRUE(r.closed()) << name;
    EXPECT_TRUE(r.manifold()) << name;
    EXPECT_TRUE(r.oriented) << name;
    EXPECT_EQ(r.components, parts) << name;
    EXPECT_TRUE(r.degenerate_faces.empty()) << name;
    EXPECT_GT(r.signed_volume, 0.0) << name;
    if (parts > 1) {
      EXPECT_GT(part_clearance(m, parts), 0.02) << name;
    }
  }
  // The ring's genus is 1; the volume of a torus is 2 pi^2 R r^2 (polygonized a little less).
  const TriMesh ring = make_rings_tile();
  EXPECT_EQ(check_mesh(ring).genus, 1);
  const double v = check_mesh(ring).signed_volume, exact = 2 * M_PI * M_PI * 0.31 * 0.16 * 0.16;
  EXPECT_LT(v, exact);
  EXPECT_GT(v, 0.97 * exact);
}

TEST(TileMeshes, WeaveStrandsFaceOutwardPassEachOtherAndArePeriodic) {
  const TriMesh m = make_weave_tile(48, 12);
  expect_in_unit_box(m, "weave");
  const MeshReport r = check_mesh(m);
  EXPECT_TRUE(r.manifold());
  EXPECT_TRUE(r.oriented);
  EXPECT_EQ(r.components, 4);
  EXPECT_EQ(r.boundary_loops, 8);  // each open tube ends at two faces of the box
  // Outward: a face's normal points away from its strand's centre line, recomputed here
  // from the documented curves (u strands at v = 0.25, 0.75; v strands at u = 0.25, 0.75).
  int inward = 0;
  for (int f = 0; f < m.num_faces(); ++f) {
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    const Eigen::Vector3d g = (a + b + c) / 3, n = (b - a).cross(c - a);
    Eigen::Vector3d centre;
    const bool along_u = std::abs(g.y() - 0.25) < 0.12 || std::abs(g.y() - 0.75) < 0.12;
    const bool along_v = std::abs(g.x() - 0.25) < 0.12 || std::abs(g.x() - 0.75) < 0.12;
    if (along_u && !along_v) {
      const double at = std::abs(g.y() - 0.25) < 0.12 ? 0.25 : 0.75, sign = at < 0.5 ? 1 : -1;
      centre = {g.x(), at, 0.5 + sign * 0.2 * std::sin(2 * M_PI * g.x())};
    } else if (along_v && !along_u) {
      const double at = std::abs(g.x() - 0.25) < 0.12 ? 0.25 : 0.75, sign = at < 0.5 ? 1 : -1;
      centre = {at, g.y(), 0.5 - sign * 0.2 * std::sin(2 * M_PI * g.y())};
    } else {
      continue;  // near a crossing: which strand is ambiguous from the position alone
    }
    inward += n.dot(g - centre) <= 0 ? 1 : 0;
  }
  EXPECT_EQ(inward, 0);
  EXPECT_GT(part_clearance(m, 4), 0.1);  // over-under: 0.4 between centre lines, r = 0.09
  // Periodic: the rim at u = 0 and the rim at u = 1 are the same points of (v, w).
  std::multiset<std::pair<long, long>> rim0, rim1;
  for (int i = 0; i < m.num_vertices(); ++i) {
    const auto key = std::make_pair(std::lround(m.V(i, 1) * 1e6), std::lround(m.V(i, 2) * 1e6));
    if (std::abs(m.V(i, 0)) < 1e-12) rim0.insert(key);
    if (std::abs(m.V(i, 0) - 1.0) < 1e-12) rim1.insert(key);
  }
  EXPECT_EQ(rim0.size(), 24u);  // 2 u strands x 12 around
  EXPECT_EQ(rim0, rim1);
}

TEST(TileMeshes, UnknownNameListsTheTiles) {
  Status st;
  EXPECT_EQ(make_tile_mesh("tile-lion", &st).num_faces(), 0);
  EXPECT_EQ(st.code, StatusCode::InvalidArgument);
  for (const auto& n : tile_meshes()) EXPECT_NE(st.message.find(n), std::string::npos) << n;
}

}  // namespace
}  // namespace shellmaps
