#pragma once
// The valid start of the barrier offset (spec §10 extrusion directions, spec §5 detection):
// per-vertex extrusion directions, the thickest per-vertex extrusion that exact orient3d
// accepts and, when certifying, the vertices of offending faces lowered until the exact
// detection finds nothing. Internal to core/offset/barrier/barrier_offset.cpp.
#include "core/base/progress.h"
#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"
#include "core/offset/barrier/barrier_options.h"
#include "core/shell/shell.h"

namespace shellmaps {
namespace barrier_detail {

struct BarrierStart {
  Status status;
  Shell shell;               // the valid thin shell the descent starts from
  double mean_fraction = 0;  // mean over vertices of start thickness / requested height
  double seconds_detect = 0;  // in the exact detection
  // What certification lowers: per-vertex fractions, extrusion directions, the uniform fraction.
  Eigen::VectorXd fractions;
  MatrixX3d directions;
  double uniform_fraction = 0;
};

// The start for heights h (n values, > 0) and k >= 1 layers, as the barrier's options ask
// (start_margin, start_ratio, start_lower_factor, certify, ring). On failure the status
// names the problem (a face that stays invalid at the lowest thickness).
BarrierStart barrier_start(const TriMesh& mesh, const Eigen::VectorXd& h, int k, const BarrierOptions& o,
                           int detect_threads, const Progress& progress);

// Its two steps: the thin start (every tet positive by exact orient3d), and its certification
// (the vertices of faces the exact detection flags lowered until it finds nothing), in place.
BarrierStart thin_barrier_start(const TriMesh& mesh, const Eigen::VectorXd& h, int k, const BarrierOptions& o,
                                const Progress& progress);
// Aborted (progress.aborted()) is checked before each detection round.
void certify_barrier_start(const TriMesh& mesh, const Eigen::VectorXd& h, int k, const BarrierOptions& o,
                           int detect_threads, BarrierStart& start, const Progress& progress = {});

}  // namespace barrier_detail
}  // namespace shellmaps
