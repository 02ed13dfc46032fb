#pragma once
// The share of the surface a geometric texture covers (spec §8): the area of the base faces
// whose prisms receive mapped geometry, over the whole base area. A base face counts when some
// mapped point lies in one of its prism's tets (any layer); with the tile's edges subdivided
// to the local tet size (core/mesh/long_edge_subdivision.h) that is where the geometry lands.
#include "core/base/eigen_types.h"
#include "core/shell/shell.h"

namespace shellmaps {

// tet: per mapped point, the shell tet it was located in (-1 outside), as MappedPoints::tet.
// Returns a value in [0, 1]; 0 for a shell that does not give its base (base_faces = 0), a zero
// base area or no mapped point.
double covered_share(const Shell& shell, const Eigen::VectorXi& tet);

}  // namespace shellmaps
