#pragma once
// Untangling a seamless layout with its integers held (spec §10): the seam translations stay
// the whole tiles they were rounded to (so every seam transition stays a tiling symmetry and
// every cone, whose UV is written through translations only, at its lattice point), and the free
// UV unknowns of the seam constraints (core/texture/seam_constraints.h) move to minimize
// sum over faces of area_f E(J_f), E the foldover-free density of Garanzha et al. 2021
// (core/texture/foldover_free_energy.h), J_f the map from the 3D triangle (laid flat, scaled to
// the layout's area) to its UVs, with eps decreased by their rule until no triangle is inverted,
// then with eps -> 0 (the barrier) until the energy settles. Each step is a projected Newton
// step (per-face Hessians made positive semidefinite; one sparse Cholesky pattern, refactorized)
// with a backtracking line search.
#include <Eigen/Core>

#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"
#include "core/texture/seam_constraints.h"

namespace shellmaps {

struct SeamlessUntangleOptions {
  int max_rounds = 30;     // eps rounds at most
  int newton_steps = 3;    // Newton steps per eps round at most
  int polish_steps = 40;   // Newton steps at most once untangled (eps -> 0)
  double theta = 0.5;       // the weight of the area term of the density (Garanzha et al.: 1/128)
  double tolerance = 1e-5;  // then stop when a step lowers the energy by less than this share
};

struct SeamlessUntangle {
  Status status;
  int rounds = 0;         // eps rounds run
  int newton_steps = 0;   // Newton steps taken (one factorization each)
  int flipped_faces = 0;  // faces whose UV triangle is not positively oriented after (exact orientation)
  double min_det = 0;     // the smallest Jacobian determinant after (floating point; reference scale)
};

// `values` (the free unknowns of s, translations already whole tiles) is moved in place; the
// translations among them are not changed. Fails (NumericalFailure) when a factorization does.
SeamlessUntangle seamless_untangle(const TriMesh& mesh, const SeamConstraints& s, Eigen::VectorXd& values,
                                   const SeamlessUntangleOptions& options = {});

}  // namespace shellmaps
