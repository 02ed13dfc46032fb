// Tests of core/texture/texture_optimizer.h (spec §7): a planar shell whose interior top-layer texture
// vertices were randomly perturbed, with one chart and with a mirrored second chart.
#include "core/texture/texture_optimizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <array>
#include <map>
#include <random>
#include <set>

#include "core/mesh/procedural_meshes.h"
#include "core/generation/shell_generation.h"
#include "core/stretch/tet_stretch.h"
#include "support/cut_cylinder.h"

namespace shellmaps {
namespace {

// A planar nx x nx patch over [0,1]^2, its normal-offset shell (a perfect, undistorted shell map)
// in the UV texture space. mirror: faces with centroid x > 1/2 get u = 2 - x (a mirrored chart).
Shell planar_shell(int nx, int layers, bool mirror) {
  TriMesh mesh = make_planar_patch(nx, nx);
  if (mirror) {
    for (int f = 0; f < mesh.num_faces(); ++f) {
      double cx = 0;
      for (int c = 0; c < 3; ++c) cx += mesh.V(mesh.F(f, c), 0) / 3;
      if (cx > 0.5)
        for (int c = 0; c < 3; ++c) mesh.UV(f, 2 * c) = 2.0 - mesh.UV(f, 2 * c);
    }
  }
  ShellOptions o;
  o.method = OffsetMethod::Normal;
  o.height = 0.1;
  o.height_is_fraction = false;
  o.layers = layers;
  o.texture = TextureSpaceKind::UV;
  ShellResult r = generate_shell(mesh, o);
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  return r.shell;
}

bool on_patch_boundary(const Shell& s, int i) {
  const double x = s.X(i, 0), y = s.X(i, 1);
  return std::abs(x) < 1e-12 || std::abs(y) < 1e-12 || std::abs(x - 1) < 1e-12 || std::abs(y - 1) < 1e-12;
}
bool on_seam(const Shell& s, int i) { return std::abs(s.X(i, 0) - 0.5) < 1e-12; }

// Moves every upper-layer (l >= 1) texture vertex off the patch boundary and the seam by a
// random offset of up to amp grid cells in u and v (the same offset for all its corners).
void perturb(Shell& s, int nx, double amp, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-amp / nx, amp / nx);
  const int n = s.base_vertices;
  std::vector<std::array<double, 2>> d(s.num_points());
  for (auto& x : d) x = {U(rng), U(rng)};
  for (int t = 0; t < s.num_tets(); ++t)
    for (int q = 0; q < 4; ++q) {
      const int g = s.T(t, q), i = g % n;
      if (g < n || on_patch_boundary(s, i) || on_seam(s, i)) continue;
      const double sign = s.texture_orientation.size() ? s.texture_orientation[t] : 1;
      s.texture_corners(t, 3 * q) += sign * d[g][0];  // mirrored chart: mirrored offset (any offset would do)
      s.texture_corners(t, 3 * q + 1) += d[g][1];
    }
}

GlobalStretch measure(const Shell& s, const MatrixX12d& tc) {
  Shell c = s;
  c.texture_corners = tc;
  return global_stretch(c);
}

TEST(TextureOptimizer, ThePerfectPlanarShellIsAtTheLowerBound) {
  const Shell s = planar_shell(6, 1, false);
  const GlobalStretch g = measure(s, s.texture_corners);
  EXPECT_NEAR(g.l2, 1.0, 1e-12);
  const TextureOptimizerResult r = optimize_texture_space(s);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.accepted_moves, 0);  // nothing lies below the bound L2n = 1 (spec §6)
  EXPECT_EQ(r.texture_corners, s.texture_corners);
}

