// Geometric textures: tiling over the UV domain and subdivision (spec §8).
#include "core/mapping/geometric_texture.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace shellmaps {

TextureDomain texture_domain(const MatrixX12d& tc) {
  TextureDomain d;
  if (tc.rows() == 0) return d;
  for (int k = 0; k < 3; ++k) {
    d.lo[k] = std::min({tc.col(k).minCoeff(), tc.col(3 + k).minCoeff(), tc.col(6 + k).minCoeff(),
                        tc.col(9 + k).minCoeff()});
    d.hi[k] = std::max({tc.col(k).maxCoeff(), tc.col(3 + k).maxCoeff(), tc.col(6 + k).maxCoeff(),
                        tc.col(9 + k).maxCoeff()});
  }
  return d;
}

double median_texture_edge(const MatrixX12d& tc) {
  std::vector<double> len;
  len.reserve(static_cast<size_t>(tc.rows()));
  for (Eigen::Index t = 0; t < tc.rows(); ++t) {
    double shortest = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        shortest = std::min(shortest, (tc.block<1, 3>(t, 3 * a) - tc.block<1, 3>(t, 3 * b)).norm());
    len.push_back(shortest);
  }
  if (len.empty()) return 0;
  std::nth_element(len.begin(), len.begin() + len.size() / 2, len.end());
  return len[len.size() / 2];
}

