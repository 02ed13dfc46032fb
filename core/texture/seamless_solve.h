#pragma once
// The seamless re-solve of a UV layout (spec §10; Bommes, Zimmer, Kobbelt 2009, mixed-integer
// quadrangulation): keep the charts and the seams' quarter turns, and find per-corner UVs and
// per-seam translations with u_b = i^k u_a + t at both ends of every seam edge
// (core/texture/seam_constraints.h) that stay closest to the reference layout in the Dirichlet
// sense, sum over faces of the 3D triangle's integral |grad u - R_f grad u_ref|^2 (cotangent
// stiffness; one sparse Cholesky solve over the free unknowns; R_f = I, then as rigid as
// possible: each face's best rotation, Sorkine & Alexa 2007), with every translation a whole
// number of tiles: the free translations are rounded greedily, the ones nearest an integer first,
// a share of them per re-solve (Bommes 2009 rounds one at a time), then all held. Exact where the
// elimination pivots are +-1 (the usual case): every seam transition is then a tiling symmetry
// up to round-off. Flipped UV triangles are counted exactly and met by local stiffening, then by
// the foldover-free untangling with the translations held (core/texture/seamless_untangle.h).
#include "core/base/eigen_types.h"
#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"
#include "core/texture/seam_constraints.h"
#include "core/texture/seamless_untangle.h"

namespace shellmaps {

struct SeamlessSolveOptions {
  // Share of the translations still free rounded before each re-solve (0: one at a time).
  double rounding_batch = 0.125;
  // Then as-rigid-as-possible rounds: each face's reference turned to fit, re-solved.
  int arap_rounds = 6;
  // Then, while UV triangles are flipped: re-solves with the faces around them weighed
  // stiffening_factor times more (Bommes 2009's local stiffening), at most this many.
  int stiffening_rounds = 20;
  double stiffening_factor = 3;
  // Then, where UV triangles are still flipped: the foldover-free untangling over the free UVs
  // with every translation held (core/texture/seamless_untangle.h).
  bool untangle = true;
  SeamlessUntangleOptions untangling;
};

struct SeamlessSolve {
  Status status;
  MatrixX6d uv;            // per-corner UVs, in tile units
  Eigen::VectorXd values;  // the free unknowns of the seam constraints that give uv
  int translations = 0;    // free translations rounded to whole tiles
  int solves = 0;          // sparse solves (one per rounding step, and the first)
  int cones = 0;           // interior base vertices whose seam turns do not close
  int seam_curves = 0;
  int arap_rounds = 0;        // re-solves with the references turned (as rigid as possible)
  int stiffening_rounds = 0;  // re-solves with stiffened faces
  int flipped_faces = 0;   // faces whose UV triangle is not positively oriented (exact orientation)
  int flipped_before_untangling = 0;  // flipped_faces before the untangling (0: it did not run)
  int untangling_rounds = 0, untangling_steps = 0;  // its eps rounds and Newton steps
  double rounding_max = 0; // the largest distance to an integer a translation was rounded by, in tiles
};

// `reference` (m x 6) is the layout to stay near, in tile units (a tile is 1 x 1), oriented
// positively, with its seams near quarter turns (as core/texture/seamless_atlas.h's rigid
// alignment leaves them). `turns` (optional) gives the seams' quarter turns and the cuts
// (core/texture/seam_constraints.h). Fails (NumericalFailure) when the sparse solve does.
SeamlessSolve seamless_solve(const TriMesh& mesh, const MatrixX6d& reference, const SeamlessSolveOptions& options = {},
                             const SeamTurns* turns = nullptr);

// The same with the seam constraints given (`s`: seam_constraints(mesh, reference, turns)), for a
// caller that keeps them, e.g. to untangle the result afterwards.
SeamlessSolve seamless_solve(const TriMesh& mesh, const SeamConstraints& s, const MatrixX6d& reference,
                             const SeamlessSolveOptions& options = {});

// Untangles a re-solve that flips UV triangles (its `values`, translations held; the constraints
// `s` those of the re-solve, seam_constraints(mesh, reference, turns)): uv, values and
// flipped_faces are replaced when that leaves fewer flipped; the untangling's counts are set.
void untangle_seamless_solve(const TriMesh& mesh, const SeamConstraints& s, const SeamlessUntangleOptions& options,
                             SeamlessSolve& r);

// Whether face f of per-corner UVs (m x 6) is not positively oriented, decided exactly; how many are.
bool uv_face_flipped(const MatrixX6d& uv, Eigen::Index f);
int flipped_uv_faces(const MatrixX6d& uv);

}  // namespace shellmaps
