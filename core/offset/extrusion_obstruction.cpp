// The refusal message at a vertex without an extrusion direction, naming the obstruction.
#include "core/offset/extrusion_obstruction.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <Eigen/Dense>

namespace shellmaps {

int fan_winding(const TriMesh& mesh, int v, const std::vector<int>& faces, const Eigen::Vector3d& axis) {
  double total = 0;
  for (int f : faces) {
    int j = 0;
    while (mesh.F(f, j) != v) ++j;
    const Eigen::Vector3d p = mesh.V.row(v).transpose();
    Eigen::Vector3d a = mesh.V.row(mesh.F(f, (j + 1) % 3)).transpose() - p;
    Eigen::Vector3d b = mesh.V.row(mesh.F(f, (j + 2) % 3)).transpose() - p;
    a -= a.dot(axis) * axis;
    b -= b.dot(axis) * axis;
    total += std::atan2(axis.dot(a.cross(b)), a.dot(b));
  }
  return static_cast<int>(std::lround(total / (2 * 3.14159265358979323846)));
}

Status extrusion_obstruction(const TriMesh& mesh, const MatrixX3d& unit_normals, const std::vector<int>& faces,
                             const std::vector<int>& vertices) {
  const int v = vertices.front();
  int fa = faces.empty() ? -1 : faces.front(), fb = fa;
  double worst = 2;
  Eigen::Vector3d area_normal = Eigen::Vector3d::Zero();
  for (size_t a = 0; a < faces.size(); ++a) {
    const Eigen::Vector3d e1 = mesh.V.row(mesh.F(faces[a], 1)) - mesh.V.row(mesh.F(faces[a], 0));
    const Eigen::Vector3d e2 = mesh.V.row(mesh.F(faces[a], 2)) - mesh.V.row(mesh.F(faces[a], 0));
    area_normal += e1.cross(e2);
    for (size_t b = a + 1; b < faces.size(); ++b) {
      const double c = unit_normals.row(faces[a]).dot(unit_normals.row(faces[b]));
      if (c < worst) worst = c, fa = faces[a], fb = faces[b];
    }
  }
  const double degrees = std::acos(std::max(-1.0, std::min(1.0, worst))) * 180.0 / 3.14159265358979323846;
  const int winding =
      area_normal.norm() > 0 ? std::abs(fan_winding(mesh, v, faces, area_normal.normalized())) : 0;
  std::string others;
  for (size_t i = 1; i < vertices.size() && i < 10; ++i) others += (i > 1 ? ", " : "") + std::to_string(vertices[i]);
  if (vertices.size() > 10) others += ", ...";
  char text[160];
  std::snprintf(text, sizeof text, "(%.6g, %.6g, %.6g)", mesh.V(v, 0), mesh.V(v, 1), mesh.V(v, 2));
  const std::string where = std::string(text);
  std::snprintf(text, sizeof text, "%.1f", degrees);
  const std::string pair = "faces " + std::to_string(fa) + " and " + std::to_string(fb);
  std::string why;
  if (winding >= 2)
    why = "its fan of " + std::to_string(faces.size()) + " faces winds " + std::to_string(winding) +
          " times around it";
  else if (degrees >= 170.0)
    why = pair + " are nearly opposite (their normals are " + text + " degrees apart)";
  else
    why = "the normals of its " + std::to_string(faces.size()) +
          " faces span more than a hemisphere (the most opposite, " + pair + ", are " + text + " degrees apart)";
  return Status::Error(StatusCode::InvalidMesh,
                       "no valid shell exists at base vertex " + std::to_string(v) + " " + where +
                           ": no direction leaves all its faces on the same side: " + why +
                           (others.empty() ? std::string() : "; also at vertices " + others))
      .at_vertex(v)
      .at_face(fa);
}

}  // namespace shellmaps
