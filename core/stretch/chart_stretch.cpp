#include "core/stretch/chart_stretch.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace shellmaps {

ChartStretch compute_chart_stretch(const TriMesh& mesh) {
  ChartStretch r;
  if (!mesh.has_uv()) return r;
  const int F = mesh.num_faces();
  const double inf = std::numeric_limits<double>::infinity();
  r.face_l2.resize(F);
  r.face_linf.resize(F);
  r.area_3d.resize(F);
  r.area_2d.resize(F);
  double s3 = 0, s2 = 0, l2sq = 0, lmax = 0;
  for (int f = 0; f < F; ++f) {
    const Eigen::Vector3d q1 = mesh.V.row(mesh.F(f, 0)), q2 = mesh.V.row(mesh.F(f, 1)), q3 = mesh.V.row(mesh.F(f, 2));
    const double s_1 = mesh.UV(f, 0), t_1 = mesh.UV(f, 1), s_2 = mesh.UV(f, 2), t_2 = mesh.UV(f, 3),
                 s_3 = mesh.UV(f, 4), t_3 = mesh.UV(f, 5);
    const double a2 = 0.5 * ((s_2 - s_1) * (t_3 - t_1) - (s_3 - s_1) * (t_2 - t_1));
    const double a3 = 0.5 * (q2 - q1).cross(q3 - q1).norm();
    r.area_3d[f] = a3;
    r.area_2d[f] = a2;
    if (!(a2 > 0)) {
      r.face_l2[f] = r.face_linf[f] = inf;
      ++r.flipped;
      continue;
    }
    // Sander 2001, eq. in section 3: the partial derivatives of the affine map uv -> surface.
    const Eigen::Vector3d Ss = (q1 * (t_2 - t_3) + q2 * (t_3 - t_1) + q3 * (t_1 - t_2)) / (2 * a2);
    const Eigen::Vector3d St = (q1 * (s_3 - s_2) + q2 * (s_1 - s_3) + q3 * (s_2 - s_1)) / (2 * a2);
    const double a = Ss.dot(Ss), b = Ss.dot(St), c = St.dot(St);
    const double disc = std::sqrt((a - c) * (a - c) + 4 * b * b);
    r.face_l2[f] = std::sqrt(0.5 * (a + c));
    r.face_linf[f] = std::sqrt(0.5 * (a + c + disc));
    if (!(a3 > 0)) continue;
    s3 += a3;
    s2 += a2;
    l2sq += a3 * r.face_l2[f] * r.face_l2[f];
    lmax = std::max(lmax, r.face_linf[f]);
  }
  if (r.flipped > 0) {
    r.l2_raw = r.linf_raw = r.l2 = r.linf = inf;
    return r;
  }
  if (s3 > 0) {
    r.l2_raw = std::sqrt(l2sq / s3);
    r.linf_raw = lmax;
    const double norm = std::sqrt(s2 / s3);
    r.l2 = r.l2_raw * norm;
    r.linf = r.linf_raw * norm;
  }
  return r;
}

}  // namespace shellmaps
