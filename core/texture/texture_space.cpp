#include "core/texture/texture_space.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/shell/detached_prisms.h"
#include "core/texture/lscm.h"
#include "core/texture/texture_atlas.h"
#include "core/mesh/uv_charts.h"
#include "core/mesh/vertex_normals.h"

namespace shellmaps {

double uv_scale(const TriMesh& mesh) {
  if (!mesh.has_uv()) return 0.0;
  double a_uv = 0, a_3d = 0;
  const Eigen::VectorXd area = face_areas(mesh);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    a_uv += std::abs(signed_uv_area(mesh, f));
    a_3d += area[f];
  }
  if (!(a_3d > 0) || !(a_uv > 0)) return 0.0;
  return std::sqrt(a_uv / a_3d);  // spec §1
}

Status base_texture_uv(const TriMesh& mesh, TextureSpaceKind kind, MatrixX6d& uv) {
  // A single conformal chart (core/texture/lscm.h) or a multi-chart atlas (core/texture/texture_atlas.h).
  auto named = [](Status s, const char* name) {
    if (!s.ok()) s.message = std::string("texture space '") + name + "': " + s.message;
    return s;
  };
  if (kind == TextureSpaceKind::LSCM) {
    LSCMResult chart = lscm(mesh);
    if (chart.status.ok()) uv = std::move(chart.uv);
    return named(chart.status, "lscm");
  }
  if (kind == TextureSpaceKind::Atlas) {
    TextureAtlas atlas = compute_texture_atlas(mesh);
    if (atlas.status.ok()) uv = std::move(atlas.uv);
    return named(atlas.status, "atlas");
  }
  return Status::Error(StatusCode::InvalidArgument, "only texture spaces 'lscm' and 'atlas' make their own UVs");
}

Status texture_corners(const TriMesh& mesh, const Eigen::VectorXd& h, double height, int layers,
                       TextureSpaceKind kind, const MatrixX4i& T, const Eigen::VectorXi& prism_id, TextureCorners& out) {
  const int n = mesh.num_vertices();
  if (kind == TextureSpaceKind::Intrinsic) {
    out.corners = detached_tet_corners(mesh, face_normals(mesh), h, layers, T, prism_id);  // spec §1, §3.1
    out.orientation = Eigen::VectorXi::Ones(T.rows());
    return Status::Success();
  }
  if (kind == TextureSpaceKind::LSCM || kind == TextureSpaceKind::Atlas) {
    TriMesh with_uv = mesh;
    const Status made = base_texture_uv(mesh, kind, with_uv.UV);
    if (!made.ok()) return made;
    return texture_corners(with_uv, h, height, layers, TextureSpaceKind::UV, T, prism_id, out);
  }
  if (!mesh.has_uv())
    return Status::Error(StatusCode::InvalidArgument, "texture space 'uv' needs per-corner texture coordinates");
  // Degenerate UV triangles make the stretch of their tets infinite (spec §6): refuse them,
  // naming the faces (the rule of core/mesh/mesh_checks.h: twice the UV area at most 1e-12 of the
  // squared longest UV edge, or not finite).
  std::vector<int> degenerate;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector2d p0(mesh.UV(f, 0), mesh.UV(f, 1)), p1(mesh.UV(f, 2), mesh.UV(f, 3)),
        p2(mesh.UV(f, 4), mesh.UV(f, 5));
    const double a2 = 2.0 * signed_uv_area(mesh, f);
    const double longest = std::max({(p1 - p0).squaredNorm(), (p2 - p1).squaredNorm(), (p0 - p2).squaredNorm()});
    if (!(std::abs(a2) > 1e-12 * longest) || !std::isfinite(a2)) degenerate.push_back(f);
  }
  if (!degenerate.empty()) {
    std::string list;
    for (size_t j = 0; j < degenerate.size() && j < 10; ++j) list += (j ? ", " : "") + std::to_string(degenerate[j]);
    if (degenerate.size() > 10) list += ", ...";
    return Status::Error(StatusCode::InvalidArgument,
                         "texture space 'uv': " + std::to_string(degenerate.size()) +
                             " degenerate UV triangle(s) (zero UV area, infinite stretch): face " + list +
                             "; fix the UVs or use --texture lscm / intrinsic")
        .at_face(degenerate[0]);
  }
  const double sigma = uv_scale(mesh);
  if (!(sigma > 0) || !std::isfinite(sigma))
    return Status::Error(StatusCode::InvalidArgument, "texture space 'uv': the texture coordinates have zero area");
  const double H = height * sigma;  // spec §1: H = h sigma
  const UVCharts charts = compute_uv_charts(mesh);
  out.corners.resize(T.rows(), 12);
  out.orientation.resize(T.rows());
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    const int f = prism_id[t];
    for (int q = 0; q < 4; ++q) {
      const int g = T(t, q), l = g / n, i = g % n;
      int c = 0;
      while (c < 2 && mesh.F(f, c) != i) ++c;
      out.corners(t, 3 * q + 0) = mesh.UV(f, 2 * c);
      out.corners(t, 3 * q + 1) = mesh.UV(f, 2 * c + 1);
      out.corners(t, 3 * q + 2) = static_cast<double>(l) * H / layers;  // w_l = (l / k) H
    }
    int sign = 1;
    if (charts.face_chart.size() == mesh.num_faces()) {
      const int ch = charts.face_chart[f];
      if (ch >= 0 && ch < static_cast<int>(charts.chart_sign.size())) sign = charts.chart_sign[ch];
    }
    out.orientation[t] = sign < 0 ? -1 : 1;
  }
  return Status::Success();
}

}  // namespace shellmaps
