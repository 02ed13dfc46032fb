#include "distributed/distributed_poisson.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include <petscksp.h>

#include "core/shell/detached_prisms.h"
#include "core/shell/prism_split.h"
#include "core/shell/tet_laplacian.h"
#include "core/mesh/vertex_normals.h"
#include "distributed/collective_status.h"
#include "distributed/petsc_session.h"
#include "distributed/vertex_numbering.h"

namespace shellmaps {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Status check_piece(const TriMesh& piece, const std::vector<long long>& gid, const Eigen::VectorXd& h, int layers,
                   int rank) {
  const std::string on = " on rank " + std::to_string(rank);
  if (layers < 1) return Status::Error(StatusCode::InvalidArgument, "layers must be >= 1 (got " + std::to_string(layers) + ")");
  if (static_cast<int>(gid.size()) != piece.num_vertices() || h.size() != piece.num_vertices())
    return Status::Error(StatusCode::InvalidArgument, "global ids and heights must have one value per vertex" + on);
  for (int v = 0; v < piece.num_vertices(); ++v)
    if (!std::isfinite(h[v]) || !(h[v] > 0))
      return Status::Error(StatusCode::InvalidArgument,
                           "height " + std::to_string(h[v]) + " at vertex " + std::to_string(v) + on + ", must be > 0")
          .at_vertex(v);
  std::vector<char> used(static_cast<size_t>(piece.num_vertices()), 0);
  for (int f = 0; f < piece.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) {
      if (piece.F(f, c) < 0 || piece.F(f, c) >= piece.num_vertices())
        return Status::Error(StatusCode::InvalidMesh, "face " + std::to_string(f) + on + " uses a vertex out of range")
            .at_face(f);
      used[piece.F(f, c)] = 1;
    }
  for (int v = 0; v < piece.num_vertices(); ++v)
    if (!used[v])
      return Status::Error(StatusCode::InvalidMesh, "vertex " + std::to_string(v) + on + " is used by no face").at_vertex(v);
  return Status::Success();
}

// Every detached tet of this rank's faces (spec §3.1-§3.2, split by global ids, spec §2):
// its 4 solve rows (-1 for base corners, which MatSetValues ignores), its element matrix
// |T| grad phi_a . grad phi_c and its right-hand side |T| grad phi_a - sum_base L_ac f_c (spec §3.4).
template <class Sink>
int for_each_detached_tet(const TriMesh& piece, const std::vector<long long>& gid, const VertexNumbering& num,
                          const MatrixX3d& normals, const Eigen::VectorXd& h, int k, Sink&& sink) {
  for (int f = 0; f < piece.num_faces(); ++f) {
    const int corner[3] = {piece.F(f, 0), piece.F(f, 1), piece.F(f, 2)};
    const auto tets = split_prism(static_cast<int>(gid[corner[0]]), static_cast<int>(gid[corner[1]]),
                                  static_cast<int>(gid[corner[2]]));
    auto local_of = [&](int g) { return gid[corner[0]] == g ? corner[0] : gid[corner[1]] == g ? corner[1] : corner[2]; };
    const Eigen::Vector3d nt = normals.row(f).transpose();
    for (int pl = 0; pl < k; ++pl)
      for (const PrismTet& tet : tets) {
        Eigen::Vector3d p[4], g[4];
        PetscInt rows[4];
        int vert[4], lay[4];
        for (int a = 0; a < 4; ++a) {
          vert[a] = local_of(tet[a].vertex);
          lay[a] = pl + tet[a].up;
          p[a] = detached_point(piece, nt, h, k, lay[a], vert[a]);  // spec §3.1
          rows[a] = lay[a] == 0 ? -1 : static_cast<PetscInt>(k) * num.index[vert[a]] + (lay[a] - 1);
        }
        double vol = 0;
        if (!tet_basis_gradients(p, g, vol)) return f;
        PetscScalar Ke[16], rhs[3][4];
        for (int a = 0; a < 4; ++a) {
          Eigen::Vector3d r = vol * g[a];  // spec §3.3: b_i = sum_T |T| grad phi_i^T
          for (int c = 0; c < 4; ++c) {
            Ke[4 * a + c] = vol * g[a].dot(g[c]);  // spec §3.3: L_ij
            if (lay[c] == 0) r -= Ke[4 * a + c] * piece.V.row(vert[c]).transpose();  // spec §3.4: L_UB f_B
          }
          for (int d = 0; d < 3; ++d) rhs[d][a] = r[d];
        }
        sink(rows, Ke, rhs);
      }
  }
  return -1;
}

// Abort inside CG: PETSc's default convergence test, then the abort flags of every rank reduced
// (PETSc calls the test once per iteration on every rank, like a monitor, and can stop cleanly).
struct AbortCheck {
  void* default_test = nullptr;
  MPI_Comm comm = MPI_COMM_SELF;
  const std::function<bool()>* aborted = nullptr;
  bool hit = false;
};

PetscErrorCode converged_or_aborted(KSP ksp, PetscInt it, PetscReal rnorm, KSPConvergedReason* reason, void* ctx) {
  auto* a = static_cast<AbortCheck*>(ctx);
  PetscErrorCode e = KSPConvergedDefault(ksp, it, rnorm, reason, a->default_test);
  if (e || *reason != KSP_CONVERGED_ITERATING) return e;
  int mine = a->aborted && *a->aborted && (*a->aborted)() ? 1 : 0, any = 0;
  MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, a->comm);
  if (any) {
    a->hit = true;
    *reason = KSP_DIVERGED_BREAKDOWN;  // ends KSPSolve; reported as Aborted
  }
  return 0;
}

}  // namespace