GeometricTexture tile_geometric_texture(const MatrixX3d& V, const MatrixX3i& F, const TilingOptions& o) {
  GeometricTexture g;
  const TextureDomain& d = o.domain;
  const double S = o.tile_size;
  if (!(S >= 0) || !std::isfinite(S)) {
    g.status = Status::Error(StatusCode::InvalidArgument, "tile size must be >= 0, got " + std::to_string(S));
    return g;
  }
  if (!d.lo.allFinite() || !d.hi.allFinite() || !(d.hi[0] > d.lo[0]) || !(d.hi[1] > d.lo[1]) || !(d.hi[2] >= d.lo[2])) {
    g.status = Status::Error(StatusCode::InvalidArgument, "the texture domain is empty or not finite");
    return g;
  }
  const int n = static_cast<int>(V.rows());
  for (int f = 0; f < F.rows(); ++f)
    for (int j = 0; j < 3; ++j)
      if (F(f, j) < 0 || F(f, j) >= n) {
        g.status = Status::Error(StatusCode::InvalidArgument, "tile face " + std::to_string(f) + " has vertex index " +
                                                                  std::to_string(F(f, j)) + " out of range [0, " +
                                                                  std::to_string(n) + ")")
                       .at_face(f);
        return g;
      }
  for (int i = 0; i < n; ++i)
    if (!V.row(i).allFinite()) {
      g.status = Status::Error(StatusCode::InvalidArgument, "tile vertex " + std::to_string(i) + " is not finite")
                     .at_vertex(i);
      return g;
    }
  if (n == 0) return g;  // an empty tile: nothing to lay out
  // Copies: i in [floor(u_lo / S), ceil(u_hi / S)), the same for v.
  long long i0 = 0, j0 = 0, nu = 1, nv = 1;
  if (S > 0) {
    const double fi0 = std::floor(d.lo[0] / S), fj0 = std::floor(d.lo[1] / S);
    const double cu = std::ceil(d.hi[0] / S) - fi0, cv = std::ceil(d.hi[1] / S) - fj0;
    if (!(cu * cv <= static_cast<double>(o.max_copies))) {
      g.status = Status::Error(StatusCode::InvalidArgument,
                               "tile size " + std::to_string(S) + " would need more than " +
                                   std::to_string(o.max_copies) + " copies over the UV domain");
      return g;
    }
    i0 = static_cast<long long>(fi0);
    j0 = static_cast<long long>(fj0);
    nu = std::max(1LL, static_cast<long long>(cu));
    nv = std::max(1LL, static_cast<long long>(cv));
  }
  g.copies_u = static_cast<int>(nu);
  g.copies_v = static_cast<int>(nv);
  const long long copies = nu * nv;
  if (copies * std::max<long long>(F.rows(), 1) > o.max_triangles || copies * n > o.max_triangles) {
    g.status = Status::Error(StatusCode::InvalidArgument, "the tiled texture would exceed " +
                                                              std::to_string(o.max_triangles) + " elements");
    return g;
  }
  MatrixX3d TV(copies * n, 3);
  MatrixX3i TF(copies * F.rows(), 3);
  const double H = d.hi[2] - d.lo[2];
  for (long long c = 0; c < copies; ++c) {
    const long long ci = c % nu, cj = c / nu;
    for (int i = 0; i < n; ++i) {
      double u, v;
      if (S > 0) {
        u = S * (static_cast<double>(i0 + ci) + V(i, 0));
        v = S * (static_cast<double>(j0 + cj) + V(i, 1));
      } else {
        u = d.lo[0] + V(i, 0) * (d.hi[0] - d.lo[0]);
        v = d.lo[1] + V(i, 1) * (d.hi[1] - d.lo[1]);
      }
      TV.row(c * n + i) << u, v, d.lo[2] + V(i, 2) * H;
    }
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      TF.row(c * F.rows() + f) = F.row(f).array() + static_cast<int>(c * n);
  }
  // Tile-vertex origin of each tiled vertex, then through the subdivision.
  auto tile_vertex = [n](int tiled) { return tiled % n; };
  if (o.edge_tolerance > 0 && TF.rows() > 0) {
    SubdividedMesh s = subdivide_long_edges(TV, TF, o.edge_tolerance, o.max_triangles);
    if (!s.status.ok()) {
      g.status = s.status;
      return g;
    }
    g.V = std::move(s.V);
    g.F = std::move(s.F);
    g.origin = std::move(s.origin);
    g.face_origin = std::move(s.face_origin);
  } else {
    if (!(o.edge_tolerance >= 0) || !std::isfinite(o.edge_tolerance)) {
      g.status = Status::Error(StatusCode::InvalidArgument,
                               "edge tolerance must be >= 0, got " + std::to_string(o.edge_tolerance));
      return g;
    }
    g.V = std::move(TV);
    g.F = std::move(TF);
    g.face_origin.resize(g.F.rows());
    for (Eigen::Index f = 0; f < g.F.rows(); ++f) g.face_origin[f] = static_cast<int>(f);
    const Eigen::Index nv_out = g.V.rows();
    g.origin.ids = MatrixX3i::Constant(nv_out, 3, -1);
    g.origin.weights = RowMatrix<double, 3>::Zero(nv_out, 3);
    g.origin.nearest.resize(nv_out);
    for (Eigen::Index i = 0; i < nv_out; ++i) {
      g.origin.ids(i, 0) = static_cast<int>(i);
      g.origin.weights(i, 0) = 1.0;
      g.origin.nearest[i] = static_cast<int>(i);
    }
  }
  // Ids so far are tiled vertices (copy c, tile vertex i) = c n + i and tiled faces c F + f;
  // report tile vertices and tile faces.
  if (F.rows() > 0)
    for (Eigen::Index f = 0; f < g.face_origin.size(); ++f) g.face_origin[f] %= static_cast<int>(F.rows());
  g.copy.resize(g.V.rows());
  for (Eigen::Index i = 0; i < g.V.rows(); ++i) {
    g.copy[i] = g.origin.nearest[i] / std::max(n, 1);
    for (int k = 0; k < 3; ++k)
      if (g.origin.ids(i, k) >= 0) g.origin.ids(i, k) = tile_vertex(g.origin.ids(i, k));
    g.origin.nearest[i] = tile_vertex(g.origin.nearest[i]);
  }
  return g;
}

}  // namespace shellmaps
