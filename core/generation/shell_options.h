#pragma once
// The options and the result of shell generation (spec §2-§5): method, heights, layers,
// texture space, prevention and the barrier's settings (nested) in; the shell, timings and the
// heights reached out. Read by core/generation/shell_generation.h and the parts it calls.
#include <string>
#include <vector>

#include "core/base/eigen_types.h"
#include "core/generation/prevention_options.h"
#include "core/mesh/tri_mesh.h"
#include "core/offset/barrier/barrier_options.h"
#include "core/offset/offset_method.h"
#include "core/shell/shell.h"
#include "core/base/status.h"
#include "core/texture/texture_space_kind.h"

namespace shellmaps {

struct ShellOptions {
  OffsetMethod method = OffsetMethod::Barrier;
  double height = 0.1;              // global h: absolute, or a fraction of the bbox diagonal
  bool height_is_fraction = true;
  Eigen::VectorXd vertex_height;    // optional per-vertex h_i (n values), read like `height`
  int layers = 1;                   // k >= 1
  TextureSpaceKind texture = TextureSpaceKind::Intrinsic;
  // Spec §5: detect self-intersections and lower the height where needed, by adaptive steps
  // (core/generation/intersection_prevention.h). Off here; vtkShellGenerator and `shellmap generate` turn it on.
  // Method Barrier ignores it: its result is always certified by its own detection.
  bool prevent_intersections = false;
  // Spec §5, the prevention loop's bounds and steps (when prevent_intersections is on).
  PreventionOptions prevention;
  // Method Barrier (core/offset/barrier/barrier_options.h): energy, solver, descent iterations,
  // tolerance, Stretch refinement, start and certification.
  BarrierOptions barrier;
  // The height ceiling (spec §10): every shell vertex within (l / k) R h_i of its base vertex.
  // Method Barrier holds it inside its descent; Poisson's points beyond it are moved back onto
  // it (before the prevention loop's detection, when that runs); normal offsets lie on it; the
  // distance-gradient baseline is left as published (it may exceed h). R >= 1, +inf: none.
  double max_height_ratio = 1.0;
  // Method Barrier: never worse than the paper's method. The valid Poisson shell (spec §3.4 with
  // §5 prevention, under the same ceiling) is generated too, and returned instead when its L2n
  // (spec §6, each shell against its own texture corners) is lower. Costs the prevention loop.
  bool barrier_poisson_guard = true;
  // Spec §10, per base vertex: pinned (height 0 in shell and texture space). Filled by
  // generate_shell itself (core/generation/pinned_shell.h) for the methods that prevent intersections;
  // empty: not looked for yet.
  std::vector<char> pinned;
};

struct ShellTimings {  // seconds
  double assemble = 0, factor = 0, solve = 0, total = 0;
};

struct ShellResult {
  Status status;
  Shell shell;
  ShellTimings time;
  double height = 0;            // the absolute global height used
  Eigen::VectorXd vertex_height;  // absolute h_i used per base vertex
  Eigen::VectorXd requested_vertex_height;  // absolute h_i asked for (> vertex_height where prevention lowered it)
  // Filled when options.prevent_intersections (spec §5), and always by method Barrier (its
  // certified target heights, its detection rounds and stop reason); empty / defaults otherwise.
  Eigen::VectorXd achieved_vertex_height;  // absolute achieved h_i per base vertex (= vertex_height)
  Eigen::VectorXd achieved_face_height;    // per base face: mean of its vertices' achieved h_i
  double min_achieved_height_fraction = 1;  // min over vertices of achieved / requested
  int prevention_iterations = 0;            // offset solves made by the prevention loop
  std::string prevention_stop;              // why the loop stopped ("converged", ...)
  int redirected_vertices = 0;              // moved along a valid direction instead of the method's
  // Method Barrier: accepted descent steps and the energy per unit reference volume.
  int iterations = 0;
  double energy_start = 0, energy_end = 0;
  // Spec §10: largest |p_(l,i) - p_(0,i)| / ((l / k) h_i) over the shell and the mean of the
  // top layer's |p_(k,i) - p_(0,i)| / h_i, both against the requested heights.
  double max_offset_over_h = 0, mean_offset_over_h = 0;
  int ceiling_clamped = 0;  // points moved back onto the ceiling (methods Poisson, PoissonLsq)
  // Method Barrier with barrier_poisson_guard: the L2n of both shells, and whether the valid
  // Poisson shell was returned (its prevention fields then describe it).
  double guard_barrier_l2n = 0, guard_poisson_l2n = 0;
  bool guard_kept_poisson = false;
  // Method Barrier offered the valid Poisson shell as its start (the guard): the descent began
  // there (not at its thin extrusion), its energy being lower.
  bool barrier_from_poisson = false;
  // Spec §10: vertices pinned (ids of the input mesh, which the refined base keeps), input
  // faces split around them, and the refined base mesh the shell is built on (empty when none).
  std::vector<int> pinned_vertices;
  int refined_faces = 0;
  TriMesh refined_base;
};

}  // namespace shellmaps
