// The barrier offset (issue 9): every output on the generated meshes at 2%, 5% and 10% passes
// the exact detection (spec §5) with zero findings; the energy never increases; no tet is
// inverted at any accepted iterate (recomputed by exact orient3d); a planar patch gives the
// exact offset v + h n; rigid motions commute with the method.
#include "core/offset/barrier/barrier_offset.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/shell/detached_prisms.h"
#include "core/offset/extrusion_directions.h"
#include "core/mesh/procedural_meshes.h"
#include "core/shell/prism_split.h"
#include "core/generation/shell_generation.h"
#include "core/validity/shell_intersections.h"
#include "core/stretch/tet_stretch.h"
#include "core/mesh/vertex_normals.h"
#include "layer_points_shell.h"

using namespace shellmaps;

namespace {

// R of the height ceiling (spec §10) at its one default, ShellOptions'.
const double kR = ShellOptions{}.max_height_ratio;

double diag(const TriMesh& m) { return (m.V.colwise().maxCoeff() - m.V.colwise().minCoeff()).norm(); }

Shell as_shell(const TriMesh& mesh, const MatrixX3d& layer_points, int k) { return layer_points_shell(mesh, layer_points, k); }

struct Case {
  const char* name;
  TriMesh mesh;
};

std::vector<Case> small_meshes() {
  return {{"icosphere", make_icosphere(2)},
          {"torus", make_torus(1.0, 0.35, 24, 12)},
          {"bumpy", make_bumpy_sphere(2, 0.4, 3.0)},
          {"blob", make_implicit_blob(10)},
          {"u-channel", make_u_channel(0.1, 0.5, 0.5, 6, 6, 6)}};
}

// The energy history restarts at each round_start (new targets or a new stage); between
// restarts it never increases.
void expect_non_increasing_within_rounds(const BarrierResult& r, const std::string& what) {
  for (size_t i = 1; i < r.energy_history.size(); ++i) {
    const bool restart =
        std::find(r.round_start.begin(), r.round_start.end(), static_cast<int>(i)) != r.round_start.end();
    if (!restart) {
      EXPECT_LE(r.energy_history[i], r.energy_history[i - 1]) << what << " step " << i;
    }
  }
}

}  // namespace

TEST(BarrierOffset, EveryGeneratedMeshIsValidAtTwoFiveAndTenPercent) {
  for (const Case& c : small_meshes()) {
    for (double frac : {0.02, 0.05, 0.10}) {
      const Eigen::VectorXd h = Eigen::VectorXd::Constant(c.mesh.num_vertices(), frac * diag(c.mesh));
      BarrierOptions o;
      o.max_iterations = 20;
      const BarrierResult r = barrier_offset(c.mesh, h, 1, kR, o);
      ASSERT_TRUE(r.status.ok()) << c.name << " " << frac << ": " << r.status.message;
      EXPECT_TRUE(r.certified) << c.name;
      const ShellIntersections found = detect_shell_intersections(as_shell(c.mesh, r.layer_points, 1));
      EXPECT_TRUE(found.valid()) << c.name << " at " << frac << ": " << found.offset_self_intersections() << " "
                                 << found.offset_base_intersections() << " " << found.num_inverted_tets();
      EXPECT_LE(r.energy_end, r.energy_start * (1 + 1e-12) + 1e-12) << c.name;
    }
  }
}

TEST(BarrierOffset, ANarrowGapIsClearedStepByStep) {
  // The two inner walls of a U-channel 0.1 apart, at h = 0.12 (more than the gap): the first
  // round's end meets the other wall, so later steps are checked one by one and the offending
  // vertices held still. The result passes the exact detection, no accepted iterate inverts,
  // and each round's energy history is non-increasing.
  const TriMesh mesh = make_u_channel(0.1, 0.5, 0.5, 6, 6, 6);
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(mesh.num_vertices(), 0.12);
  BarrierOptions o;
  o.max_iterations = 30;
  const BarrierResult r = barrier_offset(mesh, h, 1, kR, o);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_GT(r.checked_steps, 0);
  EXPECT_GT(r.held_steps, 0);
  EXPECT_TRUE(r.certified);
  const Shell s = as_shell(mesh, r.layer_points, 1);
  EXPECT_TRUE(detect_shell_intersections(s).valid());
  EXPECT_TRUE(all_tets_positive(s));
  expect_non_increasing_within_rounds(r, "u-channel");
  EXPECT_LT(r.target_fraction.minCoeff(), 1.0);  // the walls' targets were lowered
}

