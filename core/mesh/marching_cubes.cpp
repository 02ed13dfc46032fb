#include "core/mesh/marching_cubes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>

namespace shellmaps {

TriMesh marching_cubes(const ScalarField& f, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int resolution) {
  TriMesh out;
  const Eigen::Vector3d size = hi - lo;
  if (resolution < 1 || !(size.minCoeff() > 0)) return out;
  const double h = size.maxCoeff() / resolution;
  const int nx = std::max(1, static_cast<int>(std::ceil(size[0] / h))), ny = std::max(1, static_cast<int>(std::ceil(size[1] / h))),
            nz = std::max(1, static_cast<int>(std::ceil(size[2] / h)));
  const int px = nx + 1, py = ny + 1, pz = nz + 1;
  auto gid = [&](int i, int j, int k) { return (static_cast<std::int64_t>(k) * py + j) * px + i; };
  auto point = [&](std::int64_t g) {
    const int i = static_cast<int>(g % px), j = static_cast<int>((g / px) % py), k = static_cast<int>(g / (px * py));
    return Eigen::Vector3d(lo[0] + i * h, lo[1] + j * h, lo[2] + k * h);
  };
  std::vector<double> value(static_cast<size_t>(px) * py * pz);
  for (std::int64_t g = 0; g < static_cast<std::int64_t>(value.size()); ++g) {
    double v = f(point(g));
    if (v == 0.0 || !std::isfinite(v)) v = std::isnan(v) ? 1.0 : (v == 0.0 ? 1e-300 : v);  // 0 counts as outside
    value[g] = v;
  }

  std::vector<Eigen::Vector3d> verts;
  std::vector<Eigen::Vector3i> faces;
  std::unordered_map<std::uint64_t, int> cut;  // grid edge -> surface vertex
  auto cut_vertex = [&](std::int64_t a, std::int64_t b) {
    const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint64_t>(std::max(a, b));
    auto it = cut.find(key);
    if (it != cut.end()) return it->second;
    const double fa = value[a], fb = value[b];
    const double t = std::clamp(fa / (fa - fb), 1e-3, 1.0 - 1e-3);
    verts.push_back((1.0 - t) * point(a) + t * point(b));
    const int id = static_cast<int>(verts.size()) - 1;
    cut.emplace(key, id);
    return id;
  };
  // Emits triangle (p, q, r) turned so that its normal points from `in_c` to `out_c`.
  auto emit = [&](int p, int q, int r, const Eigen::Vector3d& in_c, const Eigen::Vector3d& out_c) {
    const Eigen::Vector3d nrm = (verts[q] - verts[p]).cross(verts[r] - verts[p]);
    if (nrm.dot(out_c - in_c) >= 0)
      faces.push_back({p, q, r});
    else
      faces.push_back({p, r, q});
  };

  static const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (const auto& p : perms) {
          // Tet: walk from the cube's lowest corner to its highest along axes p[0], p[1], p[2].
          std::array<int, 3> c{i, j, k};
          std::array<std::int64_t, 4> t;
          t[0] = gid(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[p[s]];
            t[s + 1] = gid(c[0], c[1], c[2]);
          }
          std::array<std::int64_t, 4> in, outv;
          int ni = 0, no = 0;
          for (auto g : t) (value[g] < 0 ? in[ni++] : outv[no++]) = g;
          if (ni == 0 || no == 0) continue;
          Eigen::Vector3d in_c = Eigen::Vector3d::Zero(), out_c = Eigen::Vector3d::Zero();
          for (int s = 0; s < ni; ++s) in_c += point(in[s]) / ni;
          for (int s = 0; s < no; ++s) out_c += point(outv[s]) / no;
          if (ni == 1 || no == 1) {
            const bool lone_in = ni == 1;
            const std::int64_t lone = lone_in ? in[0] : outv[0];
            const auto& others = lone_in ? outv : in;
            emit(cut_vertex(lone, others[0]), cut_vertex(lone, others[1]), cut_vertex(lone, others[2]), in_c, out_c);
          } else {
            // Quad around the tet: (i0,o0) (i0,o1) (i1,o1) (i1,o0).
            const int q0 = cut_vertex(in[0], outv[0]), q1 = cut_vertex(in[0], outv[1]),
                      q2 = cut_vertex(in[1], outv[1]), q3 = cut_vertex(in[1], outv[0]);
            emit(q0, q1, q2, in_c, out_c);
            emit(q0, q2, q3, in_c, out_c);
          }
        }

  out.V.resize(static_cast<Eigen::Index>(verts.size()), 3);
  out.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t v = 0; v < verts.size(); ++v) out.V.row(static_cast<Eigen::Index>(v)) = verts[v].transpose();
  for (size_t t = 0; t < faces.size(); ++t) out.F.row(static_cast<Eigen::Index>(t)) = faces[t].transpose();
  return out;
}

}  // namespace shellmaps
