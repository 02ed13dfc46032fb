// Tests for core/stretch/tet_stretch.h (spec §6): closed forms, an independent SVD, the lower
// bound of L2n, invariances, and thread-count invariance.
#include "core/stretch/tet_stretch.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <cmath>
#include <cstring>
#include <random>

#include "core/shell/shell.h"

namespace shellmaps {
namespace {

// A set of tets: texture corners p (random, positively oriented), shell corners f(p) = A p + b.
struct TetSet {
  MatrixX3d X;
  MatrixX4i T;
  MatrixX12d TC;
  Eigen::VectorXi orientation;
};

Eigen::Matrix<double, 4, 3> random_tet(std::mt19937& rng, bool positive = true) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (;;) {
    Eigen::Matrix<double, 4, 3> p;
    for (int i = 0; i < 4; ++i)
      for (int k = 0; k < 3; ++k) p(i, k) = u(rng);
    Eigen::Matrix3d E;
    for (int j = 0; j < 3; ++j) E.col(j) = (p.row(j + 1) - p.row(0)).transpose();
    const double d = E.determinant();
    if (std::abs(d) < 0.05) continue;  // keep texture tets well shaped
    if (positive) {
      Eigen::Matrix<double, 4, 3> q = p;
      for (int j = 0; j < 3; ++j) E.col(j) = (q.row(j + 1) - q.row(0)).transpose();
      if (E.determinant() < 0) q.row(1).swap(q.row(2));
      return q;
    }
    return p;
  }
}

// Texture tets p_t mapped by per-tet maps A_t (one per tet, or the same one).
TetSet make_set(const std::vector<Eigen::Matrix<double, 4, 3>>& tex,
                const std::vector<Eigen::Matrix3d>& maps) {
  TetSet s;
  const int t = static_cast<int>(tex.size());
  s.X.resize(4 * t, 3);
  s.T.resize(t, 4);
  s.TC.resize(t, 12);
  for (int i = 0; i < t; ++i) {
    const Eigen::Matrix3d& A = maps[maps.size() == 1 ? 0 : i];
    const Eigen::Vector3d b(0.3 * i, -0.1, 2.0);
    for (int c = 0; c < 4; ++c) {
      const Eigen::Vector3d p = tex[i].row(c).transpose();
      s.X.row(4 * i + c) = (A * p + b).transpose();
      s.T(i, c) = 4 * i + c;
      for (int k = 0; k < 3; ++k) s.TC(i, 3 * c + k) = p[k];
    }
  }
  return s;
}

std::vector<Eigen::Matrix<double, 4, 3>> random_tets(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<Eigen::Matrix<double, 4, 3>> v;
  for (int i = 0; i < n; ++i) v.push_back(random_tet(rng));
  return v;
}

Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  return q.toRotationMatrix();
}

GlobalStretch global_of(const TetSet& s, TetStretch* out = nullptr, int threads = 0) {
  TetStretch st = compute_tet_stretch(s.X, s.T, s.TC, s.orientation, {}, threads);
  GlobalStretch g = finalize_stretch(stretch_sums(st, threads));
  if (out) *out = st;
  return g;
}

TEST(TetStretch, IdentityMapGivesOneEverywhere) {
  TetSet s = make_set(random_tets(50, 1), {Eigen::Matrix3d::Identity()});
  TetStretch st;
  GlobalStretch g = global_of(s, &st);
  for (int i = 0; i < 50; ++i) {
    EXPECT_NEAR(st.l2[i], 1.0, 1e-12);
    EXPECT_NEAR(st.linf[i], 1.0, 1e-12);
    EXPECT_NEAR(st.min_singular[i], 1.0, 1e-12);
    EXPECT_NEAR(st.det_j[i], 1.0, 1e-12);
    EXPECT_NEAR(st.shell_volume[i], st.texture_volume[i], 1e-14);
  }
  EXPECT_NEAR(g.l2, 1.0, 1e-12);
  EXPECT_NEAR(g.l2_raw, 1.0, 1e-12);
  EXPECT_EQ(g.inverted, 0);
  EXPECT_EQ(g.tets, 50);
}

TEST(TetStretch, UniformScaleRawIsScaleNormalizedIsOne) {
  for (double sc : {0.01, 0.5, 3.0, 250.0}) {
    TetSet s = make_set(random_tets(40, 2), {sc * Eigen::Matrix3d::Identity()});
    GlobalStretch g = global_of(s);
    EXPECT_NEAR(g.l2_raw / sc, 1.0, 1e-12) << sc;
    EXPECT_NEAR(g.l2, 1.0, 1e-12) << sc;
    EXPECT_NEAR(g.linf_raw / sc, 1.0, 1e-12) << sc;
    EXPECT_NEAR(g.linf, 1.0, 1e-12) << sc;
  }
}