TEST(BarrierOffset, TwoLayersAreValid) {
  const TriMesh mesh = make_bumpy_sphere(2, 0.4, 3.0);
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(mesh.num_vertices(), 0.1 * diag(mesh));
  BarrierOptions o;
  o.max_iterations = 15;
  const BarrierResult r = barrier_offset(mesh, h, 2, kR, o);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_TRUE(detect_shell_intersections(as_shell(mesh, r.layer_points, 2)).valid());
}

TEST(BarrierOffset, EnergyNeverIncreasesAndNoIterateInverts) {
  const TriMesh mesh = make_bumpy_sphere(2, 0.4, 3.0);
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(mesh.num_vertices(), 0.1 * diag(mesh));
  const std::pair<BarrierEnergy, BarrierSolver> runs[] = {{BarrierEnergy::ArapInverse, BarrierSolver::Newton},
                                                          {BarrierEnergy::SymmetricDirichlet, BarrierSolver::Newton},
                                                          {BarrierEnergy::Conformal, BarrierSolver::Newton},
                                                          {BarrierEnergy::Stretch, BarrierSolver::Newton},
                                                          {BarrierEnergy::ArapInverse, BarrierSolver::Sobolev}};
  for (const auto& [e, solver] : runs) {
    // Run 1, 2, ..., 6 iterations (no certification, so every run continues the same path):
    // each prefix ends inversion-free (exact orient3d) and the history is non-increasing.
    BarrierOptions o;
    o.energy = e;
    o.solver = solver;
    o.certify = false;
    o.max_iterations = 6;
    o.tolerance = 0;
    const BarrierResult full = barrier_offset(mesh, h, 1, kR, o);
    ASSERT_TRUE(full.status.ok()) << full.status.message;
    ASSERT_GE(full.energy_history.size(), 3u);
    // Non-increasing within each stage (the warm start, then the Stretch refinement).
    expect_non_increasing_within_rounds(full, to_string(e));
    EXPECT_LT(full.energy_end, full.energy_start);
    for (int it = 1; it <= full.iterations; ++it) {
      o.max_iterations = it;
      const BarrierResult r = barrier_offset(mesh, h, 1, kR, o);
      ASSERT_TRUE(r.status.ok());
      EXPECT_TRUE(all_tets_positive(as_shell(mesh, r.layer_points, 1))) << to_string(e) << " iterate " << it;
    }
  }
}

TEST(BarrierOffset, NewtonConvergesWhereTheSobolevGradientStalls) {
  // The deep dents of the bumpy sphere force thin start tets: the barrier's curvature there
  // dwarfs the Poisson matrix, so Sobolev steps are cut to tiny lengths by the flip-free
  // bound, while projected Newton scales each tet's own stiffness and converges.
  const TriMesh mesh = make_bumpy_sphere(2, 0.5, 4.0);
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(mesh.num_vertices(), 0.3 * diag(mesh));
  const ExtrusionDirections ed = extrusion_directions(mesh);
  const UniformThickness ut = max_uniform_thickness(mesh, ed.d, h, 1);
  ASSERT_LT(ut.fraction, 1.0);  // the dents bind
  BarrierOptions o;
  o.stretch_refinement = false;  // one energy, two solvers
  o.certify = false;
  o.max_iterations = 40;
  o.tolerance = 1e-7;
  const BarrierResult newton = barrier_offset(mesh, h, 1, kR, o);
  ASSERT_TRUE(newton.status.ok()) << newton.status.message;
  EXPECT_EQ(newton.stop_reason.rfind("converged", 0), 0u) << newton.stop_reason;
  EXPECT_LT(newton.iterations, 40);
  // Full Newton steps near the optimum (the step bound is not what limits it there).
  ASSERT_FALSE(newton.step_history.empty());
  EXPECT_EQ(newton.step_history.back(), 1.0);
  o.solver = BarrierSolver::Sobolev;
  o.max_iterations = newton.iterations;
  const BarrierResult sobolev = barrier_offset(mesh, h, 1, kR, o);
  ASSERT_TRUE(sobolev.status.ok()) << sobolev.status.message;
  EXPECT_LT(newton.energy_end, sobolev.energy_end);
  EXPECT_DOUBLE_EQ(newton.energy_start, sobolev.energy_start);
  // The thickest per-vertex start is thicker than the largest uniform one.
  EXPECT_GT(newton.start_fraction, ut.fraction);
}

