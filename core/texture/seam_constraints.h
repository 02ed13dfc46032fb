#pragma once
// The seam constraints of a seamless parametrization (spec §10; Bommes, Zimmer, Kobbelt 2009,
// mixed-integer quadrangulation, section 4) solved for once: every texture vertex (a base
// vertex's corners that agree in (u, v) across the edges of one chart) has a UV unknown, every
// seam edge e (face_a | face_b) a quarter turn k_e and a translation t_e, and both ends j of e
// obey  u_b(j) = i^k_e u_a(j) + t_e.  The turns are given (SeamTurns, as a cross field places
// them: core/texture/field_cones.h), or come from the input layout, one per seam curve
// (seam edges that share a pair of texture vertices), as the length-weighted mean mod 90
// degrees of its edges' turns. Gaussian elimination of these rows (a texture vertex first,
// else a translation of coefficient +-1) writes every corner's (u, v) as a sparse linear
// combination of the free unknowns: free UVs and free translations. A base vertex whose turns
// around it do not add up to a whole turn is a cone: the elimination writes its UV through
// translations only, so whole-tile translations pin it to a point of the (half-)lattice.
#include <cstdint>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "core/base/eigen_types.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

struct LinearTerm {
  int var;      // a free unknown
  double coef;  // its coefficient (integers, or halves and quarters at cones)
};

struct SeamConstraints {
  int unknowns = 0;                        // free unknowns
  std::vector<char> translation;           // per free unknown: 1 for a seam translation, 0 for a UV
  std::vector<double> reference;           // per free unknown: its value in the input layout
  std::vector<std::vector<LinearTerm>> corner;  // per (face f, corner j, axis c) at 6 f + 2 j + c: that UV
  int texture_vertices = 0, seam_edges = 0, seam_curves = 0;
  int cones = 0;                           // interior base vertices whose turns do not close
  int non_unit_pivots = 0;                 // translations eliminated with a pivot other than +-1
};

// Given seam turns: k per seam edge, and cuts (edges that are seams although both sides agree
// in UV: a chart cut open through a cone inside it).
struct SeamTurns {
  std::map<std::pair<int, int>, int> turn;  // (face a, face b) -> k, u_b = i^k u_a + t; (b, a) is -k
  std::set<std::uint64_t> cuts;             // edge_key of each cut edge
};

// The constraints of the per-corner UVs `uv` (m x 6, the layout of TriMesh::UV, in tile units)
// over the faces of `mesh`. Edges with one face or more than two are not seams. With `turns`,
// its cuts are seams too and its k are the seams' turns (a seam edge it does not list: the
// nearest quarter turn of its two copies).
SeamConstraints seam_constraints(const TriMesh& mesh, const MatrixX6d& uv, const SeamTurns* turns = nullptr);

// The (u, v) of every corner for values of the free unknowns.
MatrixX6d corner_uvs(const SeamConstraints& s, const Eigen::VectorXd& values);

}  // namespace shellmaps
