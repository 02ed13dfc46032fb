#pragma once
// Seam transitions (spec §10): two charts A, B sharing a seam edge (u_A0 -> u_A1 in A,
// u_B0 -> u_B1 in B) are related near it by the 2D similarity T_AB with T_AB(u_A0) = u_B0,
// T_AB(u_A1) = u_B1, orientation kept (a chart mirrored against the other is first reflected).
// A texture point just outside chart A, nearest to one of A's seam edges, is carried by that
// edge's T_AB into B, so the map continues across the seam. A chart meeting itself along a
// seam (a cut cylinder or torus) has seam edges with B = A. A point nearest to a chart corner
// (where the chart's boundary turns at a vertex shared with two or more other charts) is
// carried around that vertex chart by chart: across the corner's seam edge it lies angularly
// nearest to, then on across the next chart's other edge there, never straight back.
#include <array>
#include <complex>
#include <vector>

#include "core/base/eigen_types.h"
#include "core/shell/shell.h"

namespace shellmaps {

// One boundary edge of a chart, in that chart's (u, v).
struct SeamEdge {
  Eigen::Vector2d a, b;  // the edge's two corners in this chart
  int va = -1, vb = -1;  // the base vertices at a and b
  int to_chart = -1;     // the chart across the edge; -1 on the mesh's own boundary
  int twin = -1;         // the same base edge seen from to_chart (an index into its edges)
  // T(z) = offset + factor * (mirror ? conj(z) : z) with z = u + i v.
  std::complex<double> factor{1.0, 0.0}, offset{0.0, 0.0};
  bool mirror = false;
  Eigen::Vector2d apply(const Eigen::Vector2d& p) const;
};

struct SeamTransitions {
  Eigen::VectorXi chart_of_tet;              // per shell tet: the chart of its base face
  Eigen::VectorXi face_of_tet;               // per shell tet: its base face (core/shell/face_of_tet.h)
  std::vector<std::array<int, 3>> face_vertices;  // per base face: its base vertices
  std::vector<std::vector<SeamEdge>> edges;  // per chart: its boundary edges
  int charts() const { return static_cast<int>(edges.size()); }
  // The boundary edge of `chart` nearest to p (an index into edges[chart]), `except` left out
  // (the twin of the edge a point just came across). Ties go to a seam edge over a boundary
  // edge, and at a shared corner to the edge whose direction from the corner is nearest in
  // angle to p. -1 when the chart has no other edge.
  int nearest_edge(int chart, const Eigen::Vector2d& p, int except = -1) const;
};

// The charts of the shell's texture space (core/texture/texture_charts.h) and their seam edges with
// transitions. Empty (no charts) when the shell has no texture corners. A base edge shared by
// more than two faces is treated as mesh boundary.
SeamTransitions seam_transitions(const Shell& shell);

}  // namespace shellmaps