// What the solves of one piece keep: the numbering, the matrix (its pattern fixed by the
// first solve), the vectors, CG with its multigrid, and the scatter of the piece's rows.
struct DistributedPoissonSolver::State {
  int n = -1, faces = -1, k = -1;
  VertexNumbering num;
  Mat A = nullptr;
  Vec b[3] = {nullptr, nullptr, nullptr}, x[3] = {nullptr, nullptr, nullptr};
  Vec count = nullptr, local = nullptr;
  KSP ksp = nullptr;
  IS is = nullptr;
  VecScatter scatter = nullptr;
  AbortCheck abort_check;
  long long ghost_values = 0, ghost_values_all_ranks = 0;
  int fresh_iterations = 0;  // CG iterations (most of x, y, z) right after the last set-up
  bool set_up_next = true;   // the next solve sets the multigrid up again
  ~State() {
    if (A) MatDestroy(&A);
    for (int d = 0; d < 3; ++d) {
      if (b[d]) VecDestroy(&b[d]);
      if (x[d]) VecDestroy(&x[d]);
    }
    if (count) VecDestroy(&count);
    if (local) VecDestroy(&local);
    if (ksp) KSPDestroy(&ksp);
    if (abort_check.default_test) KSPConvergedDefaultDestroy(abort_check.default_test);
    if (is) ISDestroy(&is);
    if (scatter) VecScatterDestroy(&scatter);
  }
};

DistributedPoissonSolver::DistributedPoissonSolver() = default;
DistributedPoissonSolver::~DistributedPoissonSolver() = default;

