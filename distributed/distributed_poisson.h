#pragma once
// The Poisson offset (spec §3, reading "energy") of a mesh partitioned over MPI ranks, solved
// by PETSc: each rank assembles the detached tets of its own faces into the rows of the
// global system L_UU X_U = b_U - L_UB f_B (rows of vertices other ranks own are sent to them),
// and conjugate gradients with an algebraic multigrid preconditioner solves it for x, y, z.
// The consistent prism split (spec §2) follows the global ids, so the tets equal the serial ones.
#include <array>
#include <functional>
#include <memory>
#include <vector>

#include <mpi.h>

#include "core/base/eigen_types.h"
#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

enum class DistributedPreconditioner {
  GAMG,       // PETSc's smoothed-aggregation algebraic multigrid
  BoomerAMG,  // hypre's classical algebraic multigrid through PETSc
};

struct DistributedPoissonOptions {
  // CG stops when the unpreconditioned residual of each coordinate falls to
  // relative_tolerance times its right-hand side's norm.
  double relative_tolerance = 1e-12;
  int max_iterations = 2000;
  DistributedPreconditioner preconditioner = DistributedPreconditioner::GAMG;
  // CG's start: the mean of the detached copies of each shell vertex (spec §3.1; exact on a
  // planar patch), or, when false, the base positions (every layer on the base surface).
  bool start_from_detached_mean = true;
  // Successive solves of one DistributedPoissonSolver (spec §5's rounds: the heights change, the
  // mesh does not): the multigrid of the last set-up is kept for the changed matrix while CG
  // needs at most reuse_growth times the iterations it needed right after that set-up; past
  // that a new CG and multigrid are set up for the next solve. 0: new ones for every solve.
  double reuse_growth = 1.5;
  // Asked on every rank once per CG iteration (with one reduction): true on any rank ends the
  // solve on every rank (status Aborted).
  std::function<bool()> aborted;
};

// Lowered vertices held near a fraction of their full-height displacement (the prevention loop's
// PreventionOptions::hold, core/generation/intersection_prevention.cpp): every unknown (l, v) of
// a piece vertex with phi_v < 1 gets the spring weight L_cc in its diagonal and weight L_cc
// (V_v + phi_v (full_(l-1) n + v - V_v)) in its right-hand side, L_cc its assembled diagonal.
struct PoissonHolds {
  double weight = 0;    // 0: none
  Eigen::VectorXd phi;  // per piece vertex
  MatrixX3d full;       // k n x 3, row (l - 1) n + v: the layer points of the full-height solve
};

struct DistributedPoissonResult {
  Status status;
  MatrixX3d layer_points;  // k n x 3 for this piece's n vertices: row (l - 1) n + i is (l, i)
  std::array<int, 3> iterations{};  // CG iterations for x, y, z
  double seconds_number = 0, seconds_assemble = 0, seconds_setup = 0, seconds_solve = 0;
  long long unknowns = 0;        // k times the distinct vertices over all ranks
  long long owned_unknowns = 0;  // rows of the system this rank holds
  // Vector entries this rank receives from other ranks per matrix-vector product (the
  // ghost columns of its rows; 8 bytes each), and that figure summed over the ranks.
  long long ghost_values = 0, ghost_values_all_ranks = 0;
  bool multigrid_reused = false;  // the preconditioner of an earlier solve served this one
};

// Layer points of the k-layer Poisson offset of this rank's piece. Collective over comm.
// piece: this rank's faces (each face of the whole mesh on exactly one rank; a rank may hold
// none) and the vertices they use; global_ids: per piece vertex, its id in the whole mesh
// (positions and h must agree on every rank that holds the vertex); h: absolute heights
// (> 0, per piece vertex). Fails on every rank when any rank's input is bad (InvalidArgument
// naming the vertex, InvalidMesh naming the local face of a degenerate detached tet) or the
// solve does not converge (NumericalFailure, with the iteration count).
DistributedPoissonResult distributed_poisson_offset(MPI_Comm comm, const TriMesh& piece,
                                                    const std::vector<long long>& global_ids,
                                                    const Eigen::VectorXd& h, int layers,
                                                    const DistributedPoissonOptions& options = {});

// Solves of one piece in sequence with changing heights (the prevention loop's rounds): keeps the
// vertex numbering, the matrix and its pattern, CG and its multigrid between the solves (PETSc's
// KSPSetReusePreconditioner, under options.reuse_growth). Each solve returns what
// distributed_poisson_offset returns for its heights; piece, global ids and layers must stay
// those of the first solve (else everything is set up again).
class DistributedPoissonSolver {
 public:
  DistributedPoissonSolver();
  ~DistributedPoissonSolver();
  DistributedPoissonSolver(const DistributedPoissonSolver&) = delete;
  DistributedPoissonSolver& operator=(const DistributedPoissonSolver&) = delete;
  // Collective over comm; as distributed_poisson_offset, with the lowered vertices held (holds:
  // the same on every rank for a shared vertex; null or weight 0: none).
  DistributedPoissonResult solve(MPI_Comm comm, const TriMesh& piece, const std::vector<long long>& global_ids,
                                 const Eigen::VectorXd& h, int layers, const DistributedPoissonOptions& options = {},
                                 const PoissonHolds* holds = nullptr);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace shellmaps
