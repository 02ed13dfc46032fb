// Shells of meshes with folds (spec §10): every method that prevents intersections builds a
// valid shell (exact detection, no inverted tet against the texture corners), pins exactly the
// vertices without a valid extrusion direction, and keeps the old 1-ring thick.
#include "core/generation/pinned_shell.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/offset/extrusion_directions.h"
#include "core/shell/pinned_corners.h"
#include "core/mesh/procedural_meshes.h"
#include "core/validity/shell_intersections.h"
#include "core/stretch/tet_stretch.h"

using namespace shellmaps;

namespace {

// A fan around apex 0 at the origin whose rim (unit radius, angles in degrees, heights z) folds
// back at 150 degrees over the faces before it, stacked above them (embedded: no two faces
// cross); with the rim point at 225 degrees instead the fold is flattened (a star fan). `lift`
// scales the heights: at 1 the stacked sheets are 0.03 to 0.05 apart at the rim, at 10 they
// are farther apart than the shell is thick.
TriMesh folded_fan(double back_angle, double lift = 1) {
  const double a[6] = {0, 100, 200, back_angle, 250, 330}, z[6] = {0, 0, 0, 0.03 * lift, 0.05 * lift, -0.3 * lift};
  TriMesh m;
  m.V.resize(7, 3);
  m.V.row(0) << 0, 0, 0;
  for (int j = 0; j < 6; ++j) m.V.row(j + 1) << std::cos(a[j] * M_PI / 180), std::sin(a[j] * M_PI / 180), z[j];
  m.F.resize(6, 3);
  for (int j = 0; j < 6; ++j) m.F.row(j) << 0, 1 + j, 1 + (j + 1) % 6;
  return m;
}

// A strip folded along x = 0 by `angle` degrees between the normals of its halves (180: flat).
TriMesh creased_strip(double normal_angle_deg, bool flip = false) {
  TriMesh m = make_planar_patch(6, 2, 2.0, 1.0);
  const double t = (180.0 - normal_angle_deg) * M_PI / 180.0;  // the angle between the halves
  for (int i = 0; i < m.num_vertices(); ++i) {
    const double x = m.V(i, 0) - 1.0;
    m.V.row(i) << (x <= 0 ? x : -x * std::cos(t)), m.V(i, 1), (x <= 0 ? 0.0 : x * std::sin(t));
  }
  if (flip) m.F.col(1).swap(m.F.col(2));
  m.UV.resize(0, 6);
  return m;
}

ShellOptions options_for(OffsetMethod method) {
  ShellOptions o;
  o.method = method;
  o.height = 0.05;
  o.prevent_intersections = true;
  o.texture = TextureSpaceKind::Intrinsic;
  return o;
}

void expect_valid_pinned_shell(const TriMesh& mesh, OffsetMethod method, const std::string& what) {
  SCOPED_TRACE(what + " / " + to_string(method));
  const ShellResult r = generate_shell(mesh, options_for(method));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.pinned_vertices, extrusion_directions(mesh).infeasible);  // exactly those without a direction
  const ShellIntersections det = detect_shell_intersections(r.shell);
  EXPECT_TRUE(det.valid()) << det.offset_pairs.size() << " " << det.base_pairs.size() << " "
                           << det.inverted_tets.size();
  // One pinned tet per layer of every prism with a pinned corner, none elsewhere.
  const std::vector<char> pinned = pinned_shell_vertices(r.shell);
  int corners = 0;
  for (int f = 0; f < r.shell.base_faces; ++f)
    for (int c = 0; c < 3; ++c) {
      const int v = (r.refined_faces ? r.refined_base : mesh).F(f, c);
      corners += pinned[v];
    }
  EXPECT_EQ(static_cast<int>(det.pinned_tets.size()), corners * r.shell.layers);
  for (int p : r.pinned_vertices) EXPECT_TRUE(pinned[p]) << p;
  const GlobalStretch g = global_stretch(r.shell);
  EXPECT_EQ(g.inverted, 0);
  EXPECT_TRUE(std::isfinite(g.l2) && g.l2 >= 1.0) << g.l2;
}

const OffsetMethod kMethods[] = {OffsetMethod::Barrier, OffsetMethod::Poisson, OffsetMethod::PoissonLsq,
                                 OffsetMethod::Normal, OffsetMethod::DistanceGradient};

}  // namespace

TEST(PinnedShell, EveryMethodPinsAFoldedFan) {
  const TriMesh mesh = folded_fan(150);
  ASSERT_EQ(extrusion_directions(mesh).infeasible, std::vector<int>{0});
  for (OffsetMethod m : kMethods) expect_valid_pinned_shell(mesh, m, "folded fan");
  // The flattened fan has a direction everywhere and is not refined.
  const TriMesh flat = folded_fan(225);
  ASSERT_TRUE(extrusion_directions(flat).infeasible.empty());
  const ShellResult r = generate_shell(flat, options_for(OffsetMethod::Poisson));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.refined_faces, 0);
  EXPECT_EQ(r.shell.base_vertices, flat.num_vertices());
}

