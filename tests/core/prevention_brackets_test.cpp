// The per-vertex rule of the prevention loop (spec §5): the next fractions in closed form (a
// blamed trial returns to the valid level, the others hold until a valid round, then bisect),
// the exact fraction sums the stop rule compares, and the stop rule on the loop itself: it
// follows the path of the loop that raises to the bisection tolerance and stops no later, on a
// shell that a fresh detection finds valid.
#include "core/generation/prevention_brackets.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/generation/intersection_prevention.h"
#include "core/mesh/procedural_meshes.h"
#include "core/shell/height_ceiling.h"
#include "core/validity/shell_intersections.h"

using namespace shellmaps;

TEST(PreventionBrackets, BlamedTrialReturnsToItsValidLevelOthersHoldUntilValid) {
  PreventionOptions o;
  PreventionBrackets b(3);
  Eigen::VectorXd phi = Eigen::VectorXd::Ones(3);
  // Round 1 invalid at the full height, vertices 0 and 1 blamed: both halve, vertex 2 stays.
  ASSERT_EQ(blame_offending_vertices({1, 1, 0}, phi, b), 2);
  next_fractions(b, o, {}, false, phi);
  EXPECT_EQ(phi, Eigen::Vector3d(0.5, 0.5, 1.0));
  // Round 2 valid: lo = phi; the trial bisects [0.5, 1] for 0 and 1, vertex 2 is closed at 1.
  record_valid_fractions(phi, b);
  next_fractions(b, o, {}, true, phi);
  EXPECT_EQ(phi, Eigen::Vector3d(0.75, 0.75, 1.0));
  // Round 3 invalid, vertex 0 blamed: it returns to its valid 0.5, vertex 1 holds its 0.75.
  ASSERT_EQ(blame_offending_vertices({1, 0, 0}, phi, b), 1);
  next_fractions(b, o, {}, false, phi);
  EXPECT_EQ(phi, Eigen::Vector3d(0.5, 0.75, 1.0));
  // Round 4 valid: the next trial bisects [0.5, 0.75] for 0 and [0.75, 1] for 1.
  record_valid_fractions(phi, b);
  next_fractions(b, o, {}, true, phi);
  EXPECT_EQ(phi, Eigen::Vector3d(0.625, 0.875, 1.0));
}

TEST(PreventionBrackets, FractionUnitsAreTheExactSumInAnyPartition) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> depth(0, 20), rank(0, 2);
  const int n = 5000;
  Eigen::VectorXd phi(n);
  long long expected = 0;  // sum of k_i 2^(32 - m_i) for phi_i = k_i / 2^m_i, in integers
  std::vector<char> part[3];
  for (auto& p : part) p.assign(n, 0);
  for (int i = 0; i < n; ++i) {
    const int m = depth(rng);
    const long long k = std::uniform_int_distribution<long long>(1, 1LL << m)(rng);
    phi[i] = std::ldexp(static_cast<double>(k), -m);
    expected += k << (32 - m);
    part[rank(rng)][i] = 1;
  }
  EXPECT_EQ(fraction_units(phi), expected);
  EXPECT_EQ(fraction_units(phi, part[0]) + fraction_units(phi, part[1]) + fraction_units(phi, part[2]), expected);
}

TEST(PreventionBrackets, RaiseStallsBelowTheMinimumGainOfTheMean) {
  PreventionOptions o;
  o.min_gain = 0.01;
  const long long vertices = 1000, unit = 1LL << 32;
  // A gain of the mean fraction of 0.009 (9 vertex-units over 1000 vertices) stalls, 0.011 does not.
  EXPECT_TRUE(raise_has_stalled(500 * unit, 509 * unit, vertices, o));
  EXPECT_FALSE(raise_has_stalled(500 * unit, 511 * unit, vertices, o));
  o.min_gain = 0;
  EXPECT_FALSE(raise_has_stalled(500 * unit, 500 * unit, vertices, o));
}

// The first valid round the loop reports is the one a loop capped there returns: capped at
// first_valid_iteration solves it stops at its iteration limit with that shell (the rounds are
// deterministic), valid, at the reported mean fraction; the raising after it only gained.
TEST(PreventionBrackets, FirstValidRoundIsWhereACappedLoopStops) {
  const TriMesh mesh = make_implicit_blob(12);
  ShellOptions o;
  o.method = OffsetMethod::Poisson;
  o.height = 0.1;
  o.prevention.min_gain = 0;  // raise until every bracket is within the tolerance
  const PreventionResult full = generate_valid_shell(mesh, o);
  ASSERT_TRUE(full.result.status.ok()) << full.result.status.message;
  ASSERT_FALSE(full.initial.valid());
  ASSERT_GT(full.first_valid_iteration, 1);
  ASSERT_LT(full.first_valid_iteration, full.iterations);  // it raised after (else the cap says nothing)
  o.prevention.max_iterations = full.first_valid_iteration;
  const PreventionResult capped = generate_valid_shell(mesh, o);
  ASSERT_TRUE(capped.result.status.ok()) << capped.result.status.message;
  EXPECT_EQ(capped.stop_reason, "iteration limit");
  EXPECT_EQ(capped.iterations, full.first_valid_iteration);
  EXPECT_EQ(capped.first_valid_iteration, full.first_valid_iteration);
  EXPECT_DOUBLE_EQ(capped.achieved.mean_fraction, full.first_valid_mean_fraction);
  EXPECT_TRUE(detect_shell_intersections(capped.result.shell, 2).valid());
  EXPECT_LT(full.first_valid_mean_fraction, full.achieved.mean_fraction);
}

// The concave blob at 0.1 of the diagonal (its plain Poisson shell inverts tets where lobes meet).
TEST(PreventionBrackets, StopRuleEndsOnTheFullLoopsPathNoLater) {
  const TriMesh mesh = make_implicit_blob(12);
  ShellOptions o;
  o.method = OffsetMethod::Poisson;
  o.height = 0.1;
  const PreventionResult stopped = generate_valid_shell(mesh, o);
  o.prevention.min_gain = 0;  // raise until every bracket is within the tolerance
  const PreventionResult full = generate_valid_shell(mesh, o);
  ASSERT_TRUE(stopped.result.status.ok()) << stopped.result.status.message;
  ASSERT_TRUE(full.result.status.ok()) << full.result.status.message;
  ASSERT_FALSE(stopped.initial.valid());
  EXPECT_LT(stopped.iterations, full.iterations);  // the rule acts on this case (else the test says nothing)
  // The same deterministic rounds up to the stop: the full loop's valid rounds only raise further.
  EXPECT_LE(stopped.achieved.mean_fraction, full.achieved.mean_fraction);
  EXPECT_LT(stopped.achieved.min_fraction, 1.0);
  for (const PreventionResult* p : {&stopped, &full}) {
    EXPECT_TRUE(detect_shell_intersections(p->result.shell, 2).valid());
    EXPECT_LE(offset_per_height(p->result.shell, p->result.requested_vertex_height).max, 1 + 1e-6);
  }
}