namespace {

// The holds of PoissonHolds on the assembled A and b: spring = weight diag(A) on the held rows
// (a mask vector: shared vertices set the same values from every rank), added to A's diagonal
// and, times the targets, to b.
PetscErrorCode add_holds(Mat A, Vec b[3], const PoissonHolds& holds, const TriMesh& piece, const VertexNumbering& num,
                         int k) {
  Vec spring = nullptr, target[3] = {nullptr, nullptr, nullptr};
  PetscErrorCode e = VecDuplicate(b[0], &spring);
  for (int d = 0; d < 3 && !e; ++d) e = VecDuplicate(b[0], &target[d]);
  if (!e) e = VecSet(spring, 0.0);
  const int n = piece.num_vertices();
  for (int v = 0; v < n && !e; ++v) {
    if (!(holds.phi[v] < 1)) continue;
    for (int l = 1; l <= k && !e; ++l) {
      const PetscInt row = static_cast<PetscInt>(k) * num.index[v] + (l - 1);
      const Eigen::RowVector3d t =
          piece.V.row(v) + holds.phi[v] * (holds.full.row(static_cast<Eigen::Index>(l - 1) * n + v) - piece.V.row(v));
      e = VecSetValue(spring, row, holds.weight, INSERT_VALUES);
      for (int d = 0; d < 3 && !e; ++d) e = VecSetValue(target[d], row, t[d], INSERT_VALUES);
    }
  }
  for (Vec x : {spring, target[0], target[1], target[2]}) {
    if (!e) e = VecAssemblyBegin(x);
    if (!e) e = VecAssemblyEnd(x);
  }
  Vec diagonal = nullptr;
  if (!e) e = VecDuplicate(b[0], &diagonal);
  if (!e) e = MatGetDiagonal(A, diagonal);
  if (!e) e = VecPointwiseMult(spring, spring, diagonal);  // weight L_cc on held rows, 0 elsewhere
  if (!e) e = MatDiagonalSet(A, spring, ADD_VALUES);
  for (int d = 0; d < 3 && !e; ++d) {
    e = VecPointwiseMult(target[d], target[d], spring);
    if (!e) e = VecAXPY(b[d], 1.0, target[d]);
  }
  VecDestroy(&diagonal);
  VecDestroy(&spring);
  for (Vec& x : target) VecDestroy(&x);
  return e;
}

}  // namespace

DistributedPoissonResult distributed_poisson_offset(MPI_Comm comm, const TriMesh& piece,
                                                    const std::vector<long long>& gid, const Eigen::VectorXd& h,
                                                    int layers, const DistributedPoissonOptions& options) {
  DistributedPoissonSolver solver;
  return solver.solve(comm, piece, gid, h, layers, options);
}

