#pragma once
// The per-vertex rule of the prevention loop (spec §5), shared by the serial loop
// (core/generation/intersection_prevention.h) and the distributed one (distributed/): each base
// vertex keeps a bracket of height fractions, lo (the highest known valid, 0 = none yet) and hi
// (the lowest seen invalid, 2 = never). While nothing valid is known the blamed vertices halve
// (then quarter) below hi. After a valid round the next fraction bisects every open bracket (a
// trial); a vertex blamed in a failed trial returns to lo, the others hold, until a round is valid
// again; the loops stop raising when a valid round gained less than min_gain of the mean fraction
// (raise_has_stalled). Also the vertices whose displacement no height can fix, moved along a
// valid extrusion direction instead.
#include <vector>

#include "core/base/eigen_types.h"
#include "core/generation/prevention_options.h"
#include "core/mesh/tri_mesh.h"
#include "core/offset/extrusion_directions.h"

namespace shellmaps {

struct PreventionBrackets {
  Eigen::VectorXd lo, hi;
  explicit PreventionBrackets(int n) : lo(Eigen::VectorXd::Zero(n)), hi(Eigen::VectorXd::Constant(n, 2.0)) {}
};

// After a valid solve at fractions phi: lo_i = max(lo_i, phi_i).
void record_valid_fractions(const Eigen::VectorXd& phi, PreventionBrackets& b);

// After an invalid solve: hi_i = min(hi_i, phi_i) for every vertex flagged in `bad` that is above
// its valid level (phi_i > lo_i). Returns how many were.
int blame_offending_vertices(const std::vector<char>& bad, const Eigen::VectorXd& phi, PreventionBrackets& b);

// The fallback when no flagged vertex could take the blame (the solve couples vertices):
// every vertex raised in this step (phi_i > lo_i) does. Returns how many.
int blame_raised_vertices(const Eigen::VectorXd& phi, PreventionBrackets& b);

// The blame rule after an invalid solve, shared by the serial and the distributed loop:
// blame_ring(r) blames the vertices within r rings of the findings and says how many took it
// (over all ranks); the rings grow from `ring` (`trial_ring` once a valid level is known) by up to
// blame_reach until some vertex does. False when none did (then blame_raised_vertices).
template <typename BlameRing>
bool blame_in_growing_rings(bool have_valid, const PreventionOptions& options, const BlameRing& blame_ring) {
  const int first = have_valid ? options.trial_ring : options.ring;
  for (int r = first; r <= first + options.blame_reach; ++r)
    if (blame_ring(r) > 0) return true;
  return false;
}

struct FractionStep {
  bool moved = false;    // some phi_i changed
  int stuck_vertex = -1;  // the last vertex that would go below min_fraction (-1: none)
};

// The next proposal, in place. Where a valid level is known: lo for a vertex blamed in the last
// round (phi_i = hi_i); after a valid round (last_valid) the midpoint of [lo, min(hi, 1)], or lo
// once it is narrower than the tolerance; after an invalid one, phi_i unchanged. Where none is:
// half of hi, a quarter below 1/16 of it. pinned: per vertex (may be shorter or empty), at height
// 0 anyway (spec §10).
FractionStep next_fractions(const PreventionBrackets& b, const PreventionOptions& options,
                            const std::vector<char>& pinned, bool last_valid, Eigen::VectorXd& phi);

// The sum of the fractions of the vertices flagged in `counted` (empty: all), each rounded to
// integer units of 2^-32 (exact for the loop's dyadic fractions): an integer sum, so a loop
// spread over ranks gets the same value in any order.
long long fraction_units(const Eigen::VectorXd& phi, const std::vector<char>& counted = {});

// The stop rule of the raising rounds: true when a valid round (fraction sum `units`) raised the
// mean fraction over `vertices` by less than options.min_gain since the previous valid round.
bool raise_has_stalled(long long previous_units, long long units, long long vertices,
                       const PreventionOptions& options);

// Per base vertex: 1 where the top layer's displacement u_i has u_i . n_t <= 0 for an incident
// face t (no lowering of h_i makes its corner tet positive). layer_points: k n x 3, row
// (l - 1) n + i; unit_face_normals: per face of `mesh`.
std::vector<char> invalid_displacement_vertices(const TriMesh& mesh, const MatrixX3d& unit_face_normals, int layers,
                                                const MatrixX3d& layer_points);

// Moves every flagged vertex that has a valid direction d_i (directions.min_dot_i > 0) along it,
// keeping the length of its displacement in every layer. V: the n base points. Returns how many.
int redirect_displacements(const MatrixX3d& V, const std::vector<char>& bad, const ExtrusionDirections& directions,
                           int layers, MatrixX3d& layer_points);

}  // namespace shellmaps
