// Untangling a seamless layout over its free UVs, integers held (spec §10; Garanzha et al. 2021).
#include "core/texture/seamless_untangle.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "core/solve/sparse_cholesky.h"
#include "core/texture/foldover_free_energy.h"
#include "core/texture/seamless_solve.h"

namespace shellmaps {
namespace {

// One corner coordinate's dependence on a free UV unknown.
struct Term {
  int coord;  // 2 j + a: corner j, axis a
  int var;    // the free UV unknown (its index among the UV unknowns)
  double coef;
};

// The faces as the untangler sees them: each one's gradient operator G (3 x 2, J = U G for the
// 2 x 3 matrix U of its corner UVs), its reference area, the constant part of its corner
// coordinates (the held translations) and their terms in the free UVs.
struct Faces {
  std::vector<Eigen::Matrix<double, 3, 2>> G;
  std::vector<double> area;
  std::vector<Eigen::Matrix<double, 6, 1>> constant;
  std::vector<std::vector<Term>> terms;

  Eigen::Matrix2d jacobian(size_t f, const Eigen::VectorXd& y) const {
    Eigen::Matrix<double, 6, 1> x = constant[f];
    for (const Term& t : terms[f]) x[t.coord] += t.coef * y[t.var];
    Eigen::Matrix<double, 2, 3> U;
    U << x[0], x[2], x[4], x[1], x[3], x[5];
    return U * G[f];
  }
};

double energy(const Faces& faces, const FoldoverFreeDensity& density, const Eigen::VectorXd& y, double& min_det) {
  double e = 0;
  min_det = std::numeric_limits<double>::infinity();
  for (size_t f = 0; f < faces.G.size(); ++f) {
    if (faces.area[f] == 0) continue;
    const Eigen::Matrix2d J = faces.jacobian(f, y);
    min_det = std::min(min_det, J.determinant());
    e += faces.area[f] * density.value(J);
  }
  return e;
}

}  // namespace

SeamlessUntangle seamless_untangle(const TriMesh& mesh, const SeamConstraints& s, Eigen::VectorXd& values,
                                   const SeamlessUntangleOptions& options) {
  SeamlessUntangle r;
  const int m = mesh.num_faces();
  std::vector<int> uv_var(static_cast<size_t>(s.unknowns), -1), unknown_of;
  for (int x = 0; x < s.unknowns; ++x)
    if (!s.translation[static_cast<size_t>(x)]) {
      uv_var[static_cast<size_t>(x)] = static_cast<int>(unknown_of.size());
      unknown_of.push_back(x);
    }
  const int n = static_cast<int>(unknown_of.size());
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) y[i] = values[unknown_of[static_cast<size_t>(i)]];
  // Reference triangles: each 3D triangle laid flat, all scaled by one factor to the layout's area.
  Faces faces;
  faces.G.resize(static_cast<size_t>(m));
  faces.area.assign(static_cast<size_t>(m), 0.0);
  faces.constant.assign(static_cast<size_t>(m), Eigen::Matrix<double, 6, 1>::Zero());
  faces.terms.resize(static_cast<size_t>(m));
  const MatrixX6d uv = corner_uvs(s, values);
  double area_3d = 0, area_uv = 0;
  for (int f = 0; f < m; ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    area_3d += 0.5 * (b - a).cross(c - a).norm();
    area_uv += 0.5 * std::abs((uv(f, 2) - uv(f, 0)) * (uv(f, 5) - uv(f, 1)) - (uv(f, 4) - uv(f, 0)) * (uv(f, 3) - uv(f, 1)));
  }
  const double scale = area_3d > 0 && area_uv > 0 ? std::sqrt(area_uv / area_3d) : 1.0;
  for (int f = 0; f < m; ++f) {
    const size_t fi = static_cast<size_t>(f);
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    const Eigen::Vector3d e1 = scale * (b - a), e2 = scale * (c - a);
    const double l1 = e1.norm(), twice_area = e1.cross(e2).norm();
    if (!(l1 > 0) || !(twice_area > 0)) continue;
    Eigen::Matrix2d Dm;  // columns: the reference edges p1 - p0, p2 - p0
    Dm << l1, e1.dot(e2) / l1, 0, twice_area / l1;
    Eigen::Matrix<double, 3, 2> D;
    D << -1, -1, 1, 0, 0, 1;
    faces.G[fi] = D * Dm.inverse();
    faces.area[fi] = 0.5 * twice_area;
    for (int k = 0; k < 6; ++k)
      for (const LinearTerm& t : s.corner[static_cast<size_t>(6 * f + k)]) {
        const int v = uv_var[static_cast<size_t>(t.var)];
        if (v < 0) faces.constant[fi][k] += t.coef * values[t.var];
        else faces.terms[fi].push_back({k, v, t.coef});
      }
  }
  // The Hessian's pattern: every pair of unknowns sharing a face.
  std::vector<Eigen::Triplet<double>> trip;
  for (int f = 0; f < m; ++f)
    for (const Term& p : faces.terms[static_cast<size_t>(f)])
      for (const Term& q : faces.terms[static_cast<size_t>(f)]) trip.emplace_back(p.var, q.var, 0.0);
  for (int i = 0; i < n; ++i) trip.emplace_back(i, i, 0.0);
  Eigen::SparseMatrix<double> H(n, n);
  H.setFromTriplets(trip.begin(), trip.end());
  H.makeCompressed();
  // Where each face's (p, q) term pairs and each diagonal entry sit in H's values.
  std::vector<std::vector<Eigen::Index>> slot(static_cast<size_t>(m));
  for (int f = 0; f < m; ++f)
    for (const Term& p : faces.terms[static_cast<size_t>(f)])
      for (const Term& q : faces.terms[static_cast<size_t>(f)])
        slot[static_cast<size_t>(f)].push_back(&H.coeffRef(p.var, q.var) - H.valuePtr());
  std::vector<Eigen::Index> diagonal(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) diagonal[static_cast<size_t>(i)] = &H.coeffRef(i, i) - H.valuePtr();
  SparseCholesky chol;
  chol.set_ordering(SparseCholesky::Ordering::AMD);
  FoldoverFreeDensity density;
  density.theta = options.theta;
  double min_det = 0;
  energy(faces, density, y, min_det);
  density.eps = std::sqrt(1e-12 + 0.04 * std::min(min_det, 0.0) * std::min(min_det, 0.0));
  Eigen::VectorXd g(n);
  // Projected Newton steps on the energy at the current eps, at most `steps`, until a step
  // lowers it by less than the share `settled`; returns the energy reached.
  auto minimize = [&](int steps, double settled) {
    double md;
    double E = energy(faces, density, y, md);
    for (int step = 0; step < steps; ++step) {
      g.setZero();
      double* h = H.valuePtr();
      std::fill(h, h + H.nonZeros(), 0.0);
      double trace = 0;
      for (int f = 0; f < m; ++f) {
        const size_t fi = static_cast<size_t>(f);
        if (faces.area[fi] == 0 || faces.terms[fi].empty()) continue;
        Eigen::Vector4d gJ;
        Eigen::Matrix4d HJ;
        density.derivatives(faces.jacobian(fi, y), gJ, HJ);
        if (Eigen::LLT<Eigen::Matrix4d>(HJ).info() != Eigen::Success) {  // project onto the PSD cone
          const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(HJ);
          const Eigen::Vector4d lambda = eig.eigenvalues().cwiseMax(0.0);
          HJ = eig.eigenvectors() * lambda.asDiagonal() * eig.eigenvectors().transpose();
        }
        Eigen::Matrix<double, 4, 6> B = Eigen::Matrix<double, 4, 6>::Zero();  // vec(J) = B x
        for (int a = 0; a < 2; ++a)
          for (int b = 0; b < 2; ++b)
            for (int j = 0; j < 3; ++j) B(2 * a + b, 2 * j + a) = faces.G[fi](j, b);
        const Eigen::Matrix<double, 6, 1> gx = faces.area[fi] * B.transpose() * gJ;
        const Eigen::Matrix<double, 6, 6> Hx = faces.area[fi] * B.transpose() * HJ * B;
        const Eigen::Index* at = slot[fi].data();
        for (const Term& p : faces.terms[fi]) {
          g[p.var] += p.coef * gx[p.coord];
          for (const Term& q : faces.terms[fi]) h[*at++] += p.coef * q.coef * Hx(p.coord, q.coord);
        }
        trace += Hx.trace();
      }
      const double mu = 1e-9 * std::max(trace / n, 1e-300);  // the gauge (a free global translation)
      for (int i = 0; i < n; ++i) h[diagonal[static_cast<size_t>(i)]] += mu;
      r.status = chol.analyzed() ? chol.factorize(H) : chol.compute(H);
      if (!r.status.ok()) return E;
      Eigen::MatrixXd d;
      r.status = chol.solve(-g, d);
      if (!r.status.ok()) return E;
      ++r.newton_steps;
      const double slope = g.dot(d.col(0));
      if (!(slope < 0)) break;
      double t = 1, trial = E;
      Eigen::VectorXd next;
      for (int halving = 0; halving < 40; ++halving, t *= 0.5) {
        next = y + t * d.col(0);
        trial = energy(faces, density, next, md);
        if (trial <= E + 1e-4 * t * slope) break;
      }
      if (!(trial < E)) break;
      const double drop = (E - trial) / E;
      y = next;
      E = trial;
      if (drop < settled) break;
    }
    return E;
  };
  // Untangling (Garanzha et al. 2021): eps follows the smallest determinant, faster when a round
  // gained much, until no triangle is inverted.
  bool untangled = false;
  for (r.rounds = 0; r.rounds < options.max_rounds && n > 0 && !untangled;) {
    ++r.rounds;
    const double start = energy(faces, density, y, min_det);
    const double E = minimize(options.newton_steps, 1e-7);
    if (!r.status.ok()) return r;
    energy(faces, density, y, min_det);
    const double sigma = std::max(1 - E / start, 0.1);
    const double mu = (1 - sigma) * regularized_determinant(min_det, density.eps);
    density.eps = min_det < mu ? 2 * std::sqrt(mu * (mu - min_det)) : 1e-10;
    if (min_det > 0) {
      for (int i = 0; i < n; ++i) values[unknown_of[static_cast<size_t>(i)]] = y[i];
      untangled = flipped_uv_faces(corner_uvs(s, values)) == 0;
    }
  }
  // Then the barrier itself (eps -> 0: an inverted triangle costs more than any layout without
  // one, so the descent keeps every triangle positive) until it settles.
  if (untangled) {
    density.eps = 1e-10;
    minimize(options.polish_steps, options.tolerance);
    if (!r.status.ok()) return r;
    energy(faces, density, y, min_det);
  }
  for (int i = 0; i < n; ++i) values[unknown_of[static_cast<size_t>(i)]] = y[i];
  r.min_det = min_det;
  r.flipped_faces = flipped_uv_faces(corner_uvs(s, values));
  return r;
}

}  // namespace shellmaps
