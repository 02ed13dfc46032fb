// Seamless re-solve with greedy whole-tile rounding of the seam translations (spec §10).
#include "core/texture/seamless_solve.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <Eigen/SparseCore>

#include "core/base/blas_threads.h"
#include "core/geometry/exact_predicates.h"
#include "core/mesh/cotan_stiffness.h"
#include "core/solve/sparse_cholesky.h"
#include "core/texture/seam_constraints.h"

namespace shellmaps {
namespace {

// The Dirichlet distance to the reference over all free unknowns, A y = rhs, with a tiny pull
// toward s.reference that fixes the gauge (one global translation when nothing pins the
// layout). Its pattern is analyzed once; holding unknowns (held[x] = 1 keeps values[x]) turns
// their rows and columns into the identity, so every re-solve is a numeric factorization only.
class DirichletSystem {
 public:
  explicit DirichletSystem(const SeamConstraints& s) : s_(s) { chol_.set_ordering(SparseCholesky::Ordering::AMD); }

  // (Re)assembles A and rhs for the face stiffnesses K and the reference UVs ref.
  void assemble(const std::vector<Eigen::Matrix3d>& K, const MatrixX6d& ref) {
    const int n = s_.unknowns;
    std::vector<Eigen::Triplet<double>> trip;
    rhs_ = Eigen::VectorXd::Zero(n);
    double trace = 0;
    for (size_t f = 0; f < K.size(); ++f) {
      const Eigen::Matrix3d& k = K[f];
      trace += 2 * k.trace();
      for (int a = 0; a < 2; ++a)
        for (int j = 0; j < 3; ++j)
          for (const LinearTerm& p : s_.corner[6 * f + 2 * j + a])
            for (int l = 0; l < 3; ++l) {
              if (k(j, l) == 0) continue;
              rhs_[p.var] += k(j, l) * p.coef * ref(static_cast<Eigen::Index>(f), 2 * l + a);
              for (const LinearTerm& q : s_.corner[6 * f + 2 * l + a])
                trip.emplace_back(p.var, q.var, k(j, l) * p.coef * q.coef);
            }
    }
    const double lambda = 1e-9 * std::max(trace / std::max(n, 1), 1e-300);
    for (int x = 0; x < n; ++x) {
      trip.emplace_back(x, x, lambda);
      rhs_[x] += lambda * s_.reference[static_cast<size_t>(x)];
    }
    A_.resize(n, n);
    A_.setFromTriplets(trip.begin(), trip.end());
  }

  // Minimizes over the unknowns not held, writing them into values.
  Status solve(const std::vector<char>& held, Eigen::VectorXd& values) {
    if (s_.unknowns == 0) return Status::Success();
    Eigen::SparseMatrix<double> A = A_;
    Eigen::VectorXd rhs = rhs_;
    for (int col = 0; col < A.outerSize(); ++col)
      for (Eigen::SparseMatrix<double>::InnerIterator it(A, col); it; ++it) {
        const int row = static_cast<int>(it.row());
        const bool hr = held[static_cast<size_t>(row)] != 0, hc = held[static_cast<size_t>(col)] != 0;
        if (!hr && hc) rhs[row] -= it.value() * values[col];
        if (hr || hc) it.valueRef() = row == col ? 1.0 : 0.0;
      }
    for (int x = 0; x < s_.unknowns; ++x)
      if (held[static_cast<size_t>(x)]) rhs[x] = values[x];
    Status st = analyzed_ ? chol_.factorize(A) : chol_.compute(A);
    if (!st.ok()) return st;
    analyzed_ = true;
    Eigen::MatrixXd y;
    st = chol_.solve(rhs, y);
    if (!st.ok()) return st;
    values = y.col(0);
    return Status::Success();
  }

