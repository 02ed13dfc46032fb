#pragma once
// The `distance-gradient` baseline offset of Peng, Kristjansson and Zorin 2004 (spec §4):
// every base vertex flows along the gradient of the unsigned distance d to the base
// surface, grad d(x) = (x - cp(x)) / |x - cp(x)|, from v_i + eps N_i until d = h_i.
#include "core/eigen_types.h"
#include "core/progress.h"
#include "core/status.h"
#include "core/tri_mesh.h"

namespace shellmaps {

// What the flow did (optional output).
struct DistanceGradientReport {
  int max_steps = 0;          // most steps any vertex took
  long long total_steps = 0;  // steps over all vertices
  int unconverged = 0;        // vertices stopped by the step bound before reaching h_i
  double min_reached = 1.0;   // min over vertices of d(top point) / h_i
};

// Layer points of the distance-gradient offset: layer_points is k n x 3, row (l-1) n + i is
// where the flow line of vertex i first reaches d = (l / k) h_i (h: n absolute heights > 0,
// units of V). The flow starts at v_i + eps N_i, eps = 1e-3 min(h_i / k, l_i) (N_i the
// angle-weighted normal, l_i the mean length of the edges at i), and takes explicit steps
// s = min(target - d, max(l_i / 2, d / 4)) along grad d: a quarter of the current distance,
// at least half an edge, never past the next target (d is 1-Lipschitz, so it cannot
// overshoot); a step that crosses the medial sheet of two parts of S walks to the crossing
// and continues along the sheet (their normals' bisector) instead of zigzagging. A layer is reached when target - d <= 1e-10 h_i; at most 64 + 16 k steps per
// vertex (a deep crease zigzags on the medial axis), after which the vertex keeps its last
// point (counted in report->unconverged). Deterministic whatever the thread count; runs over
// `threads` std::threads (0: hardware concurrency). Fails like normal_offset on bad h,
// layers or a vertex without normal, and with Aborted when progress asks to stop.
Status distance_gradient_offset(const TriMesh& mesh, const Eigen::VectorXd& h, int layers, MatrixX3d& layer_points,
                                const Progress& progress = {}, DistanceGradientReport* report = nullptr,
                                int threads = 0);

}  // namespace shellmaps
