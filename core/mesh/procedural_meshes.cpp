#include "core/mesh/procedural_meshes.h"

#include "core/mesh/marching_cubes.h"

#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace shellmaps {

namespace {

TriMesh from_lists(const std::vector<Eigen::Vector3d>& v, const std::vector<Eigen::Vector3i>& f) {
  TriMesh m;
  m.V.resize(static_cast<Eigen::Index>(v.size()), 3);
  m.F.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (size_t i = 0; i < v.size(); ++i) m.V.row(i) = v[i].transpose();
  for (size_t i = 0; i < f.size(); ++i) m.F.row(i) = f[i].transpose();
  return m;
}

}  // namespace

TriMesh make_icosphere(int subdivisions, double radius) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                    {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                    {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Eigen::Vector3i> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& p : v) p.normalize();
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> midpoint;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      const int id = static_cast<int>(v.size()) - 1;
      midpoint.emplace(key, id);
      return id;
    };
    std::vector<Eigen::Vector3i> next;
    next.reserve(f.size() * 4);
    for (const auto& tri : f) {
      const int a = tri[0], b = tri[1], c = tri[2];
      const int ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      next.push_back({a, ab, ca});
      next.push_back({b, bc, ab});
      next.push_back({c, ca, bc});
      next.push_back({ab, bc, ca});
    }
    f.swap(next);
  }
  for (auto& p : v) p *= radius;
  return from_lists(v, f);
}

TriMesh make_torus(double R, double r, int nu, int nv) {
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> f;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < nu; ++i) {
    const double u = 2 * pi * i / nu;
    for (int j = 0; j < nv; ++j) {
      const double w = 2 * pi * j / nv;
      v.emplace_back((R + r * std::cos(w)) * std::cos(u), (R + r * std::cos(w)) * std::sin(u), r * std::sin(w));
    }
  }
  auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      // Outward: (d/du) x (d/dw) points away from the tube's centre line.
      f.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      f.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return from_lists(v, f);
}

TriMesh make_torus_knot(double r, int along, int around) {
  const double pi = std::acos(-1.0);
  const auto curve = [](double t) {
    return Eigen::Vector3d((2 + std::cos(3 * t)) * std::cos(2 * t), (2 + std::cos(3 * t)) * std::sin(2 * t),
                           -std::sin(3 * t));
  };
  const auto tangent = [&](double t) { return (curve(t + 1e-5) - curve(t - 1e-5)).normalized(); };
  // Parallel transport of a normal along the curve: remove its tangential part ring by ring.
  std::vector<Eigen::Vector3d> centre(along), normal(along), binormal(along);
  Eigen::Vector3d n = tangent(0).cross(Eigen::Vector3d::UnitZ()).normalized();
  for (int i = 0; i < along; ++i) {
    const double t = 2 * pi * i / along;
    const Eigen::Vector3d T = tangent(t);
    n = (n - n.dot(T) * T).normalized();
    centre[i] = curve(t);
    normal[i] = n;
    binormal[i] = T.cross(n);
  }
  // The frame comes back turned by some angle: undo it evenly along the tube.
  const Eigen::Vector3d T0 = tangent(0);
  const Eigen::Vector3d back = (n - n.dot(T0) * T0).normalized();
  const double twist = std::atan2(back.dot(binormal[0]), back.dot(normal[0]));
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> f;
  for (int i = 0; i < along; ++i)
    for (int j = 0; j < around; ++j) {
      const double a = 2 * pi * j / around - twist * i / along;
      v.push_back(centre[i] + r * (std::cos(a) * normal[i] + std::sin(a) * binormal[i]));
    }
  auto id = [&](int i, int j) { return (i % along) * around + j % around; };
  for (int i = 0; i < along; ++i)
    for (int j = 0; j < around; ++j) {
      // Outward: (d/d angle) x (d/dt) points away from the centre line.
      f.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
      f.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
    }
  return from_lists(v, f);
}

TriMesh make_planar_patch(int nx, int ny, double sx, double sy) {
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> f;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) v.emplace_back(sx * i / nx, sy * j / ny, 0.0);
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      f.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      f.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  TriMesh m = from_lists(v, f);
  m.UV.resize(m.num_faces(), 6);
  for (int t = 0; t < m.num_faces(); ++t)
    for (int c = 0; c < 3; ++c) {
      m.UV(t, 2 * c) = m.V(m.F(t, c), 0) / sx;
      m.UV(t, 2 * c + 1) = m.V(m.F(t, c), 1) / sy;
    }
  return m;
}

