#pragma once
// Geometric textures the project makes itself (spec §8): tile meshes in the unit box
// [0,1]^3 of texture space (x, y the tile's (u, v), z its height w), ready for the shell
// map without any fitting, so that the demo and the figures map a tile in a fresh clone.
// Every tile is consistently oriented with outward normals; `weave` is periodic in u and v
// (its strands leave the box at one side where they enter it at the other, so copies join).
#include <string>
#include <vector>

#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

// 2 x 2 closed cones, base circles of radius 0.22 at w = 0 around the quarter centres,
// apexes at w = 1; `segments` sides each.
TriMesh make_spikes_tile(int segments = 24);

// A closed torus lying on the tile around its centre (axis along w), major radius 0.31 and
// minor 0.16, touching no side of the box: a ring.
TriMesh make_rings_tile(int nu = 48, int nv = 16);

// Four closed flattened ellipsoids (semi-axes 0.26, 0.2, 0.12), tilted by 30 degrees about
// v, one over each quarter of the tile: overlapping-looking scales.
TriMesh make_scales_tile(int subdivisions = 2);

// Four open tubes about 0.09 thick: two along u (at v = 0.25, 0.75) and two along v (at
// u = 0.25, 0.75), each waving in w by 0.5 +- 0.2 sin(2 pi t) so that at every crossing one
// passes over the other (0.4 apart between centre lines at a crossing; the tubes keep at
// least 0.1 clear of each other).
TriMesh make_weave_tile(int along = 48, int around = 12);

// Tiles by name (tile-spikes, tile-rings, tile-scales, tile-weave); an unknown name returns
// an empty mesh and sets *status to InvalidArgument.
std::vector<std::string> tile_meshes();
TriMesh make_tile_mesh(const std::string& name, Status* status = nullptr);

}  // namespace shellmaps