TEST(PinnedShell, LayersAndUVTextureCollapseAtThePin) {
  ShellOptions o = options_for(OffsetMethod::Poisson);
  o.layers = 2;
  o.texture = TextureSpaceKind::LSCM;  // a UV texture space: w = 0 at the pinned corners
  const TriMesh mesh = folded_fan(150);
  const ShellResult r = generate_shell(mesh, o);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_EQ(r.pinned_vertices, std::vector<int>{0});
  EXPECT_EQ(r.refined_faces, 6);
  EXPECT_EQ(r.refined_base.num_faces(), 6 * 3);  // one pinned corner each: the corner triangle and a quad
  const int n = r.shell.base_vertices;
  for (int t = 0; t < r.shell.num_tets(); ++t)
    for (int q = 0; q < 4; ++q)
      if (r.shell.T(t, q) % n == 0) {
        EXPECT_EQ(r.shell.texture_corners(t, 3 * q + 2), 0.0);
      }
  for (int l = 1; l <= 2; ++l) EXPECT_EQ(r.shell.X.row(l * n), r.shell.X.row(0));
  const ShellIntersections det = detect_shell_intersections(r.shell);
  EXPECT_TRUE(det.valid());
  EXPECT_EQ(det.pinned_tets.size(), 6u * 2);
  const GlobalStretch g = global_stretch(r.shell);
  EXPECT_EQ(g.inverted, 0);
  EXPECT_TRUE(std::isfinite(g.l2)) << g.l2;
}

TEST(PinnedShell, CreasesThatKeepADirectionAreNotPinned) {
  for (bool flip : {false, true}) {  // a 176-degree crease folded inward, and the same as a fin
    const TriMesh mesh = creased_strip(176.0, flip);
    ASSERT_TRUE(extrusion_directions(mesh).infeasible.empty());
    for (OffsetMethod m : kMethods) expect_valid_pinned_shell(mesh, m, flip ? "fin" : "crease");
  }
}

TEST(PinnedShell, ABaseThatCrossesItselfAtTheFoldIsNamed) {
  // Apex 0 with rim (0.3, +-0.3, +-1): no direction at 0, and faces 1 and 3 cross each other
  // along the segment from the apex to (0.3, 0, 0), so no shell is valid at any height.
  TriMesh m;
  m.V.resize(5, 3);
  m.V << 0, 0, 0, 0.3, 0.3, 1, 0.3, -0.3, 1, 0.3, 0.3, -1, 0.3, -0.3, -1;
  m.F.resize(4, 3);
  m.F << 0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 1;
  const ShellResult r = generate_shell(m, options_for(OffsetMethod::Normal));
  ASSERT_FALSE(r.status.ok());
  EXPECT_EQ(r.status.vertex, 0);
  EXPECT_NE(r.status.message.find("no valid shell exists at base vertex 0"), std::string::npos) << r.status.message;
  EXPECT_NE(r.status.message.find("the base surface crosses itself there (faces 1 and 3)"), std::string::npos)
      << r.status.message;
}

namespace {

// Mean offset (layer k) over base vertices 1..6, the old 1-ring of the fan's apex 0.
double ring_thickness(const ShellResult& r) {
  const Shell& s = r.shell;
  double sum = 0;
  for (int i = 1; i <= 6; ++i) sum += (s.X.row(s.point_id(s.layers, i)) - s.X.row(i)).norm();
  return sum / 6;
}

}  // namespace

TEST(PinnedShell, BarrierDescendsWithThePinFixed) {
  const TriMesh mesh = folded_fan(150);
  for (int layers : {1, 2}) {
    SCOPED_TRACE(layers);
    ShellOptions o = options_for(OffsetMethod::Barrier);
    o.layers = layers;
    o.barrier_poisson_guard = false;  // the barrier's own shell
    if (layers == 2) o.barrier.solver = BarrierSolver::Sobolev;  // both descent directions
    const ShellResult r = generate_shell(mesh, o);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_FALSE(r.guard_kept_poisson);
    EXPECT_GT(r.iterations, 0);
    ASSERT_EQ(r.pinned_vertices, std::vector<int>{0});
    const int n = r.shell.base_vertices;
    for (int l = 1; l <= layers; ++l) EXPECT_EQ(r.shell.X.row(l * n), r.shell.X.row(0));
    const ShellIntersections det = detect_shell_intersections(r.shell);
    EXPECT_TRUE(det.valid());
    // Exactly the tet with the zero edge over 0 in every layer of the 6 prisms around it.
    std::vector<int> expected;
    for (int t = 0; t < r.shell.num_tets(); ++t)
      for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b)
          if (r.shell.T(t, a) % n == 0 && r.shell.T(t, b) % n == 0) expected.push_back(t);
    EXPECT_EQ(det.pinned_tets, expected);
    EXPECT_EQ(det.pinned_tets.size(), 6u * layers);
    const GlobalStretch g = global_stretch(r.shell);
    EXPECT_EQ(g.inverted, 0);
    EXPECT_TRUE(std::isfinite(g.l2) && g.l2 >= 1.0) << g.l2;
  }
}

TEST(PinnedShell, TheOldRingKeepsHalfTheFlatThickness) {
  // The pin costs the old 1-ring little: at least half the mean thickness it gets with the fold
  // flattened, by every method. (With the sheets 0.03 apart, lift 1, no valid shell of height
  // 0.14 fits between them: there the gap bounds the thickness, pinned or not.)
  for (OffsetMethod m : kMethods) {
    SCOPED_TRACE(to_string(m));
    ShellOptions o = options_for(m);
    o.barrier_poisson_guard = false;
    const ShellResult folded = generate_shell(folded_fan(150, 10), o);
    const ShellResult flat = generate_shell(folded_fan(225, 10), o);
    ASSERT_TRUE(folded.status.ok()) << folded.status.message;
    ASSERT_TRUE(flat.status.ok()) << flat.status.message;
    ASSERT_EQ(folded.pinned_vertices, std::vector<int>{0});
    ASSERT_TRUE(flat.pinned_vertices.empty());
    EXPECT_GE(ring_thickness(folded), 0.5 * ring_thickness(flat)) << ring_thickness(folded) << " vs " << ring_thickness(flat);
    EXPECT_TRUE(detect_shell_intersections(folded.shell).valid());
  }
}
