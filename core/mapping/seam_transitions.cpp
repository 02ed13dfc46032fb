// Seam transitions between texture charts (spec §10).
#include "core/mapping/seam_transitions.h"

#include <algorithm>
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

double segment_distance2(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).squaredNorm();
}

}  // namespace

Eigen::Vector2d SeamEdge::apply(const Eigen::Vector2d& p) const {
  std::complex<double> z = complex_of(p);
  if (mirror) z = std::conj(z);
  const std::complex<double> w = offset + factor * z;
  return {w.real(), w.imag()};
}

int SeamTransitions::nearest_edge(int chart, const Eigen::Vector2d& p) const {
  if (chart < 0 || chart >= charts()) return -1;
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  const auto& list = edges[static_cast<size_t>(chart)];
  // Ties (a point as near to a seam as to the boundary it meets) go to the seam.
  for (size_t e = 0; e < list.size(); ++e) {
    const double d = segment_distance2(p, list[e].a, list[e].b), tol = 1e-12 * (1 + best_d);
    const bool tie_to_seam = best >= 0 && d <= best_d + tol && list[e].to_chart >= 0 &&
                             list[static_cast<size_t>(best)].to_chart < 0;
    if (d < best_d - tol || tie_to_seam || best < 0) {
      best_d = std::min(d, best_d);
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
  for (int t = 0; t < s.num_tets(); ++t) {
    const int f = face_of_tet(s, t);
    r.chart_of_tet[t] = f >= 0 && f < F ? chart[f] : -1;
  }
  r.edges.resize(static_cast<size_t>(chart.maxCoeff()) + 1);
  const BaseFaceUVs fuv = base_face_uvs(s);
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
        r.edges[static_cast<size_t>(chart[f])].push_back(e);
      }
      continue;
    }
    for (int side = 0; side < 2; ++side) {
      const int f = faces[side], g = faces[1 - side];
      const Eigen::Vector2d a0 = fuv.uv_of(f, v0), a1 = fuv.uv_of(f, v1);
      const Eigen::Vector2d b0 = fuv.uv_of(g, v0), b1 = fuv.uv_of(g, v1);
      if (a0 == b0 && a1 == b1) continue;  // an interior edge of one chart
      SeamEdge e;
      e.a = a0;
      e.b = a1;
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
    }
  }
  return r;
}

}  // namespace shellmaps