DistributedPoissonResult DistributedPoissonSolver::solve(MPI_Comm comm, const TriMesh& piece,
                                                         const std::vector<long long>& gid, const Eigen::VectorXd& h,
                                                         int layers, const DistributedPoissonOptions& options,
                                                         const PoissonHolds* holds) {
  DistributedPoissonResult res;
  res.status = ensure_petsc();
  if (!res.status.ok()) return res;
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  res.status = agree_across_ranks(comm, check_piece(piece, gid, h, layers, rank));
  if (!res.status.ok()) return res;
  const int k = layers, n = piece.num_vertices();
  // The same piece as the kept state's on every rank, or a new state everywhere.
  int same = state_ && state_->n == n && state_->faces == piece.num_faces() && state_->k == k, all_same = 0;
  MPI_Allreduce(&same, &all_same, 1, MPI_INT, MPI_MIN, comm);
  const bool first = !all_same;
  if (first) state_ = std::make_unique<State>();
  State& o = *state_;
  const MatrixX3d normals = face_normals(piece);
  PetscErrorCode e = 0;

  auto t0 = std::chrono::steady_clock::now();
  if (first) {
    o.n = n;
    o.faces = piece.num_faces();
    o.k = k;
    res.status = number_partitioned_vertices(comm, gid, o.num);
    if (!res.status.ok()) {
      state_.reset();
      return res;
    }
    res.seconds_number = seconds_since(t0);
  }
  VertexNumbering& num = o.num;
  if (static_cast<long long>(k) * num.global_count >= PETSC_MAX_INT) {
    res.status = Status::Error(StatusCode::InvalidArgument, "k n = " + std::to_string(static_cast<long long>(k) * num.global_count) +
                                                                " unknowns exceed this PETSc build's 32-bit indices");
    state_.reset();
    return res;
  }
  const PetscInt m = static_cast<PetscInt>(k) * num.owned_count, M = static_cast<PetscInt>(k) * num.global_count;
  res.unknowns = M;
  res.owned_unknowns = m;
  auto fail = [&](Status st) {
    res.status = st;
    res.layer_points.resize(0, 3);
    state_.reset();  // a later solve starts afresh
    return res;
  };

  // 1. Preallocation, first solve only: the pattern of the rows (PETSc's MATPREALLOCATOR, rows
  // of other ranks sent); later solves zero the matrix and keep the pattern.
  t0 = std::chrono::steady_clock::now();
  if (first) {
    Mat pre = nullptr;
    e = MatCreate(comm, &pre);
    if (!e) e = MatSetType(pre, MATPREALLOCATOR);
    if (!e) e = MatSetSizes(pre, m, m, M, M);
    if (!e) e = MatSetUp(pre);
    if (e) {
      if (pre) MatDestroy(&pre);
      return fail(petsc_error(e, "MatCreate"));
    }
    const int bad_face = for_each_detached_tet(piece, gid, num, normals, h, k, [&](const PetscInt* rows, const PetscScalar* Ke, auto&) {
      MatSetValues(pre, 4, rows, 4, rows, Ke, ADD_VALUES);
    });
    e = MatAssemblyBegin(pre, MAT_FINAL_ASSEMBLY);
    if (!e) e = MatAssemblyEnd(pre, MAT_FINAL_ASSEMBLY);
    Status local = e ? petsc_error(e, "MatAssembly (preallocation)") : Status::Success();
    if (local.ok() && bad_face >= 0)
      local = Status::Error(StatusCode::InvalidMesh, "face " + std::to_string(bad_face) + " on rank " + std::to_string(rank) +
                                                         " gives a degenerate detached tet (zero area or height)")
                  .at_face(bad_face);
    local = agree_across_ranks(comm, local);
    if (local.ok()) {
      e = MatCreate(comm, &o.A);
      if (!e) e = MatSetType(o.A, MATAIJ);
      if (!e) e = MatSetSizes(o.A, m, m, M, M);
      if (!e) e = MatPreallocatorPreallocate(pre, PETSC_TRUE, o.A);
      if (!e) e = MatSetOption(o.A, MAT_NEW_NONZERO_LOCATION_ERR, PETSC_TRUE);  // the pattern stays
      for (int d = 0; d < 3 && !e; ++d) e = MatCreateVecs(o.A, &o.x[d], &o.b[d]);
      if (!e) e = VecDuplicate(o.b[0], &o.count);
      if (e) local = petsc_error(e, "MatPreallocatorPreallocate");
    }
    MatDestroy(&pre);
    if (!local.ok()) return fail(local);
  } else {
    e = MatZeroEntries(o.A);
    if (e) return fail(petsc_error(e, "MatZeroEntries"));
  }

  // 2. Assembly of L_UU, b_U - L_UB f_B (x, y, z) and CG's start (options).
  for (int d = 0; d < 3 && !e; ++d) {
    e = VecSet(o.b[d], 0.0);
    if (!e) e = VecSet(o.x[d], 0.0);
  }
  if (!e) e = VecSet(o.count, 0.0);
  if (e) return fail(petsc_error(e, "VecSet"));
  const int bad_face = for_each_detached_tet(piece, gid, num, normals, h, k, [&](const PetscInt* rows, const PetscScalar* Ke, auto& rhs) {
    MatSetValues(o.A, 4, rows, 4, rows, Ke, ADD_VALUES);
    for (int a = 0; a < 4; ++a)  // (Vecs, unlike Mats, do not skip negative rows by default)
      if (rows[a] >= 0)
        for (int d = 0; d < 3; ++d) VecSetValue(o.b[d], rows[a], rhs[d][a], ADD_VALUES);
  });
  for (int f = 0; f < piece.num_faces(); ++f)
    for (int c = 0; c < 3; ++c)
      for (int l = 1; l <= k; ++l) {
        const int v = piece.F(f, c);
        const PetscInt row = static_cast<PetscInt>(k) * num.index[v] + (l - 1);
        const Eigen::Vector3d p = options.start_from_detached_mean
                                      ? detached_point(piece, normals.row(f).transpose(), h, k, l, v)
                                      : Eigen::Vector3d(piece.V.row(v).transpose());
        for (int d = 0; d < 3; ++d) VecSetValue(o.x[d], row, p[d], ADD_VALUES);
        VecSetValue(o.count, row, 1.0, ADD_VALUES);
      }
  e = MatAssemblyBegin(o.A, MAT_FINAL_ASSEMBLY);
  if (!e) e = MatAssemblyEnd(o.A, MAT_FINAL_ASSEMBLY);
  for (int d = 0; d < 3 && !e; ++d) {
    for (Vec v : {o.b[d], o.x[d]}) {
      if (!e) e = VecAssemblyBegin(v);
      if (!e) e = VecAssemblyEnd(v);
    }
  }
  if (!e) e = VecAssemblyBegin(o.count);
  if (!e) e = VecAssemblyEnd(o.count);
  for (int d = 0; d < 3 && !e; ++d) e = VecPointwiseDivide(o.x[d], o.x[d], o.count);
  if (!e && holds && holds->weight > 0) e = add_holds(o.A, o.b, *holds, piece, num, k);
  Status assembled = e ? petsc_error(e, "MatAssembly") : Status::Success();
  if (assembled.ok() && bad_face >= 0)  // (a later solve's heights may make a tet degenerate)
    assembled = Status::Error(StatusCode::InvalidMesh, "face " + std::to_string(bad_face) + " on rank " +
                                                           std::to_string(rank) +
                                                           " gives a degenerate detached tet (zero area or height)")
                    .at_face(bad_face);
  assembled = agree_across_ranks(comm, assembled);
  if (!assembled.ok()) return fail(assembled);
  if (first) {
    PetscBool is_mpi = PETSC_FALSE;
    PetscObjectTypeCompare(reinterpret_cast<PetscObject>(o.A), MATMPIAIJ, &is_mpi);
    if (is_mpi) {
      Mat Ad = nullptr, Ao = nullptr;
      const PetscInt* colmap = nullptr;
      PetscInt ghosts = 0;
      if (!MatMPIAIJGetSeqAIJ(o.A, &Ad, &Ao, &colmap) && !MatGetSize(Ao, nullptr, &ghosts)) o.ghost_values = ghosts;
    }
    MPI_Allreduce(&o.ghost_values, &o.ghost_values_all_ranks, 1, MPI_LONG_LONG, MPI_SUM, comm);
  }
  res.ghost_values = o.ghost_values;
  res.ghost_values_all_ranks = o.ghost_values_all_ranks;
  res.seconds_assemble = seconds_since(t0);

  // 3. CG with algebraic multigrid, set up once for the three solves, and kept for later solves
  // while it serves them (options.reuse_growth).
  t0 = std::chrono::steady_clock::now();
  if (first || o.set_up_next) {  // a new CG and multigrid (a kept KSP set up again converges slower)
    if (o.ksp) KSPDestroy(&o.ksp);
    if (o.abort_check.default_test) KSPConvergedDefaultDestroy(o.abort_check.default_test);
    o.abort_check.default_test = nullptr;
    PC pc = nullptr;
    e = KSPCreate(comm, &o.ksp);
    if (!e) e = KSPSetType(o.ksp, KSPCG);
    if (!e) e = KSPSetNormType(o.ksp, KSP_NORM_UNPRECONDITIONED);
    if (!e) e = KSPSetTolerances(o.ksp, options.relative_tolerance, 0.0, PETSC_DEFAULT, options.max_iterations);
    if (!e) e = KSPSetInitialGuessNonzero(o.ksp, PETSC_TRUE);
    if (!e) e = KSPGetPC(o.ksp, &pc);
    if (!e && options.preconditioner == DistributedPreconditioner::BoomerAMG) {
      e = PCSetType(pc, PCHYPRE);
      if (!e) e = PCHYPRESetType(pc, "boomeramg");
    } else if (!e) {
      e = PCSetType(pc, PCGAMG);
    }
    if (!e) e = KSPSetFromOptions(o.ksp);  // PETSC_OPTIONS may override (-ksp_*, -pc_*)
    o.abort_check.comm = comm;
    if (!e) e = KSPConvergedDefaultCreate(&o.abort_check.default_test);
    if (!e) e = KSPSetConvergenceTest(o.ksp, converged_or_aborted, &o.abort_check, nullptr);
    o.set_up_next = true;
  }
  res.multigrid_reused = !o.set_up_next;
  if (!e) e = KSPSetOperators(o.ksp, o.A, o.A);
  if (!e) e = KSPSetReusePreconditioner(o.ksp, PETSC_TRUE);  // (kept for the changed matrix)
  if (!e) e = KSPSetUp(o.ksp);
  res.seconds_setup = seconds_since(t0);
  if (e) return fail(petsc_error(e, "KSPSetUp"));
  t0 = std::chrono::steady_clock::now();
  o.abort_check.aborted = &options.aborted;
  o.abort_check.hit = false;
  for (int d = 0; d < 3; ++d) {
    e = KSPSolve(o.ksp, o.b[d], o.x[d]);
    if (e) return fail(petsc_error(e, "KSPSolve"));
    KSPConvergedReason reason;
    PetscInt its = 0;
    KSPGetConvergedReason(o.ksp, &reason);
    KSPGetIterationNumber(o.ksp, &its);
    res.iterations[d] = static_cast<int>(its);
    if (o.abort_check.hit)
      return fail(Status::Error(StatusCode::Aborted, "aborted during CG (" + std::string(1, "xyz"[d]) + ", iteration " +
                                                         std::to_string(its) + ")"));
    if (reason < 0)
      return fail(Status::Error(StatusCode::NumericalFailure,
                                std::string("CG did not converge for ") + "xyz"[d] + " (" + KSPConvergedReasons[reason] +
                                    " after " + std::to_string(its) + " iterations)"));
  }
  o.abort_check.aborted = nullptr;
  res.seconds_solve = seconds_since(t0);
  const int most = std::max({res.iterations[0], res.iterations[1], res.iterations[2]});
  if (!res.multigrid_reused) o.fresh_iterations = most;
  o.set_up_next = !(options.reuse_growth > 0) || most > options.reuse_growth * o.fresh_iterations;

  // 4. This piece's vertices, layers 1..k, gathered from their owners.
  if (first) {
    std::vector<PetscInt> want(static_cast<size_t>(k) * n);
    for (int l = 1; l <= k; ++l)
      for (int v = 0; v < n; ++v) want[static_cast<size_t>(l - 1) * n + v] = static_cast<PetscInt>(k) * num.index[v] + (l - 1);
    e = ISCreateGeneral(PETSC_COMM_SELF, static_cast<PetscInt>(want.size()), want.data(), PETSC_COPY_VALUES, &o.is);
    if (!e) e = VecCreateSeq(PETSC_COMM_SELF, static_cast<PetscInt>(want.size()), &o.local);
    if (!e) e = VecScatterCreate(o.x[0], o.is, o.local, nullptr, &o.scatter);
  }
  const Eigen::Index rows = static_cast<Eigen::Index>(k) * n;
  res.layer_points.resize(rows, 3);
  for (int d = 0; d < 3 && !e; ++d) {
    e = VecScatterBegin(o.scatter, o.x[d], o.local, INSERT_VALUES, SCATTER_FORWARD);
    if (!e) e = VecScatterEnd(o.scatter, o.x[d], o.local, INSERT_VALUES, SCATTER_FORWARD);
    const PetscScalar* a = nullptr;
    if (!e) e = VecGetArrayRead(o.local, &a);
    if (!e) {
      for (Eigen::Index r = 0; r < rows; ++r) res.layer_points(r, d) = a[r];
      e = VecRestoreArrayRead(o.local, &a);
    }
  }
  if (e) return fail(petsc_error(e, "VecScatter"));
  return res;
}

}  // namespace shellmaps
