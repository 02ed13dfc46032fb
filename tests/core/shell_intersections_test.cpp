// Shell validity detection: valid shells give no findings, hand-made defects are found
// exactly where they are, and the box-pair detector agrees with brute force O(F^2).
#include "core/validity/shell_intersections.h"

#include <random>

#include <gtest/gtest.h>

#include "core/geometry/exact_predicates.h"
#include "core/mesh/procedural_meshes.h"
#include "hand_shell.h"

using namespace shellmaps;
using shellmaps::test::hand_shell;

namespace {

MatrixX3d scaled(const MatrixX3d& V, double s) { return V * s; }

bool contains(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

void expect_same(const ShellIntersections& a, const ShellIntersections& b) {
  ASSERT_TRUE(a.status.ok()) << a.status.message;
  ASSERT_TRUE(b.status.ok()) << b.status.message;
  EXPECT_EQ(a.offset_pairs, b.offset_pairs);
  EXPECT_EQ(a.base_pairs, b.base_pairs);
  EXPECT_EQ(a.degenerate_faces, b.degenerate_faces);
  EXPECT_EQ(a.inverted_tets, b.inverted_tets);
  EXPECT_EQ(a.offending_faces, b.offending_faces);
}

}  // namespace

TEST(ShellIntersections, ConcentricSpheresAreValid) {
  const TriMesh m = make_icosphere(2);
  const Shell s = hand_shell(m, {scaled(m.V, 1.2)});
  const ShellIntersections r = detect_shell_intersections(s);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_TRUE(r.valid());
  EXPECT_EQ(r.offset_self_intersections(), 0);
  EXPECT_EQ(r.offset_base_intersections(), 0);
  EXPECT_EQ(r.num_inverted_tets(), 0);
  EXPECT_GT(r.candidate_pairs, m.num_faces());  // neighbours are candidates and were rejected
  ASSERT_EQ(r.offending_faces.size(), 2u);
  EXPECT_TRUE(r.offending_faces[0].empty() && r.offending_faces[1].empty());
}

TEST(ShellIntersections, FlatPatchOffsetIsValidDespiteCoplanarNeighbours) {
  // Every offset face is coplanar with all others and shares edges and vertices.
  const TriMesh m = make_planar_patch(6, 5);
  MatrixX3d top = m.V;
  top.col(2).array() += 0.25;
  const ShellIntersections r = detect_shell_intersections(hand_shell(m, {top}));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_TRUE(r.valid());
}

TEST(ShellIntersections, BaseFacesAreRecoveredFromTheTets) {
  const TriMesh m = make_icosphere(1);
  const Shell s = hand_shell(m, {scaled(m.V, 1.1)});
  MatrixX3i F;
  ASSERT_TRUE(shell_base_faces(s, F).ok());
  for (int f = 0; f < m.num_faces(); ++f) {
    std::array<int, 3> a{m.F(f, 0), m.F(f, 1), m.F(f, 2)};
    std::sort(a.begin(), a.end());
    EXPECT_EQ(F(f, 0), a[0]);
    EXPECT_EQ(F(f, 1), a[1]);
    EXPECT_EQ(F(f, 2), a[2]);
  }
}

TEST(ShellIntersections, OffsetVertexPushedBelowTheBaseIsFound) {
  const TriMesh m = make_icosphere(2);
  MatrixX3d top = scaled(m.V, 1.2);
  const int v = 7;
  top.row(v) = m.V.row(v) * 0.7;  // far inside the base sphere
  const Shell s = hand_shell(m, {top});
  const ShellIntersections r = detect_shell_intersections(s);
  ASSERT_TRUE(r.status.ok());
  EXPECT_FALSE(r.valid());
  EXPECT_GT(r.offset_base_intersections(), 0);
  EXPECT_GT(r.num_inverted_tets(), 0);
  // Every finding involves a face around v: the only vertex that moved.
  auto has_v = [&](int f) { return m.F(f, 0) == v || m.F(f, 1) == v || m.F(f, 2) == v; };
  for (const FacePair& p : r.base_pairs) {
    EXPECT_EQ(p.layer_a, 1);
    EXPECT_EQ(p.layer_b, 0);
    EXPECT_TRUE(has_v(p.face_a)) << p.face_a;
  }
  for (int t : r.inverted_tets) {
    bool uses_v = false;
    for (int c = 0; c < 4; ++c) uses_v = uses_v || s.T(t, c) == m.num_vertices() + v;
    EXPECT_TRUE(uses_v) << "tet " << t;
  }
  for (int f : r.offending_faces[1]) EXPECT_TRUE(has_v(f)) << f;
  EXPECT_EQ(r.offending_faces[1].empty(), false);
}

TEST(ShellIntersections, VertexAtItsBasePointIsPinned) {
  // A flat patch whose offset vertex (0, 0) is lowered exactly onto its base point: a pinned
  // vertex (spec §10). The tets with the zero edge have volume 0 and are counted apart, every
  // other tet stays positive, and the offset faces touching the base there are no intersection.
  const TriMesh m = make_planar_patch(3, 3);
  MatrixX3d top = m.V;
  top.col(2).array() += 0.5;
  top(0, 2) = 0.0;
  const Shell s = hand_shell(m, {top});
  const ShellIntersections r = detect_shell_intersections(s);
  ASSERT_TRUE(r.status.ok());
  EXPECT_TRUE(r.valid());
  ASSERT_FALSE(r.pinned_tets.empty());
  for (int t : r.pinned_tets)
    EXPECT_EQ(orient3d(s.X.row(s.T(t, 0)), s.X.row(s.T(t, 1)), s.X.row(s.T(t, 2)), s.X.row(s.T(t, 3))), 0);
  // Lowered onto the plane beside its base point instead, the same tets are flat and inverted.
  top(0, 0) = 0.25;
  const ShellIntersections moved = detect_shell_intersections(hand_shell(m, {top}));
  EXPECT_TRUE(moved.pinned_tets.empty());
  EXPECT_FALSE(moved.valid());
}

TEST(ShellIntersections, FoldedOffsetOverlapsItsNeighbours) {
  const TriMesh m = make_planar_patch(4, 4);
  MatrixX3d top = m.V;
  top.col(2).array() += 0.2;
  const int v = 12;  // an interior vertex of the 5 x 5 grid
  top(v, 0) += 0.6;  // slid past its neighbours within the plane: coplanar overlaps
  const ShellIntersections r = detect_shell_intersections(hand_shell(m, {top}));
  ASSERT_TRUE(r.status.ok());
  EXPECT_GT(r.offset_self_intersections(), 0);
  for (const FacePair& p : r.offset_pairs) EXPECT_EQ(p.layer_a, 1);
  EXPECT_TRUE(r.base_pairs.empty());
}

TEST(ShellIntersections, DegenerateOffsetFaceIsReported) {
  const TriMesh m = make_planar_patch(2, 2);
  MatrixX3d top = m.V;
  top.col(2).array() += 0.3;
  // Collapse face 0 onto a segment: its third corner moves to the midpoint of the other two.
  const int a = m.F(0, 0), b = m.F(0, 1), c = m.F(0, 2);
  top.row(c) = 0.5 * (top.row(a) + top.row(b));
  const ShellIntersections r = detect_shell_intersections(hand_shell(m, {top}));
  ASSERT_TRUE(r.status.ok());
  EXPECT_TRUE(contains(r.degenerate_faces, 1 * m.num_faces() + 0));
  EXPECT_FALSE(r.valid());
}

TEST(ShellIntersections, AgreesWithBruteForceOnRandomPerturbedShells) {
  const TriMesh m = make_icosphere(1);  // 80 faces
  std::mt19937 rng(42);
  std::normal_distribution<double> noise(0.0, 1.0);
  int with_findings = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const int k = 1 + trial % 3;
    const double sigma = 0.02 * (trial % 6);
    std::vector<MatrixX3d> layers;
    for (int l = 1; l <= k; ++l) {
      MatrixX3d P = scaled(m.V, 1.0 + 0.08 * l);
      for (int i = 0; i < P.rows(); ++i)
        for (int d = 0; d < 3; ++d) P(i, d) += sigma * noise(rng);
      layers.push_back(P);
    }
    const Shell s = hand_shell(m, layers);
    const ShellIntersections fast = detect_shell_intersections(s, 2);
    const ShellIntersections slow = detect_shell_intersections_brute_force(s);
    expect_same(fast, slow);
    with_findings += !fast.valid();
    // One thread gives the same lists as two.
    expect_same(detect_shell_intersections(s, 1), fast);
  }
  EXPECT_GE(with_findings, 4);  // the noisy trials must actually produce findings
}