 private:
  const SeamConstraints& s_;
  Eigen::SparseMatrix<double> A_;
  Eigen::VectorXd rhs_;
  SparseCholesky chol_;
  bool analyzed_ = false;
};

double off_integer(double x) { return std::abs(x - std::round(x)); }

}  // namespace

bool uv_face_flipped(const MatrixX6d& uv, Eigen::Index f) {
  const Eigen::Vector3d a(uv(f, 0), uv(f, 1), 0), b(uv(f, 2), uv(f, 3), 0), c(uv(f, 4), uv(f, 5), 0);
  return orient3d(a, b, c, a + Eigen::Vector3d::UnitZ()) <= 0;  // the sign of the 2D cross product
}

int flipped_uv_faces(const MatrixX6d& uv) {
  int flipped = 0;
  for (Eigen::Index f = 0; f < uv.rows(); ++f) flipped += uv_face_flipped(uv, f) ? 1 : 0;
  return flipped;
}

void untangle_seamless_solve(const TriMesh& mesh, const SeamConstraints& s, const SeamlessUntangleOptions& options,
                             SeamlessSolve& r) {
  Eigen::VectorXd values = r.values;
  const SeamlessUntangle u = seamless_untangle(mesh, s, values, options);
  r.untangling_rounds = u.rounds;
  r.untangling_steps = u.newton_steps;
  r.flipped_before_untangling = r.flipped_faces;
  if (u.status.ok() && u.flipped_faces < r.flipped_faces) {
    r.values = std::move(values);
    r.uv = corner_uvs(s, r.values);
    r.flipped_faces = u.flipped_faces;
  }
}

SeamlessSolve seamless_solve(const TriMesh& mesh, const MatrixX6d& reference, const SeamlessSolveOptions& options,
                             const SeamTurns* turns) {
  return seamless_solve(mesh, seam_constraints(mesh, reference, turns), reference, options);
}

SeamlessSolve seamless_solve(const TriMesh& mesh, const SeamConstraints& s, const MatrixX6d& reference,
                             const SeamlessSolveOptions& options) {
  SeamlessSolve r;
  const ScopedBlasThreads one_blas_thread(1);  // many small factorizations: idle BLAS threads only spin
  r.cones = s.cones;
  r.seam_curves = s.seam_curves;
  std::vector<Eigen::Matrix3d> K = cotan_face_stiffness(mesh);
  Eigen::VectorXd values = Eigen::Map<const Eigen::VectorXd>(s.reference.data(), s.unknowns);
  std::vector<char> held(static_cast<size_t>(s.unknowns), 0);
  DirichletSystem system(s);
  system.assemble(K, reference);
  auto solve = [&] {
    ++r.solves;
    return system.solve(held, values);
  };
  r.status = solve();
  while (r.status.ok()) {
    std::vector<int> open;
    for (int x = 0; x < s.unknowns; ++x)
      if (s.translation[static_cast<size_t>(x)] && !held[static_cast<size_t>(x)]) open.push_back(x);
    if (open.empty()) break;
    std::stable_sort(open.begin(), open.end(), [&](int a, int b) { return off_integer(values[a]) < off_integer(values[b]); });
    const size_t count = std::max<size_t>(1, static_cast<size_t>(std::ceil(options.rounding_batch * open.size())));
    for (size_t i = 0; i < std::min(count, open.size()); ++i) {
      const int x = open[i];
      r.rounding_max = std::max(r.rounding_max, off_integer(values[x]));
      values[x] = std::round(values[x]);
      held[static_cast<size_t>(x)] = 1;
      ++r.translations;
    }
    r.status = solve();
  }
  if (!r.status.ok()) return r;
  // As-rigid-as-possible rounds (local: each face's reference turned by the rotation that best
  // matches its current gradients; global: the re-solve with the translations held), then local
  // stiffening (Bommes 2009, section 5) while UV triangles are flipped: the faces around a
  // flipped one weigh more, so the region moves more rigidly and spreads the pull of a
  // whole-tile translation or a cone. Where that leaves flips, the same stiffening without the
  // turns (the references as they are) is tried from the rounded solution, and the layout with
  // fewer flips kept.
  const std::vector<Eigen::Matrix3d> K0 = K;
  const Eigen::VectorXd rounded = values;
  auto refine = [&](int arap_rounds, SeamlessSolve& out) {
    K = K0;
    values = rounded;
    out.uv = corner_uvs(s, values);
    std::vector<double> weight(K.size(), 1.0);
    MatrixX6d turned = reference;
    for (int round = 0;; ++round) {
      out.flipped_faces = flipped_uv_faces(out.uv);
      const bool stiffen = round >= arap_rounds;
      if (stiffen && (out.flipped_faces == 0 || out.stiffening_rounds >= options.stiffening_rounds)) break;
      if (stiffen) {
        std::vector<char> near(static_cast<size_t>(mesh.num_vertices()), 0);
        for (int f = 0; f < mesh.num_faces(); ++f)
          if (uv_face_flipped(out.uv, f))
            for (int j = 0; j < 3; ++j) near[static_cast<size_t>(mesh.F(f, j))] = 1;
        for (int f = 0; f < mesh.num_faces(); ++f)
          if (near[static_cast<size_t>(mesh.F(f, 0))] || near[static_cast<size_t>(mesh.F(f, 1))] ||
              near[static_cast<size_t>(mesh.F(f, 2))]) {
            weight[static_cast<size_t>(f)] *= options.stiffening_factor;
            K[static_cast<size_t>(f)] = weight[static_cast<size_t>(f)] * K0[static_cast<size_t>(f)];
          }
        ++out.stiffening_rounds;
      } else {
        ++out.arap_rounds;
      }
      for (int f = 0; f < mesh.num_faces() && arap_rounds > 0; ++f) {
        // M_ab = integral of grad x_a . grad ref_b; the best turn of ref is atan2(M10 - M01, M00 + M11).
        Eigen::Matrix<double, 3, 2> x, q;
        for (int j = 0; j < 3; ++j) {
          x.row(j) << out.uv(f, 2 * j), out.uv(f, 2 * j + 1);
          q.row(j) << reference(f, 2 * j), reference(f, 2 * j + 1);
        }
        const Eigen::Matrix2d M = x.transpose() * K0[static_cast<size_t>(f)] * q;
        const Eigen::Matrix2d R = Eigen::Rotation2Dd(std::atan2(M(1, 0) - M(0, 1), M(0, 0) + M(1, 1))).toRotationMatrix();
        for (int j = 0; j < 3; ++j) {
          const Eigen::Vector2d p = R * q.row(j).transpose();
          turned(f, 2 * j) = p.x();
          turned(f, 2 * j + 1) = p.y();
        }
      }
      system.assemble(K, turned);
      ++out.solves;
      out.status = system.solve(held, values);
      if (!out.status.ok()) return;
      out.uv = corner_uvs(s, values);
    }
  };
  refine(options.arap_rounds, r);
  Eigen::VectorXd kept = values;
  if (r.status.ok() && r.flipped_faces > 0 && options.arap_rounds > 0) {
    SeamlessSolve plain;
    refine(0, plain);
    r.solves += plain.solves;
    if (plain.status.ok() && plain.flipped_faces < r.flipped_faces) {
      kept = values;
      r.uv = std::move(plain.uv);
      r.flipped_faces = plain.flipped_faces;
      r.arap_rounds = 0;
      r.stiffening_rounds = plain.stiffening_rounds;
    }
  }
  r.values = std::move(kept);
  if (r.status.ok() && r.flipped_faces > 0 && options.untangle) untangle_seamless_solve(mesh, s, options.untangling, r);
  return r;
}

}  // namespace shellmaps