TriMesh make_bumpy_sphere(int subdivisions, double amplitude, double frequency, double radius) {
  TriMesh m = make_icosphere(subdivisions, 1.0);
  for (int v = 0; v < m.num_vertices(); ++v) {
    const Eigen::Vector3d p = m.V.row(v);
    const double bump = std::sin(frequency * p[0]) * std::sin(frequency * p[1]) * std::sin(frequency * p[2]);
    m.V.row(v) = radius * (1.0 + amplitude * bump) * p.transpose();
  }
  return m;
}

TriMesh make_implicit_blob(int resolution) {
  struct Ball {
    Eigen::Vector3d c;
    double r;
  };
  const std::vector<Ball> balls = {{{0.0, 0.0, 0.0}, 1.0},
                                   {{1.15, 0.15, 0.1}, 0.62},
                                   {{-0.55, 0.95, 0.25}, 0.55},
                                   {{-0.35, -0.6, 0.95}, 0.5}};
  const double iso = std::exp(-1.0);  // one ball alone would give the sphere of radius r
  auto field = [&](const Eigen::Vector3d& x) {
    double s = 0;
    for (const auto& b : balls) s += std::exp(-(x - b.c).squaredNorm() / (b.r * b.r));
    return iso - s;
  };
  // A box with a margin; the grid corner is offset by an irrational fraction so that no
  // sample lands on a symmetry plane of the field.
  const Eigen::Vector3d lo(-1.6 - 0.0137, -1.6 - 0.0291, -1.4 - 0.0173), hi(2.2, 2.0, 1.9);
  return marching_cubes(field, lo, hi, resolution);
}

TriMesh make_u_channel(double gap, double depth, double length, int arc, int wall, int along) {
  arc = std::max(arc, 2);
  wall = std::max(wall, 1);
  along = std::max(along, 1);
  const double pi = std::acos(-1.0);
  const double rad = gap / 2;
  // The cross-section polyline from the top of the left wall, down, around the bottom,
  // up to the top of the right wall.
  std::vector<Eigen::Vector2d> section;  // (x, z)
  for (int i = 0; i < wall; ++i) section.emplace_back(-rad, depth - depth * i / wall);
  for (int i = 0; i <= arc; ++i) {
    const double a = pi + pi * i / arc;  // from angle pi (left) through 3pi/2 (bottom) to 2pi (right)
    section.emplace_back(rad * std::cos(a), rad * std::sin(a));
  }
  for (int i = 1; i <= wall; ++i) section.emplace_back(rad, depth * i / wall);
  const int ns = static_cast<int>(section.size());
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> f;
  for (int j = 0; j <= along; ++j)
    for (int i = 0; i < ns; ++i) v.emplace_back(section[i][0], length * j / along, section[i][1]);
  auto id = [&](int i, int j) { return j * ns + i; };
  for (int j = 0; j < along; ++j)
    for (int i = 0; i + 1 < ns; ++i) {
      // The section runs along t (down the left wall first); (d/dt) x (d/dy) points into
      // the channel: on the left wall t = -z and (0,0,-1) x (0,1,0) = (+1,0,0).
      f.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      f.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return from_lists(v, f);
}

std::vector<std::string> named_meshes() {
  return {"icosphere", "torus", "bumpy-sphere", "blob", "plane", "u-channel"};
}

TriMesh make_named_mesh(const std::string& name, Status* status) {
  if (status) *status = Status::Success();
  if (name == "icosphere") return make_icosphere(3);
  if (name == "torus") return make_torus(1.0, 0.35, 64, 32);
  if (name == "bumpy-sphere") return make_bumpy_sphere();
  if (name == "blob") return make_implicit_blob();
  if (name == "plane") return make_planar_patch(32, 32);
  if (name == "u-channel") return make_u_channel();
  if (status) {
    std::string known;
    for (const auto& n : named_meshes()) known += (known.empty() ? "" : ", ") + n;
    *status = Status::Error(StatusCode::InvalidArgument, "unknown mesh name '" + name + "' (known: " + known + ")");
  }
  return {};
}

}  // namespace shellmaps
