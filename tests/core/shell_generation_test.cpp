// Tests of core/generation/shell_generation.h: names, heights, layout of the Shell, errors.
#include "core/generation/shell_generation.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>
#include <utility>

#include <Eigen/Geometry>

#include "core/generation/shell_build.h"
#include "core/geometry/closest_point.h"
#include "core/shell/detached_prisms.h"
#include "core/shell/prism_split.h"
#include "core/mesh/procedural_meshes.h"
#include "core/offset/extrusion_directions.h"
#include "core/stretch/tet_stretch.h"
#include "core/texture/texture_space.h"

namespace shellmaps {
namespace {

double diag(const TriMesh& m) { return (m.V.colwise().maxCoeff() - m.V.colwise().minCoeff()).norm(); }

TEST(ShellGeneration, NamesRoundTrip) {
  for (OffsetMethod m : {OffsetMethod::Poisson, OffsetMethod::PoissonLsq, OffsetMethod::Normal,
                         OffsetMethod::DistanceGradient}) {
    OffsetMethod back = OffsetMethod::Normal;
    ASSERT_TRUE(parse_offset_method(to_string(m), back));
    EXPECT_EQ(back, m);
  }
  for (TextureSpaceKind t : {TextureSpaceKind::Intrinsic, TextureSpaceKind::UV}) {
    TextureSpaceKind back = TextureSpaceKind::Intrinsic;
    ASSERT_TRUE(parse_texture_space(to_string(t), back));
    EXPECT_EQ(back, t);
  }
  OffsetMethod m;
  TextureSpaceKind t;
  EXPECT_FALSE(parse_offset_method("Poisson", m));
  EXPECT_FALSE(parse_offset_method("", m));
  EXPECT_FALSE(parse_texture_space("UVW", t));
}

TEST(ShellGeneration, PlanarPatchShellHasTheContractLayout) {
  const TriMesh mesh = make_planar_patch(5, 3, 2.0, 1.0);
  const int n = mesh.num_vertices(), nf = mesh.num_faces(), k = 2;
  for (OffsetMethod method : {OffsetMethod::Poisson, OffsetMethod::PoissonLsq, OffsetMethod::Normal,
                              OffsetMethod::DistanceGradient}) {
    ShellOptions o;
    o.method = method;
    o.height = 0.1;
    o.height_is_fraction = true;
    o.layers = k;
    o.texture = TextureSpaceKind::UV;
    const ShellResult r = generate_shell(mesh, o);
    ASSERT_TRUE(r.status.ok()) << to_string(method) << ": " << r.status.message;
    const Shell& s = r.shell;
    const double h = 0.1 * diag(mesh);
    EXPECT_NEAR(r.height, h, 1e-15);
    EXPECT_EQ(s.base_vertices, n);
    EXPECT_EQ(s.base_faces, nf);
    EXPECT_EQ(s.layers, k);
    ASSERT_EQ(s.num_points(), (k + 1) * n);
    ASSERT_EQ(s.num_tets(), 3 * k * nf);
    EXPECT_EQ(s.X.topRows(n), mesh.V);
    // Layer l lies at h l / k above the plane; the distance-gradient flow bends outward within
    // a few sigma of the rim of so small a patch (core/geometry/regularized_distance.h), so for it the
    // layer lies at distance h l / k from the patch instead.
    const ClosestPointQuery patch(mesh.V, mesh.F);
    for (int l = 0; l <= k; ++l)
      for (int i = 0; i < n; ++i) {
        const Eigen::RowVector3d x = s.X.row(s.point_id(l, i));
        if (method == OffsetMethod::DistanceGradient)
          EXPECT_NEAR(std::sqrt(patch.closest(x.transpose()).squared_distance), h * l / k, 1e-9);
        else
          EXPECT_LT((x - mesh.V.row(i) - Eigen::RowVector3d(0, 0, h * l / k)).norm(), 1e-9);
      }
    Eigen::VectorXi pid, lay;
    EXPECT_EQ(s.T, split_prisms(mesh.F, n, k, &pid, &lay));
    EXPECT_EQ(s.prism_id, pid);
    EXPECT_EQ(s.layer, lay);
    ASSERT_EQ(s.texture_corners.rows(), s.num_tets());
    ASSERT_EQ(s.texture_orientation.size(), s.num_tets());
    // Shell tets of a flat patch are positive, and so are its texture tets.
    for (int t = 0; t < s.num_tets(); ++t) {
      const auto X = [&](int q) { return Eigen::Vector3d(s.X.row(s.T(t, q)).transpose()); };
      EXPECT_GT(tet_signed_volume(X(0), X(1), X(2), X(3)), 0);
      const auto C = [&](int q) { return Eigen::Vector3d(s.texture_corners.block<1, 3>(t, 3 * q).transpose()); };
      EXPECT_GT(tet_signed_volume(C(0), C(1), C(2), C(3)), 0);
    }
  }
}

TEST(ShellGeneration, ConstantHeightFieldEqualsTheGlobalHeight) {
  const TriMesh mesh = make_torus(2.0, 0.6, 12, 8);
  ShellOptions a;
  a.height = 0.15;
  a.height_is_fraction = false;
  a.layers = 2;
  ShellOptions b = a;
  b.height = 123.0;  // ignored when a field is given
  b.vertex_height = Eigen::VectorXd::Constant(mesh.num_vertices(), 0.15);
  const ShellResult ra = generate_shell(mesh, a), rb = generate_shell(mesh, b);
  ASSERT_TRUE(ra.status.ok() && rb.status.ok());
  EXPECT_LT((ra.shell.X - rb.shell.X).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(rb.height, 0.15, 1e-15);
  // A fraction field is scaled by the diagonal like the global fraction.
  ShellOptions c = a;
  c.height = 0.15 / diag(mesh);
  c.height_is_fraction = true;
  const ShellResult rc = generate_shell(mesh, c);
  ASSERT_TRUE(rc.status.ok());
  EXPECT_LT((ra.shell.X - rc.shell.X).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(ShellGeneration, BadRequestsAreNamed) {
  const TriMesh mesh = make_planar_patch(3, 3);
  ShellOptions o;
  for (double bad : {0.0, -0.1, std::nan(""), HUGE_VAL}) {
    o.height = bad;
    const ShellResult r = generate_shell(mesh, o);
    EXPECT_EQ(r.status.code, StatusCode::InvalidArgument);
    EXPECT_NE(r.status.message.find("height"), std::string::npos);
    EXPECT_EQ(r.shell.num_points(), 0);
  }
  o.height = 0.1;
  o.layers = 0;
  EXPECT_EQ(generate_shell(mesh, o).status.code, StatusCode::InvalidArgument);
  EXPECT_NE(generate_shell(mesh, o).status.message.find("layers"), std::string::npos);
  o.layers = 1;
  o.vertex_height = Eigen::VectorXd::Constant(mesh.num_vertices(), 0.1);
  o.vertex_height[5] = -1;
  const ShellResult r = generate_shell(mesh, o);
  EXPECT_EQ(r.status.code, StatusCode::InvalidArgument);
  EXPECT_EQ(r.status.vertex, 5);
  o.vertex_height = Eigen::VectorXd::Constant(3, 0.1);
  EXPECT_EQ(generate_shell(mesh, o).status.code, StatusCode::InvalidArgument);
  o.vertex_height.resize(0);
  o.texture = TextureSpaceKind::UV;
  EXPECT_EQ(generate_shell(make_icosphere(1), o).status.code, StatusCode::InvalidArgument);
  // A degenerate face is refused by validate_for_shell, naming it.
  TriMesh bad = mesh;
  bad.V.row(bad.F(2, 1)) = bad.V.row(bad.F(2, 0));
  o.texture = TextureSpaceKind::Intrinsic;
  const ShellResult rb = generate_shell(bad, o);
  EXPECT_FALSE(rb.status.ok());
  EXPECT_GE(rb.status.face, 0);
}

TEST(ShellGeneration, IcosphereShellIsOutsideWithPositiveTets) {
  const TriMesh mesh = make_icosphere(3);
  ShellOptions o;
  o.height = 0.05;
  o.layers = 2;
  const ShellResult r = generate_shell(mesh, o);
  ASSERT_TRUE(r.status.ok());
  const Shell& s = r.shell;
  const int n = mesh.num_vertices();
  for (int l = 1; l <= 2; ++l)
    for (int i = 0; i < n; ++i) EXPECT_GT(s.X.row(s.point_id(l, i)).norm(), s.X.row(s.point_id(l - 1, i)).norm());
  for (int t = 0; t < s.num_tets(); ++t) {
    const auto X = [&](int q) { return Eigen::Vector3d(s.X.row(s.T(t, q)).transpose()); };
    ASSERT_GT(tet_signed_volume(X(0), X(1), X(2), X(3)), 0) << "tet " << t;
  }
  EXPECT_GE(r.time.total, r.time.assemble + r.time.factor + r.time.solve);
}

}  // namespace
}  // namespace shellmaps

namespace shellmaps {
namespace {

// The distance-gradient offset is left out here: it is owned and tested by
// core/distance_gradient_offset (on this torus it deviated by ~1e-3 under a pure rotation).
TEST(ShellGeneration, PoissonAndNormalCommuteWithRigidMotionAndScaling) {
  const TriMesh mesh = make_torus(2.0, 0.7, 12, 8);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(-1.1, Eigen::Vector3d(0.6, 0.2, -0.4).normalized()).toRotationMatrix();
  const Eigen::RowVector3d t(-0.7, 3.0, 1.2);
  const double s = 0.45;
  TriMesh moved = mesh;
  moved.V = (s * (mesh.V * R.transpose())).rowwise() + t;
  for (OffsetMethod m : {OffsetMethod::Poisson, OffsetMethod::PoissonLsq, OffsetMethod::Normal}) {
    ShellOptions o;
    o.method = m;
    o.height = 0.2;  // absolute (the axis-aligned bounding box is not rotation invariant)
    o.height_is_fraction = false;
    o.layers = 2;
    ShellOptions om = o;
    om.height = s * o.height;
    const ShellResult a = generate_shell(mesh, o), b = generate_shell(moved, om);
    ASSERT_TRUE(a.status.ok() && b.status.ok()) << to_string(m);
    const MatrixX3d expect = (s * (a.shell.X * R.transpose())).rowwise() + t;
    const double tol = 1e-9 * expect.cwiseAbs().maxCoeff();
    EXPECT_LT((b.shell.X - expect).cwiseAbs().maxCoeff(), tol) << to_string(m);
  }
}

TEST(ShellGeneration, AtlasCornersOnThePreventionPathAreThoseOfTheBaseMeshAtlas) {
  // generate_shell makes an atlas (or LSCM) texture space once and builds every shell of the
  // prevention loop and of the default's guard from it: the valid shell's (u, v) corners equal the
  // ones texture_corners computes for that shell directly, and an LSCM that cannot be made still fails
  // with its own message.
  const TriMesh mesh = make_implicit_blob(10);
  for (const bool barrier : {false, true}) {
    ShellOptions o;
    o.height = 0.1;
    o.method = barrier ? OffsetMethod::Barrier : OffsetMethod::Poisson;
    o.prevent_intersections = true;
    o.texture = TextureSpaceKind::Atlas;
    const ShellResult r = generate_shell(mesh, o);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    if (!barrier) {
      EXPECT_GT(r.prevention_iterations, 1);  // the loop built more than one shell
    }
    TextureCorners direct;
    ASSERT_TRUE(texture_corners(mesh, r.vertex_height, r.height, o.layers, TextureSpaceKind::Atlas, r.shell.T,
                                r.shell.prism_id, direct)
                    .ok());
    // (u, v) of every corner; w is the height's (the final shell's global height), not the atlas's.
    ASSERT_EQ(direct.corners.rows(), r.shell.texture_corners.rows());
    for (int q = 0; q < 4; ++q)
      EXPECT_EQ(direct.corners.middleCols(3 * q, 2), r.shell.texture_corners.middleCols(3 * q, 2)) << barrier << " " << q;
    EXPECT_EQ(direct.orientation, r.shell.texture_orientation) << barrier;
  }
  ShellOptions o;
  o.texture = TextureSpaceKind::LSCM;  // a closed mesh has no single conformal chart
  const ShellResult r = generate_shell(make_icosphere(2), o);
  EXPECT_FALSE(r.status.ok());
  EXPECT_NE(r.status.message.find("texture space 'lscm'"), std::string::npos) << r.status.message;
}

}  // namespace
}  // namespace shellmaps

namespace shellmaps {
namespace {
double l2n_of(const Shell& s) { return global_stretch(s).l2; }
}  // namespace

TEST(ShellGeneration, TheDefaultIsNeverWorseThanTheValidPoissonShell) {
  // Issue 18: the default (barrier with the Poisson guard) has at most the L2n of Poisson with
  // prevention, recomputed here from both shells; where the barrier ends above it, the guard
  // returns the valid Poisson shell itself.
  int kept = 0, from_poisson = 0;
  for (const TriMesh& mesh : {make_bumpy_sphere(2, 0.4, 3.0), make_implicit_blob(10)}) {
    for (double frac : {0.05, 0.10}) {
      ShellOptions poisson;
      poisson.method = OffsetMethod::Poisson;
      poisson.prevent_intersections = true;
      poisson.height = frac;
      const ShellResult p = generate_shell(mesh, poisson);
      ASSERT_TRUE(p.status.ok()) << p.status.message;
      // The default weight: where offered, the descent starts from the valid Poisson shell (far
      // closer to the optimum than the thin extrusion) and one step already lowers its L2n. A heavy
      // barrier weight makes the thin start's energy the lower one: one step from it stays above Poisson.
      for (const auto& [iterations, weight] : {std::pair{1, 0.02}, {20, 0.02}, {1, 8.0}}) {
        ShellOptions o;
        o.height = frac;
        o.barrier.max_iterations = iterations;
        o.barrier.inverse_weight = weight;
        const ShellResult d = generate_shell(mesh, o);
        ASSERT_TRUE(d.status.ok()) << d.status.message;
        EXPECT_LE(l2n_of(d.shell), l2n_of(p.shell) * (1 + 1e-12)) << frac << " " << iterations;
        EXPECT_LE(d.max_offset_over_h, 1 + 1e-6);
        // The valid Poisson shell is offered as the start only where it is valid at full height.
        if (d.barrier_from_poisson) {
          EXPECT_EQ(p.prevention_stop, "valid at full height");
        }
        from_poisson += d.barrier_from_poisson ? 1 : 0;
        if (d.guard_kept_poisson) {
          EXPECT_EQ(d.shell.X, p.shell.X);  // the same valid Poisson shell
          EXPECT_LT(d.guard_poisson_l2n, d.guard_barrier_l2n);
        }
        kept += d.guard_kept_poisson ? 1 : 0;
      }
    }
  }
  EXPECT_GT(kept, 0);          // the heavy-barrier runs exercise the guard
  EXPECT_GT(from_poisson, 0);  // and the others the Poisson start
}

TEST(ShellGeneration, TheGuardReportsFromTheCallingThreadAndMatchesTheBarrierAlone) {
  // The guard runs the barrier from the thin start on a worker thread while the Poisson loop
  // runs: every progress report and abort poll still comes from the calling thread, the
  // barrier's part of the range (above 0.3) is reported, and the shell is the one the barrier
  // alone gives (a case where plain Poisson inverts tets: the Poisson shell cannot be offered,
  // and the guard runs the worker).
  TriMesh mesh;
  ShellOptions o;
  bool found = false;
  for (const auto& [m, frac] : {std::pair{make_bumpy_sphere(2, 0.4, 3.0), 0.1}, {make_implicit_blob(10), 0.1},
                                {make_bumpy_sphere(2, 0.5, 4.0), 0.2}, {make_torus(1.0, 0.35, 24, 12), 0.3}}) {
    ShellOptions plain;
    plain.method = OffsetMethod::Poisson;
    plain.prevent_intersections = false;
    plain.height = frac;
    const ShellResult p = generate_shell(m, plain);
    if (p.status.ok() && !nonpositive_tets(p.shell).empty()) {
      mesh = m;
      o.height = frac;
      found = true;
      break;
    }
  }
  ASSERT_TRUE(found);
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<int> foreign{0};
  double highest = 0;
  Progress progress;
  progress.report = [&](double f, const std::string&) {
    if (std::this_thread::get_id() != caller) ++foreign;
    else highest = std::max(highest, f);
  };
  progress.aborted = [&]() {
    if (std::this_thread::get_id() != caller) ++foreign;
    return false;
  };
  const ShellResult d = generate_shell(mesh, o, progress);
  ASSERT_TRUE(d.status.ok()) << d.status.message;
  EXPECT_EQ(foreign.load(), 0);
  EXPECT_GE(highest, 0.95);
  ASSERT_FALSE(d.barrier_from_poisson);
  ShellOptions alone = o;
  alone.barrier_poisson_guard = false;
  const ShellResult a = generate_shell(mesh, alone);
  ASSERT_TRUE(a.status.ok()) << a.status.message;
  if (!d.guard_kept_poisson) {
    EXPECT_EQ(d.shell.X, a.shell.X);
  }
  EXPECT_EQ(d.iterations, a.iterations);
}

TEST(ShellGeneration, WhereThePoissonShellIsOfferedTheStoppedWorkerChangesNothing) {
  // The guard starts the thin-start barrier on a worker before the Poisson loop knows whether its
  // shell is valid at full height; where it is (a smooth sphere at 2%), the worker is stopped and
  // the barrier is offered the Poisson shell (barrier_offset_from: it starts from whichever start
  // has the lower energy). The result is that run's on every run (build_barrier_shell_from).
  const TriMesh mesh = make_icosphere(3);
  ShellOptions o;
  o.height = 0.02;
  ShellOptions p = o;
  p.method = OffsetMethod::Poisson;
  p.prevent_intersections = true;
  const ShellResult poisson = generate_shell(mesh, p);
  ASSERT_TRUE(poisson.status.ok()) << poisson.status.message;
  ASSERT_EQ(poisson.prevention_stop, "valid at full height");
  ShellOptions b = o;
  b.barrier_poisson_guard = false;
  const ShellResult from = build_barrier_shell_from(mesh, b, poisson.shell.X.bottomRows(mesh.num_vertices()));
  ASSERT_TRUE(from.status.ok()) << from.status.message;
  for (int run = 0; run < 3; ++run) {
    const ShellResult d = generate_shell(mesh, o);
    ASSERT_TRUE(d.status.ok()) << d.status.message;
    EXPECT_EQ(d.barrier_from_poisson, from.barrier_from_poisson);
    if (!d.guard_kept_poisson) {
      EXPECT_EQ(d.shell.X, from.shell.X);
    }
    EXPECT_EQ(d.iterations, from.iterations);
  }
}

TEST(ShellGeneration, TheGuardStopsOnAbort) {
  // An abort raised while the Poisson loop and the worker's barrier run ends both: Aborted.
  const TriMesh mesh = make_bumpy_sphere(2, 0.4, 3.0);
  ShellOptions o;
  o.height = 0.10;
  int polls = 0;
  Progress progress;
  progress.aborted = [&]() { return ++polls > 5; };
  const ShellResult d = generate_shell(mesh, o, progress);
  EXPECT_EQ(d.status.code, StatusCode::Aborted) << d.status.message;
}

}  // namespace shellmaps