TEST(ShellIntersections, LayersAreTestedAgainstEachOther) {
  const TriMesh m = make_icosphere(2);
  // Layer 2 inside layer 1 (crossing it) but outside the base: only offset-vs-offset findings.
  MatrixX3d l1 = scaled(m.V, 1.3), l2 = scaled(m.V, 1.3);
  for (int i = 0; i < m.num_vertices(); ++i)
    if (m.V(i, 2) > 0.5) l2.row(i) = m.V.row(i) * 1.1;  // a cap of layer 2 dips below layer 1
  const ShellIntersections r = detect_shell_intersections(hand_shell(m, {l1, l2}));
  ASSERT_TRUE(r.status.ok());
  EXPECT_FALSE(r.valid());
  EXPECT_TRUE(r.base_pairs.empty());
  bool cross_layer = false;
  for (const FacePair& p : r.offset_pairs) cross_layer = cross_layer || (p.layer_a == 2 && p.layer_b == 1);
  EXPECT_TRUE(cross_layer);
  EXPECT_GT(r.num_inverted_tets(), 0);  // the layer-1 prisms of the cap are turned inside out
}

TEST(ShellIntersections, InconsistentShellIsAnError) {
  const TriMesh m = make_icosphere(1);
  Shell s = hand_shell(m, {scaled(m.V, 1.2)});
  s.T(5, 2) = 100000;
  const ShellIntersections r = detect_shell_intersections(s);
  EXPECT_FALSE(r.status.ok());
  EXPECT_NE(r.status.message.find("tet 5"), std::string::npos) << r.status.message;
}