TEST(BarrierOffset, ConformalEnergyIsValidAndKeepsMoreThicknessThanArap) {
  // The conformal energy lets a tet's thickness follow its tangential stretch, so it keeps
  // more of the requested height than as-rigid-as-possible on a curved surface.
  const TriMesh mesh = make_bumpy_sphere(2, 0.4, 3.0);
  const int n = mesh.num_vertices();
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(n, 0.1 * diag(mesh));
  auto mean_offset = [&](const BarrierResult& r) {
    double sum = 0;
    for (int i = 0; i < n; ++i) sum += (r.layer_points.row(i) - mesh.V.row(i)).norm() / h[i];
    return sum / n;
  };
  BarrierOptions o;
  o.stretch_refinement = false;  // the energies themselves
  o.max_iterations = 30;
  const BarrierResult arap = barrier_offset(mesh, h, 1, kR, o);
  o.energy = BarrierEnergy::Conformal;
  const BarrierResult conf = barrier_offset(mesh, h, 1, kR, o);
  ASSERT_TRUE(arap.status.ok() && conf.status.ok());
  EXPECT_TRUE(conf.certified);
  EXPECT_TRUE(detect_shell_intersections(as_shell(mesh, conf.layer_points, 1)).valid());
  EXPECT_GT(mean_offset(conf), mean_offset(arap));
  EXPECT_LE(mean_offset(conf), 1.5);
}

TEST(BarrierOffset, StretchRefinementLowersL2nAndKeepsMoreThicknessThanArapAlone) {
  // The default two stages (ARAP warm start, then the Stretch energy) against ARAP alone, both
  // certified: the measured L2n (spec §6, recomputed here) is lower and the shell thicker.
  const TriMesh mesh = make_bumpy_sphere(2, 0.4, 3.0);
  const int n = mesh.num_vertices();
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(n, 0.1 * diag(mesh));
  auto measure = [&](const BarrierResult& b, double& l2n, double& offset) {
    const Shell s = as_shell(mesh, b.layer_points, 1);
    const MatrixX12d TC = detached_tet_corners(mesh, face_normals(mesh), h, 1, s.T, s.prism_id);
    l2n = finalize_stretch(stretch_sums(compute_tet_stretch(s.X, s.T, TC, Eigen::VectorXi()))).l2;
    offset = 0;
    for (int i = 0; i < n; ++i) offset += (b.layer_points.row(i) - mesh.V.row(i)).norm() / h[i] / n;
  };
  BarrierOptions o;
  const BarrierResult both = barrier_offset(mesh, h, 1, kR, o);
  o.stretch_refinement = false;
  const BarrierResult arap = barrier_offset(mesh, h, 1, kR, o);
  ASSERT_TRUE(both.status.ok() && arap.status.ok());
  ASSERT_TRUE(both.certified && arap.certified);
  EXPECT_TRUE(detect_shell_intersections(as_shell(mesh, both.layer_points, 1)).valid());
  double l2_both, off_both, l2_arap, off_arap;
  measure(both, l2_both, off_both);
  measure(arap, l2_arap, off_arap);
  EXPECT_LT(l2_both, l2_arap);
  EXPECT_GT(off_both, off_arap);
  EXPECT_LE(both.energy_end, both.energy_start);
}

TEST(BarrierOffset, TheDefaultStoppingRuleLosesNoVisibleL2n) {
  // The default tolerances (the warm stage's and the last stage's) against ones 30x tighter,
  // both certified, on the bumpy sphere at 10%: the default stops in fewer steps, and the
  // measured L2n (spec §6, recomputed here) is within 1e-3 of the tighter run's.
  const TriMesh mesh = make_bumpy_sphere(2, 0.4, 3.0);
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(mesh.num_vertices(), 0.1 * diag(mesh));
  auto l2n = [&](const BarrierResult& b) {
    const Shell s = as_shell(mesh, b.layer_points, 1);
    const MatrixX12d TC = detached_tet_corners(mesh, face_normals(mesh), h, 1, s.T, s.prism_id);
    return finalize_stretch(stretch_sums(compute_tet_stretch(s.X, s.T, TC, Eigen::VectorXi()))).l2;
  };
  const BarrierOptions o;
  BarrierOptions tight = o;
  tight.tolerance /= 30;
  tight.warm_tolerance /= 30;
  const BarrierResult a = barrier_offset(mesh, h, 1, kR, o);
  const BarrierResult b = barrier_offset(mesh, h, 1, kR, tight);
  ASSERT_TRUE(a.status.ok() && b.status.ok());
  ASSERT_TRUE(a.certified && b.certified);
  EXPECT_EQ(a.stop_reason, "converged");
  EXPECT_LT(a.iterations, b.iterations);
  EXPECT_LT(l2n(a), l2n(b) + 1e-3);
}

