#pragma once
// The cones and seam turns of a seamless atlas placed by a cross field (spec §10; Bommes, Zimmer,
// Kobbelt 2009, section 3: the field's matchings become the seams' quarter turns). Per face the
// field's direction is carried into its chart's UVs (the face's linear map) at angle g_f; each
// chart is cut from every vertex inside it where the carried field turns (its index is a whole
// number of quarter turns, not 0) along the shortest path of edges to the chart's boundary, so
// that inside the cut charts the angle lifts to a continuous L_f (nearest representative mod 90
// degrees, breadth first over the faces). Across a seam or cut edge from face a to face b, with
// w = arg(b's copy of the edge / a's copy), the turn is k = round((L_a + w - L_b) / 90 degrees):
// the one that carries a's field onto b's. The turns then close around a vertex exactly when
// the field has no singularity there: the cones of the re-solve are the field's singularities.
// Each chart's rotation -mean(L) over its area puts its UV axes along its field.
#include <vector>

#include "core/base/eigen_types.h"
#include "core/mesh/tri_mesh.h"
#include "core/texture/cross_field.h"
#include "core/texture/seam_constraints.h"

namespace shellmaps {

struct FieldCones {
  SeamTurns turns;                   // k of every seam and cut edge, and the cuts
  std::vector<double> chart_rotation;  // per chart: radians, turning its UVs to follow the field
  std::vector<int> cut_vertices;     // vertices inside charts where the carried field turns (cut to the boundary)
  int inconsistent_edges = 0;        // edges inside a cut chart where the lift jumps (0 on disk charts)
};

// `mesh` with per-corner UVs (positively oriented charts), its charts (face_chart, values
// 0..charts-1, as core/mesh/uv_charts.h) and a cross field of it (core/texture/cross_field.h).
FieldCones field_cones(const TriMesh& mesh, const Eigen::VectorXi& face_chart, int charts, const CrossField& field);

// Fields the cones may follow, the fewest singularities first (ties: in the order of
// `smoothing_lengths`): per smoothing length (mesh units, 0: the surface as it is), the smoothest
// cross field or the one aligned with the principal curvatures (core/texture/cross_field.h),
// whichever has fewer singularities; a field whose singular vertices repeat an earlier one's is
// dropped. Each singularity becomes a cone, and a cone concentrates distortion.
std::vector<CrossField> cone_fields(const TriMesh& mesh, const std::vector<double>& smoothing_lengths);

}  // namespace shellmaps