// The cached candidates (DetectionCache) give the findings and the candidate count of a fresh
// detection on a sequence of shells of one connectivity: points still, most moved a little, a
// few moved far (fresh pairs), then many moved far (the pairs found again).
TEST(ShellIntersections, CachedCandidatesAgreeWithAFreshDetection) {
  const TriMesh m = make_icosphere(2);  // 320 faces
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(m.V.rows()) - 1);
  for (int k : {1, 2}) {
    std::vector<MatrixX3d> layers;
    for (int l = 1; l <= k; ++l) layers.push_back(scaled(m.V, 1.0 + 0.1 * l));
    Shell s = hand_shell(m, layers);
    DetectionCache cache;
    int with_findings = 0;
    for (int step = 0; step < 10; ++step) {
      const double small = 0.002, large = 0.15;
      const int far = step < 4 ? 3 : step < 8 ? 12 : 400;  // the last steps move most points far
      if (step > 0)
        for (Eigen::Index p = m.V.rows(); p < s.X.rows(); ++p)
          for (int d = 0; d < 3; ++d) s.X(p, d) += small * noise(rng);
      for (int f = 0; f < (step > 0 ? far : 0); ++f) {
        const Eigen::Index p = m.V.rows() * (1 + f % k) + pick(rng);
        for (int d = 0; d < 3; ++d) s.X(p, d) += large * noise(rng);
      }
      const ShellIntersections cached = detect_shell_intersections(s, cache, 2);
      const ShellIntersections fresh = detect_shell_intersections(s, 2);
      expect_same(cached, fresh);
      EXPECT_EQ(cached.candidate_pairs, fresh.candidate_pairs) << "step " << step;
      with_findings += !fresh.valid();
    }
    EXPECT_GE(cache.reuses, 4);    // the cache served most steps
    EXPECT_GE(cache.rebuilds, 2);  // and was rebuilt when most points moved far
    EXPECT_GE(with_findings, 3);   // the far moves made findings
  }
}

// The lazy cache (DetectionCache::lazy_share) on the same kind of sequence: the findings and
// candidate counts of a fresh detection at every step, whether it reused its pairs, found them
// again once the points settled, or searched tight boxes while many faces moved far each step.
TEST(ShellIntersections, LazyCachedCandidatesAgreeWithAFreshDetection) {
  const TriMesh m = make_icosphere(2);  // 320 faces, 162 vertices
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(m.V.rows()) - 1);
  for (int k : {1, 2}) {
    std::vector<MatrixX3d> layers;
    for (int l = 1; l <= k; ++l) layers.push_back(scaled(m.V, 1.0 + 0.1 * l));
    Shell s = hand_shell(m, layers);
    DetectionCache cache;
    cache.lazy_share = 1.0 / 8;
    int with_findings = 0;
    for (int step = 0; step < 12; ++step) {
      // Steps 1-3 and 8-9 move one point far (few faces: kept pairs), 4-7 move 12 far each step
      // per layer (more than 1/8 of the faces, again each step: tight searches), 10-11 settle.
      const int far = step == 0 ? 0 : step < 4 ? 1 : step < 8 ? 12 * k : step < 10 ? 1 : 0;
      for (Eigen::Index p = m.V.rows(); p < s.X.rows(); ++p)
        for (int d = 0; d < 3; ++d) s.X(p, d) += 0.002 * noise(rng);
      for (int f = 0; f < far; ++f) {
        const Eigen::Index p = m.V.rows() * (1 + f % k) + pick(rng);
        for (int d = 0; d < 3; ++d) s.X(p, d) += 0.15 * noise(rng);
      }
      const ShellIntersections cached = detect_shell_intersections(s, cache, 2);
      const ShellIntersections fresh = detect_shell_intersections(s, 2);
      expect_same(cached, fresh);
      EXPECT_EQ(cached.candidate_pairs, fresh.candidate_pairs) << "step " << step;
      with_findings += !fresh.valid();
    }
    EXPECT_GE(cache.fresh, 4);     // the first step and the steps that moved many faces far
    EXPECT_GE(cache.rebuilds, 2);  // found again once the points settled (after steps 0 and 7)
    EXPECT_GE(cache.reuses, 4);    // and kept while few faces moved far
    EXPECT_GE(with_findings, 3);
  }
}
