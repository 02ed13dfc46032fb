#pragma once
// Mapping a triangulated geometric texture whole across chart seams (spec §8, §10). The plain
// forward map (core/mapping/shell_map.h) sends each point through the texture tet it lies in, so a
// triangle whose corners fall in different charts, or partly between charts, is torn apart on
// the surface. Here each such triangle gets a reference chart (the one most of its located
// corners lie in); every other corner is carried from that chart by the transition of the
// chart's seam edge nearest to it (core/mapping/seam_transitions.h), up to max_hops seams (never
// straight back over the seam it just crossed: around a chart corner where several charts meet
// it goes on chart by chart), and located in the chart across. A triangle with no corner in any
// chart (in a gap between charts) that is joined through shared points to such a triangle takes
// its chart (a copy straddling a seam continues whole), and is kept only when all its corners
// land across. A triangle is whole only if its corners also land on base faces near each other
// (a few face rings): deep in a gap, the reference chart's nearest seams can lead its corners to
// different charts far apart on the surface, and such a triangle is left torn (far_apart), not
// drawn as a slab across the mesh. The carried corners become new points, so a tile vertex
// shared by triangles on both sides of a seam has one image per side and the geometry continues
// across the seam.
#include "core/base/eigen_types.h"
#include "core/base/progress.h"
#include "core/mapping/seam_transitions.h"
#include "core/mapping/shell_map.h"

namespace shellmaps {

struct SeamMappedTriangles {
  Status status;
  MatrixX3d points;       // shell-space images: the input points' first, then the added copies
  MatrixX3i F;            // the triangles, corners re-pointed at copies where they crossed a seam
  Eigen::VectorXi source; // per output point: the input point it is an image of
  Eigen::VectorXi tet;    // per output point: the tet it was located in, -1 outside
  Eigen::VectorXi torn;   // per triangle: 1 where a corner is still unmapped, or corners were
                          // left in different charts (a torn triangle), else 0
  long long torn_before = 0;    // triangles the plain map tears (corner outside, or charts differ)
  long long torn_after = 0;     // triangles with some corner mapped and some left torn after seams
  long long outside_triangles = 0;  // triangles between charts that no seam carries onto the surface
                                    // (copies wholly between charts)
  long long far_apart = 0;      // of those (torn_after, outside_triangles): triangles the seams
                                // would carry whole but whose corners land on base faces far apart
                                // on the surface (seam_mapping.cpp, kMaxRingsApart)
  long long crossed = 0;        // triangles made whole through seam transitions (gap ones too)
  bool aborted = false;
};

// P: texture-space points (rows), F: triangles over them, plain: map.to_shell(P). Fails on a
// triangle index out of range or a mismatch between plain and P.
SeamMappedTriangles map_across_seams(const ShellMap& map, const SeamTransitions& seams, const MatrixX3d& P,
                                     const MatrixX3i& F, const MappedPoints& plain, int max_hops = 8,
                                     const Progress& progress = {}, int threads = 0);

}  // namespace shellmaps
