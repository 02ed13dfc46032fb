#pragma once
// Stars certified embedded (spec §5: exact predicates), so that the triangles of a star need no
// pair tests. The star of a point v is the set of triangles holding v. It is certified when
//  - its link is one closed cycle a_1 .. a_m (m >= 3; each triangle holds v once and two link
//    points, each link point lies in exactly two of the triangles),
//  - every triangle (v, a_i, a_i+1) projects along one direction d onto a triangle of one strict
//    orientation (orient3d(v, a_i, a_i+1, v + d), the double filter of
//    core/geometry/orient3d_filter.h certain and of one sign), and
//  - the projected sectors wind once around v (a ray from v, through no link point, lies in
//    exactly one sector; counted with the same exact signs).
// Then the projected sectors have angles below pi and disjoint interiors, and the projection is
// one-to-one on each triangle, so two triangles of the star meet only in v (and their common
// edge, if any): no improper intersection. Where a sign is uncertain the star is not certified
// (the pair tests decide, as before).
#include <vector>

#include "core/base/eigen_types.h"

namespace shellmaps {

// Per point id (num_points of them, rows of X): 1 when the star of that point among `triangles`
// (ids into X) is certified embedded as above, else 0 (no triangle holds it, or not certified).
// Runs on `threads` threads (<= 0: 2).
std::vector<char> embedded_stars(const MatrixX3d& X, const MatrixX3i& triangles, int num_points, int threads = 0);

}  // namespace shellmaps
