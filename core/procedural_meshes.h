#pragma once
// Meshes the project makes itself, for tests, benchmarks and the demo. All are
// consistently oriented with outward normals (positive signed volume when closed).
#include <string>

#include "core/tri_mesh.h"

namespace shellmaps {

// Icosahedron, `subdivisions` 1-to-4 midpoint splits, vertices projected to the sphere.
// 10*4^s + 2 vertices (s = 4: 2562).
TriMesh make_icosphere(int subdivisions, double radius = 1.0);

// Torus around the z axis: major radius R, minor radius r, nu x nv quads split in two.
TriMesh make_torus(double R, double r, int nu, int nv);

// A flat nx x ny grid of squares over [0, sx] x [0, sy] in the plane z = 0 (normal +z),
// each square split in two, with per-corner UVs equal to (x / sx, y / sy).
TriMesh make_planar_patch(int nx, int ny, double sx = 1.0, double sy = 1.0);

}  // namespace shellmaps
