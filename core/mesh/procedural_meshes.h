#pragma once
// Meshes the project makes itself, for tests, benchmarks and the demo. All are
// consistently oriented with outward normals (positive signed volume when closed).
// Spec §1 (objects: base surfaces) and §9 (figures).
#include <string>
#include <vector>

#include "core/base/status.h"

#include "core/mesh/tri_mesh.h"

namespace shellmaps {

// Icosahedron, `subdivisions` 1-to-4 midpoint splits, vertices projected to the sphere.
// 10*4^s + 2 vertices (s = 4: 2562).
TriMesh make_icosphere(int subdivisions, double radius = 1.0);

// Torus around the z axis: major radius R, minor radius r, nu x nv quads split in two.
TriMesh make_torus(double R, double r, int nu, int nv);

// A tube of radius r around the (2, 3) torus knot c(t) = ((2 + cos 3t) cos 2t,
// (2 + cos 3t) sin 2t, -sin 3t): `along` rings of `around` vertices in a parallel-transported
// frame (its twist spread evenly so the tube closes), each quad split in two. Closed, genus 1,
// outward; embedded for r below about 0.8 (points of the centre line more than an eighth of its
// parameter apart are at least 1.66 apart, and its radius of curvature is at least 1.43). Its
// atlas has many charts along a curved tube, which the seam tests want.
TriMesh make_torus_knot(double r, int along, int around);

// A flat nx x ny grid of squares over [0, sx] x [0, sy] in the plane z = 0 (normal +z),
// each square split in two, with per-corner UVs equal to (x / sx, y / sy).
TriMesh make_planar_patch(int nx, int ny, double sx = 1.0, double sy = 1.0);

// The icosphere of `subdivisions` levels (10*4^s + 2 vertices) with every vertex p on the
// unit sphere moved radially to radius * (1 + amplitude * sin(f x) sin(f y) sin(f z)),
// f = frequency: deep dents and bumps (amplitude 0.4: radii from about 0.6 to 1.4 of
// `radius`). Star-shaped, so closed, manifold and outward whenever 0 <= amplitude < 1.
TriMesh make_bumpy_sphere(int subdivisions = 4, double amplitude = 0.4, double frequency = 3.0, double radius = 1.0);

// A concave blob: the level set 0 of exp(-1) - sum_i exp(-|x - c_i|^2 / r_i^2) over four
// overlapping "metaballs" (a body of radius 1 at the origin and three lobes), with
// saddle-shaped concavities where the lobes meet. Polygonized by marching tetrahedra
// (core/mesh/marching_cubes.h) with `resolution` cells along the longest side: closed,
// manifold, genus 0, outward (positive signed volume). Size about 3.2 x 2.7 x 2.4.
TriMesh make_implicit_blob(int resolution = 24);

// An open, thin U-shaped channel along y, for self-intersection tests. Its cross-section
// in the xz-plane is two walls x = -gap/2 and x = +gap/2 from z = 0 up to z = depth,
// joined below by the half circle of radius gap/2 around (0, 0); it spans y in
// [0, length]. Faces are oriented so their normals point INTO the channel (towards the
// axis x = 0, z = 0 on the bottom, towards the other wall on the walls), so a normal
// offset of height h > gap/2 makes the two walls cross (and turns the bottom inside
// out). `arc` segments on the half circle, `wall` along each wall, `along` along y.
TriMesh make_u_channel(double gap = 0.1, double depth = 1.0, double length = 1.0, int arc = 8, int wall = 16,
                       int along = 16);

// The named meshes of `named_meshes()` with default sizes, for the CLI ("shellmap
// make-mesh NAME") and the demo: icosphere (1280 faces), torus (4096), bumpy-sphere
// (5120), blob (7652), plane (2048, with UVs), u-channel (1280, open). An unknown
// name returns an empty mesh and sets *status (when given) to InvalidArgument listing
// the known names; otherwise *status is Ok.
TriMesh make_named_mesh(const std::string& name, Status* status = nullptr);
std::vector<std::string> named_meshes();

}  // namespace shellmaps