TEST(BarrierOffset, EnergiesAreReportedInTheLastStagesUnits) {
  // With no iterations the Stretch stage never runs, yet energy_start and energy_end are both
  // the Stretch energy of the start shell (not the warm start's ARAP energy).
  const TriMesh mesh = make_bumpy_sphere(2, 0.4, 3.0);
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(mesh.num_vertices(), 0.1 * diag(mesh));
  BarrierOptions o;
  o.max_iterations = 0;
  const BarrierResult r = barrier_offset(mesh, h, 1, kR, o);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.iterations, 0);
  EXPECT_DOUBLE_EQ(r.energy_end, r.energy_start);
  o.energy = BarrierEnergy::Stretch;  // the same shell measured by a Stretch-only run
  const BarrierResult s = barrier_offset(mesh, h, 1, kR, o);
  ASSERT_TRUE(s.status.ok());
  EXPECT_DOUBLE_EQ(r.energy_start, s.energy_start);
}

TEST(BarrierOffset, StretchEnergyIsTheMetricAndLowersIt) {
  // Energy Stretch is V' L2n^2 (spec §6, the intrinsic texture space) plus the barrier: its
  // per-volume value bounds the measured L2n^2 from above, and descending it lowers L2n below
  // the start's.
  const TriMesh mesh = make_bumpy_sphere(2, 0.4, 3.0);
  const int n = mesh.num_vertices();
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(n, 0.1 * diag(mesh));
  BarrierOptions o;
  o.energy = BarrierEnergy::Stretch;
  o.max_iterations = 0;
  const BarrierResult start = barrier_offset(mesh, h, 1, kR, o);
  o.max_iterations = 30;
  const BarrierResult r = barrier_offset(mesh, h, 1, kR, o);
  ASSERT_TRUE(start.status.ok() && r.status.ok()) << r.status.message;
  auto l2n = [&](const BarrierResult& b) {
    const Shell s = as_shell(mesh, b.layer_points, 1);
    const MatrixX12d TC = detached_tet_corners(mesh, face_normals(mesh), h, 1, s.T, s.prism_id);
    return finalize_stretch(stretch_sums(compute_tet_stretch(s.X, s.T, TC, Eigen::VectorXi()))).l2;
  };
  const double l0 = l2n(start), l1 = l2n(r);
  EXPECT_LE(l0 * l0, start.energy_end * (1 + 1e-9));
  EXPECT_LE(l1 * l1, r.energy_end * (1 + 1e-9));
  EXPECT_GE(l1, 1.0);
  EXPECT_LT(l1, l0);
  EXPECT_TRUE(r.certified);
}

TEST(BarrierOffset, PlanarPatchGivesTheExactOffset) {
  const TriMesh mesh = make_planar_patch(8, 6, 1.0, 0.75);
  const double hh = 0.1;
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(mesh.num_vertices(), hh);
  for (int k : {1, 3}) {
    const BarrierResult r = barrier_offset(mesh, h, k, kR, {});
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_LE(r.iterations, 1);
    const int n = mesh.num_vertices();
    for (int l = 1; l <= k; ++l)
      for (int i = 0; i < n; ++i) {
        const Eigen::RowVector3d want = mesh.V.row(i) + Eigen::RowVector3d(0, 0, hh * l / k);
        EXPECT_LT((r.layer_points.row((l - 1) * n + i) - want).norm(), 1e-9);
      }
  }
}

TEST(BarrierOffset, RigidMotionsCommute) {
  const TriMesh mesh = make_bumpy_sphere(2, 0.4, 3.0);
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(mesh.num_vertices(), 0.08 * diag(mesh));
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
  const Eigen::RowVector3d tr(0.3, -1.2, 2.0);
  TriMesh moved = mesh;
  moved.V = (mesh.V * R.transpose()).rowwise() + tr;
  BarrierOptions o;
  o.max_iterations = 10;
  const BarrierResult a = barrier_offset(mesh, h, 1, kR, o);
  const BarrierResult b = barrier_offset(moved, h, 1, kR, o);
  ASSERT_TRUE(a.status.ok() && b.status.ok());
  EXPECT_EQ(a.iterations, b.iterations);
  const MatrixX3d back = ((b.layer_points.rowwise() - tr) * R);
  EXPECT_LT((back - a.layer_points).cwiseAbs().maxCoeff(), 1e-6 * diag(mesh));
  EXPECT_NEAR(a.energy_end, b.energy_end, 1e-9 * std::max(1.0, a.energy_end));
}

