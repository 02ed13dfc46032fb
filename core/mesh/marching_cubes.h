#pragma once
// Polygonizing an implicit surface f(x) = 0 over a regular grid. Each grid cube is split
// into the 6 tetrahedra around its main diagonal (Freudenthal/Kuhn split, the same in
// every cube so neighbours agree) and each tetrahedron is polygonized on its own
// ("marching tetrahedra"): no ambiguous cases, and the result is a closed, manifold,
// consistently oriented surface whenever f > 0 on the whole grid boundary.
// Spec §1 (objects: the base surface S, here generated).
#include <functional>

#include "core/mesh/tri_mesh.h"

namespace shellmaps {

using ScalarField = std::function<double(const Eigen::Vector3d&)>;

// Samples f at the corners of a grid over the box [lo, hi] with `resolution` cells
// along its longest side (cubic cells; at least 1) and returns the triangles of f = 0.
// Inside is f < 0; faces are oriented so their right-hand normal points to f > 0
// (outward). Grid values that are exactly 0 count as outside; crossing points are kept
// at least 1e-3 of an edge away from its ends, so no face is degenerate. Vertices on
// the same grid edge are shared. Returns an empty mesh when resolution < 1 or lo >= hi.
TriMesh marching_cubes(const ScalarField& f, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int resolution);

}  // namespace shellmaps