TEST(TetStretch, DiagonalMapClosedForm) {
  const double a = 2.0, b = 0.5, c = 1.25;
  TetSet s = make_set(random_tets(30, 3), {Eigen::Vector3d(a, b, c).asDiagonal()});
  TetStretch st;
  GlobalStretch g = global_of(s, &st);
  const double expect = std::sqrt((a * a + b * b + c * c) / 3.0);
  for (int i = 0; i < 30; ++i) {
    EXPECT_NEAR(st.l2[i], expect, 1e-12);
    EXPECT_NEAR(st.linf[i], a, 1e-12);
    EXPECT_NEAR(st.min_singular[i], b, 1e-12);
    EXPECT_NEAR(st.det_j[i], a * b * c, 1e-12);
    EXPECT_NEAR(st.shell_volume[i], a * b * c * st.texture_volume[i], 1e-12);
  }
  EXPECT_NEAR(g.l2_raw, expect, 1e-12);
  EXPECT_NEAR(g.l2, expect * std::cbrt(1.0 / (a * b * c)), 1e-12);
}

TEST(TetStretch, RotationGivesOne) {
  std::mt19937 rng(4);
  for (int k = 0; k < 10; ++k) {
    TetSet s = make_set(random_tets(20, 10 + k), {random_rotation(rng)});
    TetStretch st;
    GlobalStretch g = global_of(s, &st);
    for (int i = 0; i < 20; ++i) {
      EXPECT_NEAR(st.linf[i], 1.0, 1e-12);
      EXPECT_NEAR(st.min_singular[i], 1.0, 1e-12);
    }
    EXPECT_NEAR(g.l2, 1.0, 1e-12);
    EXPECT_EQ(g.inverted, 0);
  }
}

TEST(TetStretch, ReflectionIsCountedInverted) {
  Eigen::Matrix3d R = Eigen::Vector3d(1.0, 1.0, -1.0).asDiagonal();
  TetSet s = make_set(random_tets(12, 5), {R});
  TetStretch st;
  GlobalStretch g = global_of(s, &st);
  EXPECT_EQ(g.inverted, 12);
  for (int i = 0; i < 12; ++i) EXPECT_NEAR(st.det_j[i], -1.0, 1e-12);
  EXPECT_NEAR(g.l2, 1.0, 1e-12);  // a reflection does not stretch
  // A mirrored chart (orientation -1) makes the same tets valid, and identity ones inverted.
  s.orientation = Eigen::VectorXi::Constant(12, -1);
  s.orientation[0] = 1;
  EXPECT_EQ(global_of(s).inverted, 1);
}

TEST(TetStretch, SingularValuesMatchJacobiSVD) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> lg(-2.0, 2.0);
  int checked = 0;
  for (int k = 0; k < 20000; ++k) {
    Eigen::Matrix3d M;
    const int kind = k % 4;
    if (kind == 0) {
      for (int i = 0; i < 9; ++i) M.data()[i] = u(rng);
    } else {
      // U diag V^T with chosen spectra: spread, two equal large, two equal small.
      Eigen::Vector3d d(std::pow(10.0, lg(rng)), std::pow(10.0, lg(rng)), std::pow(10.0, lg(rng)));
      if (kind == 2) d[1] = d[0] * (1.0 + 1e-9 * u(rng));
      if (kind == 3) d[2] = d[1] * (1.0 + 1e-9 * u(rng));
      M = random_rotation(rng) * d.asDiagonal() * random_rotation(rng).transpose();
    }
    Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R = M;
    double g[3];
    singular_values_3x3(R.data(), g);
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(M);
    const Eigen::Vector3d e = svd.singularValues();
    ASSERT_GE(g[0], g[1]);
    ASSERT_GE(g[1], g[2]);
    for (int i = 0; i < 3; ++i) ASSERT_NEAR(g[i], e[i], 1e-10 * e[0]) << "matrix\n" << M << "\n i=" << i;
    ++checked;
  }
  EXPECT_EQ(checked, 20000);
}

