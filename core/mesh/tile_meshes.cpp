#include "core/mesh/tile_meshes.h"

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "core/mesh/procedural_meshes.h"

namespace shellmaps {

namespace {

const double kPi = 3.14159265358979323846;

// Appends mesh b to a (vertex indices shifted).
void append(TriMesh& a, const TriMesh& b) {
  const Eigen::Index nv = a.V.rows(), nf = a.F.rows();
  a.V.conservativeResize(nv + b.V.rows(), 3);
  a.F.conservativeResize(nf + b.F.rows(), 3);
  a.V.bottomRows(b.V.rows()) = b.V;
  a.F.bottomRows(b.F.rows()) = b.F.array() + static_cast<int>(nv);
}

TriMesh cone(const Eigen::Vector2d& c, double r, int segments) {
  TriMesh m;
  m.V.resize(segments + 2, 3);
  m.F.resize(2 * segments, 3);
  for (int s = 0; s < segments; ++s) {
    const double a = 2 * kPi * s / segments;
    m.V.row(s) << c.x() + r * std::cos(a), c.y() + r * std::sin(a), 0.0;
  }
  m.V.row(segments) << c.x(), c.y(), 1.0;      // apex
  m.V.row(segments + 1) << c.x(), c.y(), 0.0;  // base centre
  for (int s = 0; s < segments; ++s) {
    const int t = (s + 1) % segments;
    m.F.row(2 * s) << s, t, segments;           // side, counter-clockwise seen from outside
    m.F.row(2 * s + 1) << t, s, segments + 1;   // base, facing -w
  }
  return m;
}

// An open tube around the curve c(t), t in [0, 1], that runs along a horizontal axis (x or
// y) waving in w, `side` the horizontal unit vector across it. Its cross-sections lie in
// the planes t = const of that axis (so the rims at t = 0 and t = 1 lie in the box's faces
// and copies of the tile join), an ellipse of semi-axes r across and r / cos(slope) in w, so
// that the tube is about r thick across its own direction. `along` x `around` quads.
template <typename Curve>
TriMesh tube(Curve c, const Eigen::Vector3d& side, double r, int along, int around) {
  TriMesh m;
  m.V.resize((along + 1) * around, 3);
  m.F.resize(2 * along * around, 3);
  for (int i = 0; i <= along; ++i) {
    const double t = static_cast<double>(i) / along, dt = 1e-6;
    const Eigen::Vector3d p = c(t), T = (c(t + dt) - c(t - dt)).normalized();
    const double horizontal = std::hypot(T.x(), T.y());  // cos(slope)
    const Eigen::Vector3d N = side.cross(T).z() > 0 ? Eigen::Vector3d(0, 0, 1 / horizontal)
                                                    : Eigen::Vector3d(0, 0, -1 / horizontal);
    for (int j = 0; j < around; ++j) {
      const double a = 2 * kPi * j / around;
      m.V.row(i * around + j) = (p + r * (std::cos(a) * N + std::sin(a) * side)).transpose();
    }
  }
  // N points to the side of side x T, so (N, side, T) is right-handed like (side x T, side,
  // T): the triangle (a, b, b1), first edge round (towards `side`), second along T, faces
  // outward.
  int f = 0;
  for (int i = 0; i < along; ++i)
    for (int j = 0; j < around; ++j) {
      const int a = i * around + j, b = i * around + (j + 1) % around, a1 = a + around, b1 = b + around;
      m.F.row(f++) << a, b, b1;
      m.F.row(f++) << a, b1, a1;
    }
  return m;
}

}  // namespace

TriMesh make_spikes_tile(int segments) {
  TriMesh m;
  for (double x : {0.25, 0.75})
    for (double y : {0.25, 0.75}) append(m, cone({x, y}, 0.22, segments));
  return m;
}

TriMesh make_rings_tile(int nu, int nv) {
  TriMesh m = make_torus(0.31, 0.16, nu, nv);  // around z, the tile's w
  m.V.rowwise() += Eigen::RowVector3d(0.5, 0.5, 0.5);
  return m;
}

TriMesh make_scales_tile(int subdivisions) {
  const TriMesh unit = make_icosphere(subdivisions);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(30.0 * kPi / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d axes(0.26, 0.2, 0.12);
  TriMesh m;
  for (double x : {0.25, 0.75})
    for (double y : {0.25, 0.75}) {
      TriMesh s = unit;
      for (int i = 0; i < s.num_vertices(); ++i)
        s.V.row(i) = (R * unit.V.row(i).transpose().cwiseProduct(axes) + Eigen::Vector3d(x, y, 0.5)).transpose();
      append(m, s);
    }
  return m;
}

TriMesh make_weave_tile(int along, int around) {
  const double r = 0.09, A = 0.2;
  TriMesh m;
  for (int s = 0; s < 2; ++s) {
    const double at = 0.25 + 0.5 * s, sign = s == 0 ? 1.0 : -1.0;
    // Along u at v = at: over the v strands where sin > 0.
    append(m, tube([&](double t) { return Eigen::Vector3d(t, at, 0.5 + sign * A * std::sin(2 * kPi * t)); },
                   Eigen::Vector3d::UnitY(), r, along, around));
    // Along v at u = at: under where the u strands are over.
    append(m, tube([&](double t) { return Eigen::Vector3d(at, t, 0.5 - sign * A * std::sin(2 * kPi * t)); },
                   -Eigen::Vector3d::UnitX(), r, along, around));
  }
  return m;
}

std::vector<std::string> tile_meshes() { return {"tile-spikes", "tile-rings", "tile-scales", "tile-weave"}; }

TriMesh make_tile_mesh(const std::string& name, Status* status) {
  if (status) *status = Status::Success();
  if (name == "tile-spikes") return make_spikes_tile();
  if (name == "tile-rings") return make_rings_tile();
  if (name == "tile-scales") return make_scales_tile();
  if (name == "tile-weave") return make_weave_tile();
  if (status) {
    std::string known;
    for (const auto& n : tile_meshes()) known += (known.empty() ? "" : ", ") + n;
    *status = Status::Error(StatusCode::InvalidArgument, "unknown tile name '" + name + "' (known: " + known + ")");
  }
  return {};
}

}  // namespace shellmaps
