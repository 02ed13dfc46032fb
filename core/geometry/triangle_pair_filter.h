#pragma once
// A sound floating-point reject in front of the exact triangle-pair test (spec §5): planes
// that certainly separate two triangles, decided by orient3d_filtered. It only ever answers
// "apart"; every pair it cannot settle goes to triangles_intersect_improperly
// (core/geometry/exact_predicates.h), so the findings are the exact ones.
#include <array>

#include <Eigen/Core>

namespace shellmaps {

// True only when triangles_intersect_improperly(pa, ia, pb, ib) is false, shown by
// floating-point signs that are certain: with no shared id, all corners of one triangle
// strictly on one side of the other's plane; with one shared id, each triangle's edge
// opposite it strictly on one side of the other's plane; with a shared edge, the two
// third corners not coplanar with it. False means "not settled here", not "intersecting".
bool triangles_certainly_apart(const std::array<Eigen::Vector3d, 3>& pa, const std::array<int, 3>& ia,
                               const std::array<Eigen::Vector3d, 3>& pb, const std::array<int, 3>& ib);

}  // namespace shellmaps
