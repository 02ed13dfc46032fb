#pragma once
// The smoothest cross field (4-RoSy) of a triangle mesh, one per face (Knöppel, Crane, Pinkall,
// Schröder 2013, "Globally optimal direction fields"; used by spec §10's seamless atlas to place
// the cones). A cross is stored as u_f = exp(4 i theta_f), theta_f the angle of one of its four
// directions in face f's frame (x along the edge F(f,0) -> F(f,1), y = n x x). Across an interior
// edge the discrete Levi-Civita transport turns an angle by rho_fg = ang_g(e) - ang_f(e), e the
// shared edge; the field is the smallest eigenvector of sum_e w_e |u_g - exp(4 i rho_fg) u_f|^2
// against the face areas (w_e = |e| / distance of the two centroids), found by a few inverse power
// iterations on one sparse Cholesky factorization. Its singularities sit at interior vertices:
// index(v) = (K_v + sum of the field's turns relative to the transport across the edges around
// v) / 2 pi, K_v the angle defect; a multiple of 1/4 (Ray, Vallet, Li, Lévy 2008).
#include <vector>

#include "core/base/eigen_types.h"
#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

struct CrossFieldOptions {
  int max_iterations = 30;       // inverse power iterations at most
  double tolerance = 1e-10;      // stop when the Rayleigh quotient changes by less (relative)
  // Instead of the smoothest field, the smoothest one aligned with the principal curvature
  // directions where they are strong (Knöppel 2013 section 5.2, lambda = 0: A u = M q, q the
  // principal cross weighted by |k1 - k2|): one solve.
  bool align_to_curvature = false;
  // > 0: the field is taken on the surface smoothed at this length (units of the mesh;
  // conformalized mean curvature flow, Kazhdan et al. 2012, in smoothing_steps implicit steps)
  // and carried back to each face by the rotation between its two shapes, so that details
  // smaller than this place no singularities.
  double smoothing_length = 0;
  int smoothing_steps = 4;
};

struct CrossField {
  Status status;
  MatrixX3d direction;             // per face: a unit tangent vector, one of the cross' four
  Eigen::VectorXd angle;           // per face: its angle theta_f in the face's frame (radians)
  Eigen::VectorXi index;           // per vertex: the singularity index in quarter turns (0: regular;
                                   // boundary and unused vertices 0)
  std::vector<int> singularities;  // the vertices of nonzero index, ascending
  int index_sum = 0;               // sum of the indices in quarter turns (4 chi on a closed mesh)
  double smoothness = 0;           // the eigenvalue: energy over area of the unit-modulus field
  int iterations = 0;
};

// The smoothest cross field of an oriented, edge-manifold mesh (open or closed; edges with more
// than two faces do not couple their faces). Degenerate faces get an arbitrary frame and no
// coupling. Fails (NumericalFailure) when the factorization does.
CrossField smoothest_cross_field(const TriMesh& mesh, const CrossFieldOptions& options = {});

// The transport angle rho_fg across the edge {a, b} shared by faces f and g (radians, in
// (-pi, pi]): a direction at angle t in f's frame lies at t + rho_fg in g's frame.
double cross_field_transport(const TriMesh& mesh, int f, int g, int a, int b);

// A cross field's turn relative to the transport from face f to face g across their edge {a, b},
// reduced to (-pi/4, pi/4] (angles as CrossField::angle).
double cross_field_turn(const TriMesh& mesh, const Eigen::VectorXd& angle, int f, int g, int a, int b);

}  // namespace shellmaps
