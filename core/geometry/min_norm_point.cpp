// Wolfe's minimum-norm-point algorithm for small point sets in 3D.
#include "core/geometry/min_norm_point.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace shellmaps {
namespace {

// Affine combination a (sum 1) of the points S minimizing |sum a_i p_i|: b solves the least
// squares D b = -p_0 with columns D_i = p_i - p_0 (minimum-norm b when D is rank deficient).
Eigen::VectorXd affine_min_norm(const std::vector<Eigen::Vector3d>& P, const std::vector<int>& S) {
  const int k = static_cast<int>(S.size());
  Eigen::VectorXd a = Eigen::VectorXd::Zero(k);
  if (k == 1) {
    a[0] = 1;
    return a;
  }
  Eigen::MatrixXd D(3, k - 1);
  for (int i = 1; i < k; ++i) D.col(i - 1) = P[S[i]] - P[S[0]];
  const Eigen::VectorXd b = D.completeOrthogonalDecomposition().solve(-P[S[0]]);
  a.tail(k - 1) = b;
  a[0] = 1 - b.sum();
  return a;
}

}  // namespace

MinNormPoint min_norm_point(const std::vector<Eigen::Vector3d>& P) {
  MinNormPoint out;
  const int m = static_cast<int>(P.size());
  if (m == 0) return out;
  double scale = 0, diameter = 0;
  int first = 0;
  for (int i = 0; i < m; ++i) {
    scale = std::max(scale, P[i].squaredNorm());
    if (P[i].squaredNorm() < P[first].squaredNorm()) first = i;
  }
  for (int i = 0; i < m; ++i) diameter = std::max(diameter, (P[i] - P[first]).norm());
  const double tol = 1e-14 * scale;
  std::vector<int> S{first};
  Eigen::VectorXd w = Eigen::VectorXd::Ones(1);
  Eigen::Vector3d x = P[first];
  auto combine = [&](const Eigen::VectorXd& c) {
    Eigen::Vector3d y = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < S.size(); ++i) y += c[i] * P[S[i]];
    return y;
  };
  for (int major = 0; major < 8 * m + 16; ++major) {
    if (x.squaredNorm() <= tol) {  // the origin is in the hull
      out.x.setZero();
      out.support = S;
      out.weights = w;
      out.converged = true;
      return out;
    }
    int j = 0;
    for (int i = 1; i < m; ++i)
      if (P[i].dot(x) < P[j].dot(x)) j = i;
    // Optimal when no point lies beyond the plane through x normal to x (Wolfe's test), to a
    // tolerance relative to the cloud's extent (nearly parallel normals: a tiny cloud far out).
    const double gap_tol = std::max(1e-12 * x.norm() * diameter, 8 * 2.2e-16 * x.squaredNorm());
    if (x.squaredNorm() - P[j].dot(x) <= gap_tol || std::find(S.begin(), S.end(), j) != S.end()) {
      out.converged = true;
      break;
    }
    S.push_back(j);
    w.conservativeResize(w.size() + 1);
    w[w.size() - 1] = 0;
    for (int minor = 0; minor < 8; ++minor) {
      const Eigen::VectorXd a = affine_min_norm(P, S);
      if ((a.array() > 1e-15).all()) {
        w = a;
        break;
      }
      // Move from w towards a until a weight hits zero; drop the points whose weight did.
      double theta = 1;
      for (int i = 0; i < a.size(); ++i)
        if (a[i] <= 1e-15 && w[i] - a[i] > 0) theta = std::min(theta, w[i] / (w[i] - a[i]));
      w = theta * a + (1 - theta) * w;
      std::vector<int> keep;
      Eigen::VectorXd kw(w.size());
      int q = 0;
      for (int i = 0; i < w.size(); ++i)
        if (w[i] > 1e-15) {
          keep.push_back(S[i]);
          kw[q++] = w[i];
        }
      S = keep;
      w = kw.head(q) / kw.head(q).sum();
      if (S.size() <= 1) break;
    }
    x = combine(w);
  }
  out.x = x.squaredNorm() <= tol ? Eigen::Vector3d::Zero() : x;
  out.support = S;
  out.weights = w;
  return out;
}

}  // namespace shellmaps
