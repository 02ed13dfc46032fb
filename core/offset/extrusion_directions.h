#pragma once
// A valid start for the barrier shell (spec §10, valid extrusion directions): per base vertex an extrusion direction d_i
// with d_i . n_t > 0 for every incident face t, chosen to maximize the smallest of those dot
// products, and the largest uniform thickness fraction s at which the k-layer shell
// x_(l,i) = v_i + (l / k) s h_i d_i has only positive tets (spec §2 split, exact orient3d).
#include <vector>

#include "core/base/eigen_types.h"
#include "core/shell/shell.h"
#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

struct ExtrusionDirections {
  Status status;                      // InvalidMesh naming the first vertex without a direction, its
                                      // two most opposite faces and their angle (a fold)
  MatrixX3d d;                        // n x 3 unit directions (the angle-weighted normal where none exists)
  Eigen::VectorXd min_dot;            // per vertex: min_t d . n_t (> 0 where a direction exists)
  std::vector<int> infeasible;        // vertices with no d such that d . n_t > 0 for all incident t
};

// Per vertex the unit d maximizing min_t d . n_t over its incident faces (unit normals n_t).
// Solved exactly as the QP min |x|^2 s.t. n_t . x >= 1 (d = x / |x|, min dot = 1 / |x|) by
// enumerating active sets of 1-3 faces, and where none of those is feasible in floating point
// (nearly parallel normals) as the min-norm point of their hull (core/geometry/min_norm_point.h).
// Assumes validate_for_shell passed. Vertices where no such d exists are listed (status
// InvalidMesh names the first); isolated vertices get d = 0.
ExtrusionDirections extrusion_directions(const TriMesh& mesh);

// Signed 6x volume coefficients of det(A + a B) = c[0] + c[1] a + c[2] a^2 + c[3] a^3 for 3x3
// matrices given by columns (a0, a1, a2), (b0, b1, b2).
void det_cubic(const Eigen::Vector3d a[3], const Eigen::Vector3d b[3], double c[4]);

// Smallest root a > 0 of c[0] + c[1] a + c[2] a^2 + c[3] a^3 assuming c[0] > 0, or +inf when the
// cubic stays positive on (0, inf). Exact up to floating-point rounding of the closed forms
// (refined by a few bisection steps on a sign change).
double smallest_positive_cubic_root(const double c[4]);

// The shell (core/shell/shell.h; texture corners left empty) whose layer l is v_i + (l / k) s_i h_i d_i.
Shell extruded_shell(const TriMesh& mesh, const MatrixX3d& d, const Eigen::VectorXd& h, int layers,
                     const Eigen::VectorXd& s);

// True when every tet of `shell` is positively oriented by exact orient3d (spec §5). Here and
// below, the tets of pinned prism corners (a zero vertical edge, spec §10: a vertex with
// h_i = 0) are left out, as the validity check leaves them out.
bool all_tets_positive(const Shell& shell);

// The tets of `shell` that exact orient3d does not find positive, ascending.
std::vector<int> nonpositive_tets(const Shell& shell);

// The thickest per-vertex extrusion found by lowering from s_i = min(1, vertex_root_i)
// (UniformThickness::vertex_root): neighbouring thicknesses are first limited to a ratio of
// `max_ratio` along edges, then the vertices of every tet that exact orient3d does not find
// positive are lowered by `lower_factor` until none is left (at most 200 rounds; fewer than
// that leave s = 0 at the offending vertices, which callers must treat as a failure).
// Returns s (n values in [0, 1]).
Eigen::VectorXd thickest_extrusion(const TriMesh& mesh, const MatrixX3d& d, const Eigen::VectorXd& h, int layers,
                                   const Eigen::VectorXd& vertex_root, double max_ratio = 2.0,
                                   double lower_factor = 0.8);

struct UniformThickness {
  double fraction = 0;   // largest s in (0, 1] found with every tet positive (exactly)
  double root_bound = 0; // min over tets of the first positive root of det in s (floating point; may exceed 1)
  Eigen::VectorXd vertex_root;  // per base vertex: min of that root over the tets it is a corner of
};

// The largest uniform thickness fraction s <= 1 at which the extrusion by s h_i d_i has only
// positive tets: the per-tet cubic det(s) gives the first root (root_bound); s starts at
// min(1, root_bound) and is lowered by bisection until exact orient3d certifies every tet.
// Assumes d . n_t > 0 on every incident face. fraction = 0 when none was certified.
UniformThickness max_uniform_thickness(const TriMesh& mesh, const MatrixX3d& d, const Eigen::VectorXd& h,
                                       int layers);

}  // namespace shellmaps
