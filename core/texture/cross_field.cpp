// The smoothest cross field by inverse power iteration (Knöppel et al. 2013; spec §10).
#include "core/texture/cross_field.h"

#include <algorithm>
#include <complex>
#include <cmath>
#include <random>
#include <utility>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "core/mesh/cotan_stiffness.h"
#include "core/mesh/vertex_normals.h"
#include "core/solve/sparse_cholesky.h"
#include "core/texture/chart_segmentation.h"

namespace shellmaps {
namespace {

struct Frame {
  Eigen::Vector3d x, y;
  double area = 0;
};

Frame face_frame(const TriMesh& m, int f) {
  Frame fr;
  const Eigen::Vector3d p0 = m.V.row(m.F(f, 0)), e1 = m.V.row(m.F(f, 1)).transpose() - p0,
                        e2 = m.V.row(m.F(f, 2)).transpose() - p0;
  const Eigen::Vector3d n = e1.cross(e2);
  fr.area = 0.5 * n.norm();
  if (!(fr.area > 0) || !(e1.norm() > 0)) {
    fr.area = 0;
    fr.x = Eigen::Vector3d::UnitX();
    fr.y = Eigen::Vector3d::UnitY();
    return fr;
  }
  fr.x = e1.normalized();
  fr.y = n.normalized().cross(fr.x);
  return fr;
}

// The edges F(f,0) -> F(f,1) and F(f,0) -> F(f,2) in face f's frame (as columns).
Eigen::Matrix2d frame_coordinates(const TriMesh& m, int f) {
  const Frame fr = face_frame(m, f);
  const Eigen::Vector3d e1 = m.V.row(m.F(f, 1)) - m.V.row(m.F(f, 0)), e2 = m.V.row(m.F(f, 2)) - m.V.row(m.F(f, 0));
  Eigen::Matrix2d P;
  P << e1.dot(fr.x), e2.dot(fr.x), e1.dot(fr.y), e2.dot(fr.y);
  return P;
}

double angle_in(const Frame& fr, const Eigen::Vector3d& d) { return std::atan2(d.dot(fr.y), d.dot(fr.x)); }

// x reduced to (-period / 2, period / 2].
double wrap(double x, double period) {
  x -= period * std::round(x / period);
  return x <= -period / 2 ? x + period : x;
}

// Per face, the principal curvature directions as a cross in the 4th-power form of the face's
// frame, weighted by the anisotropy: the shape operator S = [[a, b], [b, c]] fitted to the
// changes of the vertex normals along the face's edges (least squares, Rusinkiewicz 2004), then
// z = (a - c) + 2 i b (arg 2 psi, |k1 - k2|) and q = z^2 / |z|.
Eigen::VectorXcd curvature_crosses(const TriMesh& mesh, const std::vector<Frame>& frame) {
  const MatrixX3d N = angle_weighted_normals(mesh);
  Eigen::VectorXcd q = Eigen::VectorXcd::Zero(mesh.num_faces());
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Frame& fr = frame[static_cast<size_t>(f)];
    if (fr.area == 0) continue;
    Eigen::Matrix<double, 6, 3> P = Eigen::Matrix<double, 6, 3>::Zero();
    Eigen::Matrix<double, 6, 1> rhs;
    for (int j = 0; j < 3; ++j) {
      const int a = mesh.F(f, j), b = mesh.F(f, (j + 1) % 3);
      const Eigen::Vector3d e = mesh.V.row(b) - mesh.V.row(a), dn = N.row(b) - N.row(a);
      const double ex = e.dot(fr.x), ey = e.dot(fr.y);
      P.row(2 * j) << ex, ey, 0;
      P.row(2 * j + 1) << 0, ex, ey;
      rhs[2 * j] = dn.dot(fr.x);
      rhs[2 * j + 1] = dn.dot(fr.y);
    }
    const Eigen::Vector3d abc = P.colPivHouseholderQr().solve(rhs);
    const std::complex<double> z(abc[0] - abc[2], 2 * abc[1]);
    if (std::abs(z) > 0 && std::isfinite(std::abs(z))) q[f] = z * z / std::abs(z);
  }
  return q;
}

// The field's angles on `mesh` (r.angle, r.smoothness, r.iterations and r.status).
void field_angles(const TriMesh& mesh, const CrossFieldOptions& options, CrossField& r) {
  const int m = mesh.num_faces();
  std::vector<Frame> frame(static_cast<size_t>(m));
  for (int f = 0; f < m; ++f) frame[static_cast<size_t>(f)] = face_frame(mesh, f);
  const MatrixX3i across = face_adjacency(mesh);  // the face across F(f, j) -> F(f, j + 1), or -1
  // The connection Laplacian in real form: unknowns (Re u_f, Im u_f) at 2f, 2f + 1; a complex
  // entry a + ib is the block [[a, -b], [b, a]].
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::VectorXd mass(2 * m);
  double total_area = 0;
  for (int f = 0; f < m; ++f) {
    const double a = std::max(frame[static_cast<size_t>(f)].area, 1e-300);
    mass[2 * f] = mass[2 * f + 1] = a;
    total_area += frame[static_cast<size_t>(f)].area;
  }
  double diagonal = 0;
  auto centroid = [&](int f) {
    return ((mesh.V.row(mesh.F(f, 0)) + mesh.V.row(mesh.F(f, 1)) + mesh.V.row(mesh.F(f, 2))) / 3.0).transpose().eval();
  };
  auto block = [&](int row, int col, double re, double im) {
    trip.emplace_back(2 * row, 2 * col, re);
    trip.emplace_back(2 * row, 2 * col + 1, -im);
    trip.emplace_back(2 * row + 1, 2 * col, im);
    trip.emplace_back(2 * row + 1, 2 * col + 1, re);
  };
  for (int f = 0; f < m; ++f)
    for (int j = 0; j < 3; ++j) {
      const int g = across(f, j);
      if (g <= f || frame[static_cast<size_t>(f)].area == 0 || frame[static_cast<size_t>(g)].area == 0) continue;
      const Eigen::Vector3d e = mesh.V.row(mesh.F(f, (j + 1) % 3)) - mesh.V.row(mesh.F(f, j));
      const double d = (centroid(g) - centroid(f)).norm();
      if (!(d > 0)) continue;
      const double w = e.norm() / d;
      const double rho = angle_in(frame[static_cast<size_t>(g)], e) - angle_in(frame[static_cast<size_t>(f)], e);
      // w |u_g - r u_f|^2, r = exp(4 i rho): H_ff = H_gg = w, H_gf = -w r, H_fg = -w conj(r).
      const double c = w * std::cos(4 * rho), s = w * std::sin(4 * rho);
      block(f, f, w, 0);
      block(g, g, w, 0);
      block(g, f, -c, -s);
      block(f, g, -c, s);
      diagonal += 4 * w;
    }
  // A small shift keeps the system definite where a parallel field exists (a flat patch).
  const double shift = 1e-8 * std::max(diagonal, 1.0) / std::max(total_area, 1e-300);
  for (int x = 0; x < 2 * m; ++x) trip.emplace_back(x, x, shift * mass[x]);
  Eigen::SparseMatrix<double> A(2 * m, 2 * m);
  A.setFromTriplets(trip.begin(), trip.end());
  r.angle = Eigen::VectorXd::Zero(m);
  if (m == 0) return;
  SparseCholesky chol;
  chol.set_ordering(SparseCholesky::Ordering::AMD);
  r.status = chol.compute(A);
  if (!r.status.ok()) return;
  Eigen::VectorXd x(2 * m);
  if (options.align_to_curvature) {  // Knöppel 2013 section 5.2 with lambda = 0: A u = M q
    const Eigen::VectorXcd q = curvature_crosses(mesh, frame);
    for (int f = 0; f < m; ++f) {
      x[2 * f] = q[f].real();
      x[2 * f + 1] = q[f].imag();
    }
  } else {
    std::mt19937 rng(1);
    std::normal_distribution<double> normal;
    for (int i = 0; i < 2 * m; ++i) x[i] = normal(rng);
  }
  double previous = -1;
  for (r.iterations = 0; r.iterations < (options.align_to_curvature ? 1 : options.max_iterations);) {
    Eigen::MatrixXd y;
    r.status = chol.solve(mass.cwiseProduct(x), y);
    if (!r.status.ok()) return;
    ++r.iterations;
    x = y.col(0) / std::sqrt(y.col(0).dot(mass.cwiseProduct(y.col(0))));
    const double q = x.dot(A * x) - shift;  // x^T M x = 1
    if (previous >= 0 && std::abs(q - previous) <= options.tolerance * std::max(std::abs(q), 1e-300)) break;
    previous = q;
  }
  r.smoothness = x.dot(A * x) - shift;
  for (int f = 0; f < m; ++f) r.angle[f] = std::atan2(x[2 * f + 1], x[2 * f]) / 4;
}

// The surface smoothed by conformalized mean curvature flow (Kazhdan, Solomon, Ben-Chen 2012):
// `steps` implicit steps (M_t + dt L) X' = M_t X, L the cotangent Laplacian of the input and
// M_t the lumped areas of the current surface, over a total time length^2 / 2 (a heat kernel of
// standard deviation `length`). Fails (NumericalFailure) when a factorization does.
Status smoothed_surface(const TriMesh& mesh, double length, int steps, TriMesh& out) {
  out.V = mesh.V;
  out.F = mesh.F;
  const int n = mesh.num_vertices();
  const std::vector<Eigen::Matrix3d> K = cotan_face_stiffness(mesh);
  const double dt = 0.5 * length * length / std::max(steps, 1);
  SparseCholesky chol;
  chol.set_ordering(SparseCholesky::Ordering::AMD);
  for (int step = 0; step < steps; ++step) {
    Eigen::VectorXd lumped = Eigen::VectorXd::Zero(n);
    for (int f = 0; f < mesh.num_faces(); ++f)
      for (int i = 0; i < 3; ++i) lumped[mesh.F(f, i)] += face_frame(out, f).area / 3;
    const double floor = 1e-12 * std::max(lumped.maxCoeff(), 1e-300);  // unused vertices stay put
    lumped = lumped.cwiseMax(floor);
    std::vector<Eigen::Triplet<double>> trip;
    for (int f = 0; f < mesh.num_faces(); ++f)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) trip.emplace_back(mesh.F(f, i), mesh.F(f, j), dt * K[static_cast<size_t>(f)](i, j));
    for (int v = 0; v < n; ++v) trip.emplace_back(v, v, lumped[v]);
    Eigen::SparseMatrix<double> A(n, n);
    A.setFromTriplets(trip.begin(), trip.end());
    Status st = step == 0 ? chol.compute(A) : chol.factorize(A);
    if (!st.ok()) return st;
    Eigen::MatrixXd X;
    st = chol.solve(lumped.asDiagonal() * out.V, X);
    if (!st.ok()) return st;
    out.V = X;
  }
  return Status::Success();
}

}  // namespace

