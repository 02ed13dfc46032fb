// Seam transitions between texture charts (spec §10).
#include "core/mapping/seam_transitions.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "core/texture/texture_charts.h"
#include "core/shell/face_of_tet.h"

namespace shellmaps {
namespace {

std::complex<double> complex_of(const Eigen::Vector2d& p) { return {p.x(), p.y()}; }

double signed_uv_area(const std::array<Eigen::Vector2d, 3>& uv) {
  const Eigen::Vector2d e1 = uv[1] - uv[0], e2 = uv[2] - uv[0];
  return 0.5 * (e1.x() * e2.y() - e1.y() * e2.x());
}

// The squared distance from p to the segment ab, and the angle at the segment's endpoint
// nearest to p's projection between the segment and p (0 when p lies along it).
struct EdgeDistance {
  double d2 = 0, angle = 0;
};
EdgeDistance edge_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  EdgeDistance r;
  r.d2 = (p - (a + s * ab)).squaredNorm();
  const Eigen::Vector2d corner = s < 0.5 ? a : b, along = s < 0.5 ? ab : Eigen::Vector2d(-ab), to_p = p - corner;
  const double cross = along.x() * to_p.y() - along.y() * to_p.x();
  r.angle = std::atan2(std::abs(cross), along.dot(to_p));
  return r;
}

}  // namespace

Eigen::Vector2d SeamEdge::apply(const Eigen::Vector2d& p) const {
  std::complex<double> z = complex_of(p);
  if (mirror) z = std::conj(z);
  const std::complex<double> w = offset + factor * z;
  return {w.real(), w.imag()};
}

int SeamTransitions::nearest_edge(int chart, const Eigen::Vector2d& p, int except) const {
  if (chart < 0 || chart >= charts()) return -1;
  int best = -1;
  EdgeDistance best_d;
  const auto& list = edges[static_cast<size_t>(chart)];
  for (size_t e = 0; e < list.size(); ++e) {
    if (static_cast<int>(e) == except) continue;
    const EdgeDistance d = edge_distance(p, list[e].a, list[e].b);
    bool better = best < 0;
    if (!better) {
      const double tol = 1e-12 * (1 + best_d.d2);
      const bool seam = list[e].to_chart >= 0, best_seam = list[static_cast<size_t>(best)].to_chart >= 0;
      if (d.d2 < best_d.d2 - tol) better = true;
      else if (d.d2 <= best_d.d2 + tol)  // a tie: the seam over the boundary, then the nearer angle
        better = seam != best_seam ? seam : d.angle < best_d.angle;
    }
    if (better) {
      best_d = d;
      best = static_cast<int>(e);
    }
  }
  return best;
}

SeamTransitions seam_transitions(const Shell& s) {
  SeamTransitions r;
  const Eigen::VectorXi chart = texture_charts(s);
  if (chart.size() == 0) return r;
  const int F = s.base_faces;
  r.chart_of_tet.resize(s.num_tets());
  r.face_of_tet.resize(s.num_tets());
  for (int t = 0; t < s.num_tets(); ++t) {
    const int f = face_of_tet(s, t);
    r.face_of_tet[t] = f >= 0 && f < F ? f : -1;
    r.chart_of_tet[t] = f >= 0 && f < F ? chart[f] : -1;
  }
  r.edges.resize(static_cast<size_t>(chart.maxCoeff()) + 1);
  const BaseFaceUVs fuv = base_face_uvs(s);
  r.face_vertices = fuv.verts;
  std::map<std::pair<int, int>, std::vector<int>> edge_faces;
  for (int f = 0; f < F; ++f)
    for (int q = 0; q < 3; ++q) {
      const int a = fuv.verts[f][q], b = fuv.verts[f][(q + 1) % 3];
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  for (const auto& [edge, faces] : edge_faces) {
    const int v0 = edge.first, v1 = edge.second;
    if (faces.size() != 2) {
      for (int f : faces) {
        SeamEdge e;
        e.a = fuv.uv_of(f, v0);
        e.b = fuv.uv_of(f, v1);
        e.va = v0;
        e.vb = v1;
        r.edges[static_cast<size_t>(chart[f])].push_back(e);
      }
      continue;
    }
    std::pair<int, int> slot[2] = {{-1, -1}, {-1, -1}};  // (chart, index) of each side's seam edge
    for (int side = 0; side < 2; ++side) {
      const int f = faces[side], g = faces[1 - side];
      const Eigen::Vector2d a0 = fuv.uv_of(f, v0), a1 = fuv.uv_of(f, v1);
      const Eigen::Vector2d b0 = fuv.uv_of(g, v0), b1 = fuv.uv_of(g, v1);
      if (a0 == b0 && a1 == b1) continue;  // an interior edge of one chart
      SeamEdge e;
      e.a = a0;
      e.b = a1;
      e.va = v0;
      e.vb = v1;
      e.to_chart = chart[g];
      // Mirrored against each other when the two faces' UV triangles wind oppositely.
      e.mirror = (signed_uv_area(fuv.uv[f]) > 0) != (signed_uv_area(fuv.uv[g]) > 0);
      std::complex<double> za0 = complex_of(a0), za1 = complex_of(a1);
      if (e.mirror) {
        za0 = std::conj(za0);
        za1 = std::conj(za1);
      }
      const std::complex<double> zb0 = complex_of(b0), zb1 = complex_of(b1);
      if (za1 == za0) {  // a degenerate UV edge: no transition, treat it as boundary
        e.to_chart = -1;
      } else {
        e.factor = (zb1 - zb0) / (za1 - za0);
        e.offset = zb0 - e.factor * za0;
      }
      r.edges[static_cast<size_t>(chart[f])].push_back(e);
      slot[side] = {chart[f], static_cast<int>(r.edges[static_cast<size_t>(chart[f])].size()) - 1};
    }
    if (slot[0].first >= 0 && slot[1].first >= 0) {  // both sides are seam edges: each other's twin
      r.edges[static_cast<size_t>(slot[0].first)][static_cast<size_t>(slot[0].second)].twin = slot[1].second;
      r.edges[static_cast<size_t>(slot[1].first)][static_cast<size_t>(slot[1].second)].twin = slot[0].second;
    }
  }
  return r;
}

}  // namespace shellmaps