TEST(BarrierOffset, RejectsBadInput) {
  const TriMesh mesh = make_icosphere(1);
  Eigen::VectorXd h = Eigen::VectorXd::Constant(mesh.num_vertices(), 0.1);
  EXPECT_EQ(barrier_offset(mesh, h, 0, kR).status.code, StatusCode::InvalidArgument);
  h[5] = -1;
  const BarrierResult r = barrier_offset(mesh, h, 1, kR);
  EXPECT_EQ(r.status.code, StatusCode::InvalidArgument);
  EXPECT_EQ(r.status.vertex, 5);
}

namespace {

// Spec §10: the largest |p_(l,i) - p_(0,i)| / ((l / k) h_i) over the shell.
double largest_offset_over_ceiling(const TriMesh& mesh, const MatrixX3d& layer_points, const Eigen::VectorXd& h,
                                   int k) {
  const int n = mesh.num_vertices();
  double m = 0;
  for (int l = 1; l <= k; ++l)
    for (int i = 0; i < n; ++i)
      m = std::max(m, (layer_points.row((l - 1) * n + i) - mesh.V.row(i)).norm() / (h[i] * l / k));
  return m;
}

}  // namespace

TEST(BarrierOffset, EveryShellVertexStaysUnderItsHeightCeiling) {
  // Spec §10 at 2, 5 and 10% and with a height field varying by 3x over the mesh; one case with
  // two layers (layer l at most l h_i / k). Without the ceiling the 10% shell rises above h.
  const TriMesh mesh = make_bumpy_sphere(2, 0.4, 3.0);
  const int n = mesh.num_vertices();
  const double d = diag(mesh);
  struct Run {
    Eigen::VectorXd h;
    int k;
  };
  std::vector<Run> runs;
  for (double frac : {0.02, 0.05, 0.10}) runs.push_back({Eigen::VectorXd::Constant(n, frac * d), 1});
  Eigen::VectorXd field(n);
  for (int i = 0; i < n; ++i) field[i] = 0.1 * d * (0.5 + 0.25 * (1 + std::sin(3 * mesh.V(i, 0) + 2 * mesh.V(i, 2))));
  runs.push_back({field, 1});
  runs.push_back({Eigen::VectorXd::Constant(n, 0.1 * d), 2});
  for (const Run& run : runs) {
    BarrierOptions o;
    o.max_iterations = 20;
    const BarrierResult r = barrier_offset(mesh, run.h, run.k, kR, o);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_LE(largest_offset_over_ceiling(mesh, r.layer_points, run.h, run.k), 1 + 1e-6) << run.h.mean() / d;
    const Shell s = as_shell(mesh, r.layer_points, run.k);
    EXPECT_TRUE(detect_shell_intersections(s).valid());
    EXPECT_TRUE(all_tets_positive(s));
    expect_non_increasing_within_rounds(r, "ceiling");
  }
  BarrierOptions free;
  free.max_iterations = 20;
  const BarrierResult r = barrier_offset(mesh, runs[2].h, 1, std::numeric_limits<double>::infinity(), free);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_GT(largest_offset_over_ceiling(mesh, r.layer_points, runs[2].h, 1), 1.0);  // the ceiling matters here
}

TEST(BarrierOffset, ARatioAboveOneLetsTheOffsetAboveHButNeverAboveRh) {
  const TriMesh mesh = make_bumpy_sphere(2, 0.4, 3.0);
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(mesh.num_vertices(), 0.1 * diag(mesh));
  BarrierOptions o;
  o.max_iterations = 20;
  const BarrierResult r = barrier_offset(mesh, h, 1, 1.5, o);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const double m = largest_offset_over_ceiling(mesh, r.layer_points, h, 1);
  EXPECT_GT(m, 1.0);
  EXPECT_LE(m, 1.5 * (1 + 1e-6));
  EXPECT_EQ(barrier_offset(mesh, h, 1, 0.9, o).status.code, StatusCode::InvalidArgument);
}
