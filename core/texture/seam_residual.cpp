// Seam residuals against the symmetries of a square tiling (spec §10).
#include "core/texture/seam_residual.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <map>
#include <utility>

namespace shellmaps {

std::vector<SeamEdgeUV> seam_edges_of(const MatrixX3i& F, const MatrixX6d& UV) {
  std::vector<SeamEdgeUV> out;
  if (UV.rows() != F.rows()) return out;
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> sides;  // edge -> (face, corner of its first end)
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int a = F(f, c), b = F(f, (c + 1) % 3);
      sides[{std::min(a, b), std::max(a, b)}].push_back({static_cast<int>(f), c});
    }
  auto uv_of = [&](int f, int v) {
    for (int c = 0; c < 3; ++c)
      if (F(f, c) == v) return Eigen::Vector2d(UV(f, 2 * c), UV(f, 2 * c + 1));
    return Eigen::Vector2d(0, 0);
  };
  for (const auto& [edge, faces] : sides) {
    if (faces.size() != 2) continue;
    SeamEdgeUV e;
    e.face_a = faces[0].first;
    e.face_b = faces[1].first;
    e.v0 = edge.first;
    e.v1 = edge.second;
    e.a0 = uv_of(e.face_a, e.v0);
    e.a1 = uv_of(e.face_a, e.v1);
    e.b0 = uv_of(e.face_b, e.v0);
    e.b1 = uv_of(e.face_b, e.v1);
    if (e.a0 == e.b0 && e.a1 == e.b1) continue;  // inside one chart
    out.push_back(e);
  }
  return out;
}

double seam_edge_residual(const SeamEdgeUV& e, double tile, int* k_out) {
  using C = std::complex<double>;
  const C a0(e.a0.x(), e.a0.y()), a1(e.a1.x(), e.a1.y()), b0(e.b0.x(), e.b0.y()), b1(e.b1.x(), e.b1.y());
  int k = 0;
  if (std::abs(a1 - a0) > 0 && std::abs(b1 - b0) > 0) {
    const double turn = std::arg((b1 - b0) / (a1 - a0)) / (M_PI / 2);
    k = ((static_cast<int>(std::lround(turn)) % 4) + 4) % 4;
  }
  const C r = k == 0 ? C(1, 0) : k == 1 ? C(0, 1) : k == 2 ? C(-1, 0) : C(0, -1);
  const C d0 = b0 - r * a0, d1 = b1 - r * a1, mean = 0.5 * (d0 + d1) / tile;
  const C lattice(std::round(mean.real()), std::round(mean.imag()));
  if (k_out) *k_out = k;
  return std::max(std::abs(d0 / tile - lattice), std::abs(d1 / tile - lattice));
}

SeamResidual seam_residual(const MatrixX3i& F, const MatrixX6d& UV, double tile) {
  SeamResidual r;
  if (!(tile > 0)) return r;
  for (const SeamEdgeUV& e : seam_edges_of(F, UV)) {
    const double x = seam_edge_residual(e, tile);
    r.per_edge.push_back(x);
    r.max = std::max(r.max, x);
    r.mean += x;
  }
  r.seam_edges = static_cast<int>(r.per_edge.size());
  if (r.seam_edges > 0) r.mean /= r.seam_edges;
  return r;
}

}  // namespace shellmaps
