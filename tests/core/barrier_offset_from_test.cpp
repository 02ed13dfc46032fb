// barrier_offset_from (core/offset/barrier/barrier_offset.h): the barrier's descent offered a valid
// start (the valid Poisson shell, spec §5). From it, the energy never increases, the result passes
// the exact detection and stays under the ceiling (spec §10); a start worse than the thin
// extrusion leaves the barrier exactly as barrier_offset; an invalid start is refused.
#include "core/offset/barrier/barrier_offset.h"

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "core/generation/shell_generation.h"
#include "core/mesh/procedural_meshes.h"
#include "core/offset/extrusion_directions.h"
#include "core/validity/shell_intersections.h"
#include "layer_points_shell.h"

using namespace shellmaps;

namespace {

const double kR = ShellOptions{}.max_height_ratio;

Shell as_shell(const TriMesh& mesh, const MatrixX3d& layer_points) { return layer_points_shell(mesh, layer_points, 1); }

// The valid Poisson shell's layer points and its requested heights.
struct PoissonStart {
  MatrixX3d points;
  Eigen::VectorXd h;
};

PoissonStart valid_poisson(const TriMesh& mesh, double frac) {
  ShellOptions o;
  o.method = OffsetMethod::Poisson;
  o.prevent_intersections = true;
  o.height = frac;
  const ShellResult r = generate_shell(mesh, o);
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  return {r.shell.X.bottomRows(mesh.num_vertices()), r.requested_vertex_height};
}

}  // namespace

TEST(BarrierOffsetFrom, DescendsFromTheValidPoissonShell) {
  const TriMesh mesh = make_bumpy_sphere(2, 0.4, 3.0);
  const PoissonStart p = valid_poisson(mesh, 0.10);
  BarrierOptions o;
  o.max_iterations = 20;
  const BarrierResult r = barrier_offset_from(mesh, p.h, 1, kR, p.points, o);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_TRUE(r.started_from_given);  // the Poisson shell is far closer to the optimum than the thin start
  ASSERT_GE(r.energy_history.size(), 2u);
  // One stage (the warm-up is skipped), non-increasing between the rounds' restarts.
  for (size_t i = 1; i < r.energy_history.size(); ++i)
    if (std::find(r.round_start.begin(), r.round_start.end(), static_cast<int>(i)) == r.round_start.end()) {
      EXPECT_LE(r.energy_history[i], r.energy_history[i - 1]) << "step " << i;
    }
  const Shell s = as_shell(mesh, r.layer_points);
  EXPECT_TRUE(detect_shell_intersections(s).valid());
  EXPECT_TRUE(all_tets_positive(s));
  for (int i = 0; i < mesh.num_vertices(); ++i)
    EXPECT_LE((r.layer_points.row(i) - mesh.V.row(i)).norm(), p.h[i] * (1 + 1e-6)) << "vertex " << i;
  // Fewer iterations than from the thin start, to a lower energy.
  const BarrierResult thin = barrier_offset(mesh, p.h, 1, kR, o);
  ASSERT_TRUE(thin.status.ok()) << thin.status.message;
  EXPECT_FALSE(thin.started_from_given);
  EXPECT_LT(r.iterations, thin.iterations);
  EXPECT_LE(r.energy_end, thin.energy_end * (1 + 1e-3));
}

TEST(BarrierOffsetFrom, AStartWorseThanTheThinExtrusionIsNotTaken) {
  // The Poisson shell squeezed to 1% of its thickness: valid, but its barrier is near its pole.
  const TriMesh mesh = make_bumpy_sphere(2, 0.4, 3.0);
  const PoissonStart p = valid_poisson(mesh, 0.05);
  const MatrixX3d thin_start = mesh.V + 0.01 * (p.points - mesh.V);
  ASSERT_TRUE(detect_shell_intersections(as_shell(mesh, thin_start)).valid());
  BarrierOptions o;
  o.max_iterations = 8;
  const BarrierResult r = barrier_offset_from(mesh, p.h, 1, kR, thin_start, o);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_FALSE(r.started_from_given);
  const BarrierResult b = barrier_offset(mesh, p.h, 1, kR, o);
  ASSERT_TRUE(b.status.ok());
  EXPECT_EQ(r.layer_points, b.layer_points);  // bit for bit the barrier from its own start
  EXPECT_EQ(r.iterations, b.iterations);
}

TEST(BarrierOffsetFrom, RefusesAStartThatIsNotValid) {
  const TriMesh mesh = make_bumpy_sphere(1, 0.4, 3.0);
  const PoissonStart p = valid_poisson(mesh, 0.05);
  const int n = mesh.num_vertices();
  EXPECT_EQ(barrier_offset_from(mesh, p.h, 1, kR, p.points.topRows(n - 1)).status.code, StatusCode::InvalidArgument);
  MatrixX3d beyond = p.points;  // vertex 3 at twice the ceiling
  beyond.row(3) = mesh.V.row(3) + 2 * p.h[3] * (p.points.row(3) - mesh.V.row(3)).normalized();
  BarrierResult r = barrier_offset_from(mesh, p.h, 1, kR, beyond);
  EXPECT_EQ(r.status.code, StatusCode::InvalidArgument);
  EXPECT_EQ(r.status.vertex, 3);
  MatrixX3d inverted = p.points;  // vertex 7 below its base point: its tets turn negative
  inverted.row(7) = mesh.V.row(7) - 0.5 * (p.points.row(7) - mesh.V.row(7));
  r = barrier_offset_from(mesh, p.h, 1, kR, inverted);
  EXPECT_EQ(r.status.code, StatusCode::InvalidArgument);
  EXPECT_NE(r.status.message.find("not positive"), std::string::npos) << r.status.message;
  EXPECT_EQ(r.layer_points.rows(), 0);
}