TEST(TextureOptimizer, RemovesMostOfARandomPerturbationAndKeepsTheBoundary) {
  const int nx = 8;
  Shell s = planar_shell(nx, 1, false);
  perturb(s, nx, 0.3, 7);
  const GlobalStretch before = measure(s, s.texture_corners);
  ASSERT_EQ(before.inverted, 0);
  ASSERT_GT(before.l2, 1.02);
  TextureOptimizerOptions o;
  o.iterations = 15;
  const TextureOptimizerResult r = optimize_texture_space(s, o);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.charts, 1);
  EXPECT_EQ(r.movable_vertices, (nx - 1) * (nx - 1));
  EXPECT_EQ(r.fixed_boundary_vertices, 4 * nx);
  EXPECT_NEAR(r.before.l2, before.l2, 1e-12);
  const GlobalStretch after = measure(s, r.texture_corners);
  EXPECT_NEAR(r.after.l2, after.l2, 1e-12);
  EXPECT_EQ(after.inverted, 0);
  EXPECT_LT(after.l2 - 1.0, 0.1 * (before.l2 - 1.0)) << before.l2 << " -> " << after.l2;
  EXPECT_GT(r.moved_vertices, 0);
  // Base layer, chart boundary and every w stay exactly as they were.
  const int n = s.base_vertices;
  for (int t = 0; t < s.num_tets(); ++t)
    for (int q = 0; q < 4; ++q) {
      const int g = s.T(t, q);
      EXPECT_EQ(r.texture_corners(t, 3 * q + 2), s.texture_corners(t, 3 * q + 2));
      if (g < n || on_patch_boundary(s, g % n)) {
        EXPECT_EQ(r.texture_corners(t, 3 * q), s.texture_corners(t, 3 * q)) << "tet " << t << " corner " << q;
        EXPECT_EQ(r.texture_corners(t, 3 * q + 1), s.texture_corners(t, 3 * q + 1));
      }
    }
}

TEST(TextureOptimizer, NoAcceptedMoveIncreasesL2nAndSeamsStayConsistent) {
  const int nx = 6;
  Shell s = planar_shell(nx, 1, false);
  perturb(s, nx, 0.3, 11);
  TextureOptimizerOptions o;
  o.iterations = 5;
  o.record_moves = true;
  const TextureOptimizerResult r = optimize_texture_space(s, o);
  ASSERT_TRUE(r.status.ok());
  ASSERT_FALSE(r.accepted_l2n.empty());
  EXPECT_EQ(static_cast<long long>(r.accepted_l2n.size()), r.accepted_moves);
  EXPECT_LT(r.accepted_l2n.front(), r.before.l2);
  for (size_t j = 1; j < r.accepted_l2n.size(); ++j) EXPECT_LT(r.accepted_l2n[j], r.accepted_l2n[j - 1]);
  ASSERT_EQ(r.l2n_per_iteration.size(), 5u);
  double prev = r.before.l2;
  for (double v : r.l2n_per_iteration) {
    EXPECT_LE(v, prev * (1 + 1e-12));
    prev = v;
  }
  EXPECT_NEAR(r.l2n_per_iteration.back(), r.after.l2, 1e-12 * r.after.l2);
  EXPECT_NEAR(r.accepted_l2n.back(), r.after.l2, 1e-10 * r.after.l2);  // incremental sums == exact sums
  // Every corner of one shell point carries one (u, v) (a single chart).
  std::map<int, std::pair<double, double>> uv;
  for (int t = 0; t < s.num_tets(); ++t)
    for (int q = 0; q < 4; ++q) {
      auto it = uv.emplace(s.T(t, q), std::make_pair(r.texture_corners(t, 3 * q), r.texture_corners(t, 3 * q + 1)));
      EXPECT_EQ(it.first->second.first, r.texture_corners(t, 3 * q));
      EXPECT_EQ(it.first->second.second, r.texture_corners(t, 3 * q + 1));
    }
}