TEST(TetStretch, PerTetAgreesWithIndependentRecomputation) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int t = 200;
  TetSet s;
  s.X.resize(4 * t, 3);
  s.T.resize(t, 4);
  s.TC.resize(t, 12);
  for (int i = 0; i < t; ++i) {
    Eigen::Matrix<double, 4, 3> p = random_tet(rng, false), q = random_tet(rng, false);
    for (int c = 0; c < 4; ++c) {
      s.X.row(4 * i + c) = q.row(c);
      s.T(i, c) = 4 * i + c;
      for (int k = 0; k < 3; ++k) s.TC(i, 3 * c + k) = p(c, k);
    }
  }
  TetStretch st = compute_tet_stretch(s.X, s.T, s.TC, {});
  for (int i = 0; i < t; ++i) {
    Eigen::Matrix3d P, Q;
    for (int j = 0; j < 3; ++j) {
      for (int k = 0; k < 3; ++k) {
        P(k, j) = s.TC(i, 3 * (j + 1) + k) - s.TC(i, k);
        Q(k, j) = s.X(4 * i + j + 1, k) - s.X(4 * i, k);
      }
    }
    Eigen::Matrix3d J = Q * P.inverse();
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(J);
    const Eigen::Vector3d e = svd.singularValues();
    EXPECT_NEAR(st.l2[i], std::sqrt(e.squaredNorm() / 3.0), 1e-10 * e[0]);
    EXPECT_NEAR(st.linf[i], e[0], 1e-10 * e[0]);
    EXPECT_NEAR(st.min_singular[i], e[2], 1e-10 * e[0]);
    EXPECT_NEAR(st.det_j[i], J.determinant(), 1e-10 * std::abs(J.determinant()) + 1e-14);
    EXPECT_NEAR(st.shell_volume[i], std::abs(Q.determinant()) / 6.0, 1e-14);
    EXPECT_NEAR(st.texture_volume[i], std::abs(P.determinant()) / 6.0, 1e-14);
  }
}

// Random valid shells: positively oriented texture and shell tets, each mapped by its own
// random affine map with positive determinant.
TetSet random_valid_set(int t, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> lg(-1.0, 1.0);
  std::vector<Eigen::Matrix<double, 4, 3>> tex;
  std::vector<Eigen::Matrix3d> maps;
  for (int i = 0; i < t; ++i) {
    tex.push_back(random_tet(rng));
    Eigen::Vector3d d(std::pow(10.0, lg(rng)), std::pow(10.0, lg(rng)), std::pow(10.0, lg(rng)));
    maps.push_back(random_rotation(rng) * d.asDiagonal() * random_rotation(rng).transpose());
  }
  return make_set(tex, maps);
}

// Maps with two (nearly) equal singular values, the largest pair or the smallest pair, and
// with all three equal: the cases where the closed form on J^T J is ill-conditioned and the
// kernel must switch to its careful path at the right moment. Many tets, so that the
// vectorized lanes mix both paths.
TEST(TetStretch, NearlyEqualSingularValuesMatchJacobiSVD) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> lg(-1.0, 1.0);
  std::vector<Eigen::Matrix<double, 4, 3>> tex;
  std::vector<Eigen::Matrix3d> maps;
  const double gaps[] = {1e-1, 1e-3, 1e-5, 1e-7, 1e-9, 1e-12, 0.0};
  for (int rep = 0; rep < 12; ++rep)
    for (double gap : gaps)
      for (int pair = 0; pair < 3; ++pair) {  // 0: largest two equal, 1: smallest two, 2: all three
        const double a = std::pow(10.0, lg(rng)), b = a * (pair == 0 ? 0.3 : 3.0);
        const Eigen::Vector3d d = pair == 2 ? Eigen::Vector3d(a, a * (1 + gap), a * (1 - gap))
                                            : Eigen::Vector3d(a, a * (1 + gap), b);
        tex.push_back(random_tet(rng));
        maps.push_back(random_rotation(rng) * d.asDiagonal() * random_rotation(rng).transpose());
      }
  const TetSet s = make_set(tex, maps);
  const TetStretch st = compute_tet_stretch(s.X, s.T, s.TC, {});
  for (int i = 0; i < static_cast<int>(tex.size()); ++i) {
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(maps[i]);
    const Eigen::Vector3d e = svd.singularValues();
    EXPECT_NEAR(st.l2[i], std::sqrt(e.squaredNorm() / 3.0), 1e-10 * e[0]) << "tet " << i;
    EXPECT_NEAR(st.linf[i], e[0], 1e-10 * e[0]) << "tet " << i;
    EXPECT_NEAR(st.min_singular[i], e[2], 1e-10 * e[0]) << "tet " << i;
    EXPECT_NEAR(st.det_j[i], maps[i].determinant(), 1e-10 * std::abs(maps[i].determinant())) << "tet " << i;
  }
}

