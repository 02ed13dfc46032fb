#pragma once
// UV charts from per-corner texture coordinates (spec §1): two faces are in one chart
// when they share an edge whose two corners have the same (u, v) on both faces.
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace shellmaps {

struct UVCharts {
  int count = 0;
  Eigen::VectorXi face_chart;      // per face: its chart (0..count-1); empty without UVs
  std::vector<int> chart_sign;     // per chart: +1, or -1 when its UV area sum is negative (mirrored)
  int seam_edges = 0;              // mesh edges whose two sides disagree in UV
};

UVCharts compute_uv_charts(const TriMesh& mesh);

// Signed UV area of face f (positive when its UVs turn the same way as its corners).
double signed_uv_area(const TriMesh& mesh, int f);

}  // namespace shellmaps