double cross_field_transport(const TriMesh& mesh, int f, int g, int a, int b) {
  const Eigen::Vector3d e = mesh.V.row(b) - mesh.V.row(a);
  return wrap(angle_in(face_frame(mesh, g), e) - angle_in(face_frame(mesh, f), e), 2 * M_PI);
}

double cross_field_turn(const TriMesh& mesh, const Eigen::VectorXd& angle, int f, int g, int a, int b) {
  return wrap(angle[g] - angle[f] - cross_field_transport(mesh, f, g, a, b), M_PI / 2);
}

CrossField smoothest_cross_field(const TriMesh& mesh, const CrossFieldOptions& options) {
  CrossField r;
  const int m = mesh.num_faces(), n = mesh.num_vertices();
  if (options.smoothing_length > 0) {
    // The field of the smoothed surface, carried back face by face by the rotation of the linear
    // map from each smoothed triangle onto its original (both in their frames: x along the first
    // edge); the rotation alone, not the whole map, keeps the field's singularities where they were.
    TriMesh smooth;
    r.status = smoothed_surface(mesh, options.smoothing_length, options.smoothing_steps, smooth);
    if (r.status.ok()) field_angles(smooth, options, r);
    for (int f = 0; f < m && r.status.ok(); ++f) {
      const Eigen::Matrix2d from = frame_coordinates(smooth, f), to = frame_coordinates(mesh, f);
      if (!(std::abs(from.determinant()) > 0)) continue;
      const Eigen::Matrix2d J = to * from.inverse();
      const double turn = std::atan2(J(1, 0) - J(0, 1), J(0, 0) + J(1, 1));  // J's rotation (polar part)
      if (std::isfinite(turn)) r.angle[f] += turn;
    }
  } else {
    field_angles(mesh, options, r);
  }
  if (!r.status.ok()) return r;
  std::vector<Frame> frame(static_cast<size_t>(m));
  for (int f = 0; f < m; ++f) frame[static_cast<size_t>(f)] = face_frame(mesh, f);
  const MatrixX3i across = face_adjacency(mesh);
  r.direction = MatrixX3d::Zero(m, 3);
  r.index = Eigen::VectorXi::Zero(n);
  for (int f = 0; f < m; ++f) {
    const Frame& fr = frame[static_cast<size_t>(f)];
    r.direction.row(f) = (std::cos(r.angle[f]) * fr.x + std::sin(r.angle[f]) * fr.y).transpose();
  }
  // Indices: around v, the field's turns across the edges crossed counterclockwise (leaving face
  // f at corner j over the edge to F(f, j + 2)) plus the angle defect.
  std::vector<double> turns(static_cast<size_t>(n), 0.0), angles(static_cast<size_t>(n), 0.0);
  std::vector<char> open(static_cast<size_t>(n), 0), used(static_cast<size_t>(n), 0);
  for (int f = 0; f < m; ++f)
    for (int j = 0; j < 3; ++j) {
      const int v = mesh.F(f, j), w = mesh.F(f, (j + 2) % 3), u = mesh.F(f, (j + 1) % 3);
      used[static_cast<size_t>(v)] = 1;
      const Eigen::Vector3d eu = mesh.V.row(u) - mesh.V.row(v), ew = mesh.V.row(w) - mesh.V.row(v);
      angles[static_cast<size_t>(v)] += std::atan2(eu.cross(ew).norm(), eu.dot(ew));
      const int g = across(f, (j + 2) % 3);
      if (g < 0 || frame[static_cast<size_t>(f)].area == 0 || frame[static_cast<size_t>(g)].area == 0) {
        open[static_cast<size_t>(v)] = 1;
        continue;
      }
      const Eigen::Vector3d e = mesh.V.row(w) - mesh.V.row(v);
      const double rho = angle_in(frame[static_cast<size_t>(g)], e) - angle_in(frame[static_cast<size_t>(f)], e);
      turns[static_cast<size_t>(v)] += wrap(r.angle[g] - r.angle[f] - rho, M_PI / 2);
    }
  for (int v = 0; v < n; ++v) {
    if (!used[static_cast<size_t>(v)] || open[static_cast<size_t>(v)]) continue;
    const double defect = 2 * M_PI - angles[static_cast<size_t>(v)];
    const int q = static_cast<int>(std::lround((defect + turns[static_cast<size_t>(v)]) / (M_PI / 2)));
    r.index[v] = q;
    r.index_sum += q;
    if (q != 0) r.singularities.push_back(v);
  }
  return r;
}

}  // namespace shellmaps
