#pragma once
// The triangles at each point (compressed rows): for ids 0 .. num_points - 1 of rows of a
// triangle list, the rows holding that id, ascending. One helper for the per-vertex loops over
// incident faces (extrusion directions, certified stars).
#include <vector>

#include "core/base/eigen_types.h"

namespace shellmaps {

struct PointIncidence {
  std::vector<int> start;  // num_points + 1 offsets into rows
  std::vector<int> rows;   // point p holds rows[start[p] .. start[p + 1]), ascending
  int count(int p) const { return start[p + 1] - start[p]; }
  const int* begin(int p) const { return rows.data() + start[p]; }
};

// Ids outside [0, num_points) are left out (e.g. base ids among offset triangles).
PointIncidence triangles_at_points(const MatrixX3i& triangles, int num_points);

}  // namespace shellmaps