TEST(TextureOptimizer, ChartMeetingItselfIsOptimizedAndItsSeamStaysATranslation) {
  // A cylinder cut once: one chart whose seam vertices have two UVs (u = 0 and u = 1). The
  // optimizer accepts it, lowers L2n of a perturbed upper layer, and the two copies of every
  // seam vertex still differ by the seam's transition, the translation by 1 in u.
  const int nu = 16, nv = 4;
  ShellOptions so;
  so.method = OffsetMethod::Normal;
  so.height = 0.1;
  so.height_is_fraction = false;
  so.texture = TextureSpaceKind::UV;
  ShellResult g = generate_shell(test::cut_cylinder(nu, nv), so);
  ASSERT_TRUE(g.status.ok()) << g.status.message;
  Shell& s = g.shell;
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> U(-0.3 / nu, 0.3 / nu);
  const int n = s.base_vertices;
  std::vector<std::array<double, 2>> d(s.num_points());
  for (auto& x : d) x = {U(rng), U(rng) * nu / nv};
  for (int t = 0; t < s.num_tets(); ++t)
    for (int q = 0; q < 4; ++q) {
      const int p = s.T(t, q), i = p % n, col = i % nu, row = i / nu;
      if (p < n || col == 0 || row == 0 || row == nv) continue;  // the seam and the rims stay
      s.texture_corners(t, 3 * q) += d[p][0];
      s.texture_corners(t, 3 * q + 1) += d[p][1];
    }
  TextureOptimizerOptions o;
  o.iterations = 4;
  const TextureOptimizerResult r = optimize_texture_space(s, o);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.charts, 1);
  EXPECT_LT(r.after.l2, r.before.l2);
  EXPECT_GT(r.accepted_moves, 0);
  // Per shell point on the seam: its (u, v) copies are {u0, u0 + 1} with one v.
  std::map<int, std::vector<std::pair<double, double>>> copies;
  for (int t = 0; t < s.num_tets(); ++t)
    for (int q = 0; q < 4; ++q)
      if (s.T(t, q) % n % nu == 0)
        copies[s.T(t, q)].push_back({r.texture_corners(t, 3 * q), r.texture_corners(t, 3 * q + 1)});
  ASSERT_FALSE(copies.empty());
  for (const auto& [p, uv] : copies) {
    double lo = uv[0].first, hi = uv[0].first;
    for (const auto& c : uv) {
      lo = std::min(lo, c.first), hi = std::max(hi, c.first);
      EXPECT_EQ(c.second, uv[0].second) << "point " << p;
      EXPECT_TRUE(c.first == lo || c.first == hi);
    }
    EXPECT_NEAR(hi - lo, 1.0, 1e-12) << "point " << p;
  }
}

TEST(TextureOptimizer, SameSeedSameResult) {
  const int nx = 6;
  Shell s = planar_shell(nx, 1, false);
  perturb(s, nx, 0.3, 3);
  TextureOptimizerOptions o;
  o.iterations = 3;
  o.seed = 42;
  const TextureOptimizerResult a = optimize_texture_space(s, o), b = optimize_texture_space(s, o);
  EXPECT_EQ(a.texture_corners, b.texture_corners);
  EXPECT_EQ(a.accepted_moves, b.accepted_moves);
  o.seed = 43;
  const TextureOptimizerResult c = optimize_texture_space(s, o);
  EXPECT_NE(a.texture_corners, c.texture_corners);  // the directions come from the seed
  EXPECT_LT(c.after.l2, c.before.l2);
}

