#pragma once
// The `distance-gradient` baseline offset of Peng, Kristjansson and Zorin 2004 (spec §4, in
// the reading the spec asks for where the literal flow piles up): every base vertex flows
// from v_i + eps N_i along the gradient of their extended, regularized distance, here
// phi = G_sigma * d^2 (core/geometry/regularized_distance.h), until the unsigned distance d to the
// base surface reaches h_i. The literal grad d = (x - cp(x)) / |x - cp(x)| merges flow
// lines on the medial sheet of concavities (tens of thousands of offset self-intersections
// on a 10k bunny); the flow lines of grad phi do not meet.
#include "core/base/eigen_types.h"
#include "core/base/progress.h"
#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

// What the flow did (optional output).
struct DistanceGradientReport {
  int max_steps = 0;          // most steps any vertex took
  long long total_steps = 0;  // steps over all vertices
  int unconverged = 0;        // vertices stopped by the step bound before reaching h_i
  double min_reached = 1.0;   // min over vertices of d(top point) / h_i
  double sigma = 0.0;         // width of the Gaussian that regularizes d^2 (units of V)
  double cell = 0.0;          // grid cell of the regularized field (units of V)
};

// Layer points of the distance-gradient offset: layer_points is k n x 3, row (l-1) n + i is
// where the flow line of vertex i first reaches d = (l / k) h_i (h: n absolute heights > 0,
// units of V). The flow starts at v_i + eps N_i, eps = 1e-3 min(h_i / k, l_i) (N_i the
// angle-weighted normal, l_i the mean length of the edges at i). Its direction is grad phi
// with sigma = mean(h) / 2 on a grid of cell mean(h) / 4 (at most 96 cells an axis, sigma at
// least 1.5 cells), blended in from grad d over the first sigma of the flow (where S is
// curved, phi's minimum sits off S) and never descending in d (its component along grad d
// is kept >= 0.1). Midpoint steps of half a cell; the step that passes a layer's distance is
// cut back onto it by regula falsi to 1e-10 h_i. At most 256 + 64 k steps per vertex, after
// which the vertex keeps its last point (counted in report->unconverged). Deterministic
// whatever the thread count; runs over `threads` std::threads (0: hardware concurrency).
// Fails like normal_offset on bad h, layers or a vertex without normal, and with Aborted
// when progress asks to stop.
Status distance_gradient_offset(const TriMesh& mesh, const Eigen::VectorXd& h, int layers, MatrixX3d& layer_points,
                                const Progress& progress = {}, DistanceGradientReport* report = nullptr,
                                int threads = 0);

}  // namespace shellmaps