TEST(TetStretch, NormalizedL2IsAtLeastOne) {
  for (unsigned seed = 0; seed < 50; ++seed) {
    TetSet s = random_valid_set(1 + static_cast<int>(seed % 7) * 10, 100 + seed);
    GlobalStretch g = global_of(s);
    EXPECT_EQ(g.inverted, 0);
    EXPECT_GE(g.l2, 1.0 - 1e-12) << seed;
    EXPECT_GE(g.linf, 1.0 - 1e-12) << seed;  // G1 >= (V/V')^(1/3) too
  }
  // Equality for one common similarity.
  std::mt19937 rng(8);
  TetSet s = make_set(random_tets(30, 9), {2.5 * random_rotation(rng)});
  EXPECT_NEAR(global_of(s).l2, 1.0, 1e-12);
}

TEST(TetStretch, NormalizedL2InvariantToTextureScale) {
  TetSet s = random_valid_set(300, 11);
  const GlobalStretch g0 = global_of(s);
  for (double c : {0.001, 0.37, 8.0}) {
    TetSet t = s;
    t.TC *= c;
    const GlobalStretch g = global_of(t);
    EXPECT_NEAR(g.l2 / g0.l2, 1.0, 1e-12) << c;
    EXPECT_NEAR(g.linf / g0.linf, 1.0, 1e-12) << c;
    EXPECT_NEAR(g.l2_raw * c / g0.l2_raw, 1.0, 1e-12) << c;
  }
}

TEST(TetStretch, ThreadCountDoesNotChangeAnyBit) {
  TetSet s = random_valid_set(20000, 12);
  TetStretch a, b, c;
  const GlobalStretch ga = global_of(s, &a, 1);
  const GlobalStretch gb = global_of(s, &b, 2);
  const GlobalStretch gc = global_of(s, &c, 5);
  for (const TetStretch* o : {&b, &c}) {
    EXPECT_EQ(0, std::memcmp(a.l2.data(), o->l2.data(), sizeof(double) * a.l2.size()));
    EXPECT_EQ(0, std::memcmp(a.linf.data(), o->linf.data(), sizeof(double) * a.l2.size()));
    EXPECT_EQ(0, std::memcmp(a.det_j.data(), o->det_j.data(), sizeof(double) * a.l2.size()));
  }
  for (const GlobalStretch* g : {&gb, &gc}) {
    EXPECT_EQ(0, std::memcmp(&ga.l2, &g->l2, sizeof(double)));
    EXPECT_EQ(0, std::memcmp(&ga.l2_raw, &g->l2_raw, sizeof(double)));
    EXPECT_EQ(ga.tets, g->tets);
  }
}

TEST(TetStretch, SumsCombineLikeOneRun) {
  TetSet s = random_valid_set(1000, 13);
  TetStretch st = compute_tet_stretch(s.X, s.T, s.TC, {});
  const StretchSums all = stretch_sums(st);
  TetStretch lo, hi;
  for (auto* part : {&lo, &hi}) {
    const bool first = part == &lo;
    const int b = first ? 0 : 400, n = first ? 400 : 600;
    part->l2 = st.l2.segment(b, n);
    part->linf = st.linf.segment(b, n);
    part->min_singular = st.min_singular.segment(b, n);
    part->det_j = st.det_j.segment(b, n);
    part->shell_volume = st.shell_volume.segment(b, n);
    part->texture_volume = st.texture_volume.segment(b, n);
  }
  const StretchSums c = combine_stretch_sums(stretch_sums(lo), stretch_sums(hi));
  EXPECT_NEAR(c.l2sq_v / all.l2sq_v, 1.0, 1e-12);
  EXPECT_NEAR(c.v / all.v, 1.0, 1e-12);
  EXPECT_EQ(c.linf_max, all.linf_max);
  EXPECT_EQ(c.tets, 1000);
}

TEST(TetStretch, DegenerateTextureTetIsInfiniteAndInverted) {
  TetSet s = make_set(random_tets(3, 14), {Eigen::Matrix3d::Identity()});
  for (int k = 0; k < 3; ++k) s.TC(1, 9 + k) = s.TC(1, 6 + k);  // corner 4 on corner 3
  TetStretch st;
  GlobalStretch g = global_of(s, &st);
  EXPECT_TRUE(std::isinf(st.l2[1]));
  EXPECT_EQ(g.inverted, 1);
  EXPECT_NEAR(st.l2[0], 1.0, 1e-12);
}

TEST(TetStretch, EmptyInputGivesZeros) {
  TetSet s;
  GlobalStretch g = global_of(s);
  EXPECT_EQ(g.tets, 0);
  EXPECT_EQ(g.l2, 0.0);
}

TEST(TetStretch, AbortStopsEarly) {
  TetSet s = random_valid_set(40000, 15);
  Progress p;
  p.aborted = [] { return true; };
  TetStretch st = compute_tet_stretch(s.X, s.T, s.TC, {}, p, 1);
  EXPECT_TRUE(st.aborted);
}

}  // namespace
}  // namespace shellmaps