TEST(TextureOptimizer, MirroredChartIsNotInvertedAndItsSeamStaysFixed) {
  const int nx = 8;
  Shell s = planar_shell(nx, 1, true);
  const GlobalStretch perfect = measure(s, s.texture_corners);
  EXPECT_EQ(perfect.inverted, 0);  // per-chart orientation: a mirrored perfect chart is not inverted
  EXPECT_NEAR(perfect.l2, 1.0, 1e-12);
  std::set<int> signs(s.texture_orientation.data(), s.texture_orientation.data() + s.texture_orientation.size());
  EXPECT_EQ(signs, (std::set<int>{-1, 1}));
  perturb(s, nx, 0.3, 5);
  const GlobalStretch before = measure(s, s.texture_corners);
  ASSERT_EQ(before.inverted, 0);
  TextureOptimizerOptions o;
  o.iterations = 10;
  const TextureOptimizerResult r = optimize_texture_space(s, o);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.charts, 2);
  // Two charts of 3 x 7 interior vertices each... the seam column is chart boundary in both.
  EXPECT_EQ(r.movable_vertices, 2 * (nx / 2 - 1) * (nx - 1));
  EXPECT_EQ(r.after.inverted, 0);
  EXPECT_LT(r.after.l2 - 1.0, 0.2 * (before.l2 - 1.0)) << before.l2 << " -> " << r.after.l2;
  const int n = s.base_vertices;
  for (int t = 0; t < s.num_tets(); ++t)
    for (int q = 0; q < 4; ++q) {
      const int i = s.T(t, q) % n;
      if (on_seam(s, i) || on_patch_boundary(s, i)) {
        EXPECT_EQ(r.texture_corners(t, 3 * q), s.texture_corners(t, 3 * q));
        EXPECT_EQ(r.texture_corners(t, 3 * q + 1), s.texture_corners(t, 3 * q + 1));
      }
    }
}

TEST(TextureOptimizer, AllLayersMovesTheMiddleLayerInItsPlane) {
  const int nx = 6;
  Shell s = planar_shell(nx, 2, false);
  perturb(s, nx, 0.25, 9);
  TextureOptimizerOptions o;
  o.iterations = 6;
  const TextureOptimizerResult top = optimize_texture_space(s, o);
  o.all_layers = true;
  const TextureOptimizerResult all = optimize_texture_space(s, o);
  ASSERT_TRUE(top.status.ok() && all.status.ok());
  EXPECT_EQ(top.movable_vertices, (nx - 1) * (nx - 1));
  EXPECT_EQ(all.movable_vertices, 2 * (nx - 1) * (nx - 1));
  EXPECT_EQ(all.after.inverted, 0);
  EXPECT_LT(all.after.l2, top.after.l2);  // the perturbed middle layer can only be fixed by moving it
  const int n = s.base_vertices;
  bool middle_moved = false;
  for (int t = 0; t < s.num_tets(); ++t)
    for (int q = 0; q < 4; ++q) {
      const int l = s.T(t, q) / n;
      EXPECT_EQ(all.texture_corners(t, 3 * q + 2), s.texture_corners(t, 3 * q + 2));
      if (l == 1) {
        EXPECT_EQ(top.texture_corners(t, 3 * q), s.texture_corners(t, 3 * q));
        middle_moved |= all.texture_corners(t, 3 * q) != s.texture_corners(t, 3 * q);
      }
    }
  EXPECT_TRUE(middle_moved);
}

TEST(TextureOptimizer, RefusesAnIntrinsicTextureSpaceAndStopsOnAbort) {
  ShellOptions o;
  o.method = OffsetMethod::Normal;
  o.texture = TextureSpaceKind::Intrinsic;
  const ShellResult sr = generate_shell(make_icosphere(1), o);
  ASSERT_TRUE(sr.status.ok());
  const TextureOptimizerResult r = optimize_texture_space(sr.shell);
  EXPECT_EQ(r.status.code, StatusCode::InvalidArgument);
  EXPECT_NE(r.status.message.find("layered"), std::string::npos) << r.status.message;

  Shell s = planar_shell(8, 1, false);
  perturb(s, 8, 0.3, 1);
  Progress p;
  p.aborted = [] { return true; };
  const TextureOptimizerResult a = optimize_texture_space(s, {}, p);
  EXPECT_EQ(a.status.code, StatusCode::Aborted);
  EXPECT_TRUE(a.aborted);
  EXPECT_EQ(a.iterations, 0);
  EXPECT_EQ(a.after.inverted, 0);

  Shell empty = s;
  empty.texture_corners.resize(0, 12);
  EXPECT_EQ(optimize_texture_space(empty).status.code, StatusCode::InvalidArgument);
}

}  // namespace
}  // namespace shellmaps
