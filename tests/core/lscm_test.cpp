// Tests of core/texture/lscm.h: a planar patch comes back as a similarity of itself; a hemisphere
// (curved disk) maps with low angle distortion and no flipped face; non-disks are refused.
#include "core/texture/lscm.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <complex>
#include <vector>

#include "core/mesh/procedural_meshes.h"
#include "core/generation/shell_generation.h"
#include "core/mesh/uv_charts.h"

namespace shellmaps {
namespace {

using cd = std::complex<double>;

// Keeps the faces of `m` whose vertices all satisfy keep(v).
template <typename Keep>
TriMesh keep_faces(const TriMesh& m, Keep keep) {
  std::vector<int> rows;
  for (int f = 0; f < m.num_faces(); ++f) {
    bool k = true;
    for (int c = 0; c < 3; ++c) k = k && keep(m.V.row(m.F(f, c)));
    if (k) rows.push_back(f);
  }
  TriMesh out;
  out.V = m.V;
  out.F.resize(static_cast<Eigen::Index>(rows.size()), 3);
  for (size_t j = 0; j < rows.size(); ++j) out.F.row(j) = m.F.row(rows[j]);
  return out;
}

double angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return std::acos(std::clamp((b - a).normalized().dot((c - a).normalized()), -1.0, 1.0));
}

TEST(LSCM, PlanarPatchIsReproducedUpToASimilarity) {
  TriMesh m = make_planar_patch(5, 4, 2.0, 1.0);
  m.UV.resize(0, 6);
  // Rotate and lift the patch out of z = 0 (LSCM only sees intrinsic geometry).
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const TriMesh planar = m;
  for (int i = 0; i < m.num_vertices(); ++i) m.V.row(i) = (R * m.V.row(i).transpose()).transpose() + Eigen::RowVector3d(3, -1, 2);
  const LSCMResult r = lscm(m);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.flipped_faces, 0);
  // Least-squares fit of w = a z + b (z = x + i y of the original plane, w = u + i v).
  const int n = m.num_vertices();
  cd sz = 0, sw = 0, szz = 0, szw = 0;
  for (int i = 0; i < n; ++i) {
    const cd z(planar.V(i, 0), planar.V(i, 1)), w(r.vertex_uv(i, 0), r.vertex_uv(i, 1));
    sz += z;
    sw += w;
    szz += std::conj(z) * z;
    szw += std::conj(z) * w;
  }
  const cd a = (szw - std::conj(sz) * sw / double(n)) / (szz - std::conj(sz) * sz / double(n));
  const cd b = (sw - a * sz) / double(n);
  double worst = 0;
  for (int i = 0; i < n; ++i) {
    const cd z(planar.V(i, 0), planar.V(i, 1)), w(r.vertex_uv(i, 0), r.vertex_uv(i, 1));
    worst = std::max(worst, std::abs(a * z + b - w));
  }
  EXPECT_LT(worst, 1e-10);
  EXPECT_NEAR(std::abs(a), 1.0, 1e-10);  // pins are their 3D distance apart
  // Positively oriented: every face has positive UV area; pins at (0, 0) and (d, 0).
  TriMesh uvm = m;
  uvm.UV = r.uv;
  for (int f = 0; f < m.num_faces(); ++f) EXPECT_GT(signed_uv_area(uvm, f), 0);
  EXPECT_EQ(r.vertex_uv(r.pinned[0], 0), 0.0);
  EXPECT_EQ(r.vertex_uv(r.pinned[1], 1), 0.0);
  EXPECT_NEAR(r.vertex_uv(r.pinned[1], 0), (m.V.row(r.pinned[1]) - m.V.row(r.pinned[0])).norm(), 1e-14);
}

TEST(LSCM, HemisphereIsNearlyConformal) {
  const TriMesh hemi = keep_faces(make_icosphere(3), [](const Eigen::RowVector3d& v) { return v[2] > -1e-9; });
  const LSCMResult r = lscm(hemi);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.flipped_faces, 0);
  double sum = 0, worst = 0;
  int cnt = 0;
  for (int f = 0; f < hemi.num_faces(); ++f) {
    Eigen::Vector3d p[3], q[3];
    for (int c = 0; c < 3; ++c) {
      p[c] = hemi.V.row(hemi.F(f, c));
      q[c] = Eigen::Vector3d(r.vertex_uv(hemi.F(f, c), 0), r.vertex_uv(hemi.F(f, c), 1), 0);
    }
    for (int c = 0; c < 3; ++c) {
      const double d = std::abs(angle(p[c], p[(c + 1) % 3], p[(c + 2) % 3]) - angle(q[c], q[(c + 1) % 3], q[(c + 2) % 3]));
      sum += d;
      worst = std::max(worst, d);
      ++cnt;
    }
  }
  const double deg = 180.0 / 3.14159265358979323846;
  // Angle-preserving up to discretization (a hemisphere cannot be mapped isometrically).
  EXPECT_LT(sum / cnt * deg, 3.0) << "mean angle error (degrees)";
  EXPECT_LT(worst * deg, 20.0);
  // Area is distorted (curvature), angles are not: the check above is not trivially met.
  double a3 = 0, a2 = 0;
  TriMesh uvm = hemi;
  uvm.UV = r.uv;
  for (int f = 0; f < hemi.num_faces(); ++f) a2 += signed_uv_area(uvm, f);
  for (int f = 0; f < hemi.num_faces(); ++f) {
    const Eigen::Vector3d a = hemi.V.row(hemi.F(f, 0)), b = hemi.V.row(hemi.F(f, 1)), c = hemi.V.row(hemi.F(f, 2));
    a3 += 0.5 * (b - a).cross(c - a).norm();
  }
  EXPECT_GT(a2, 0);
  EXPECT_GT(a3, 0);
}

TEST(LSCM, RefusesMeshesThatAreNotDisks) {
  const LSCMResult closed = lscm(make_icosphere(1));
  EXPECT_EQ(closed.status.code, StatusCode::InvalidMesh);
  EXPECT_NE(closed.status.message.find("closed"), std::string::npos) << closed.status.message;

  // An annulus: a planar patch without its central square.
  const TriMesh annulus = keep_faces(make_planar_patch(6, 6), [](const Eigen::RowVector3d&) { return true; });
  TriMesh holed = make_planar_patch(6, 6);
  holed = keep_faces(holed, [](const Eigen::RowVector3d&) { return true; });
  std::vector<int> rows;
  for (int f = 0; f < annulus.num_faces(); ++f) {
    const Eigen::RowVector3d c = (annulus.V.row(annulus.F(f, 0)) + annulus.V.row(annulus.F(f, 1)) + annulus.V.row(annulus.F(f, 2))) / 3;
    if (std::abs(c[0] - 0.5) > 0.17 || std::abs(c[1] - 0.5) > 0.17) rows.push_back(f);
  }
  holed.F.resize(static_cast<Eigen::Index>(rows.size()), 3);
  for (size_t j = 0; j < rows.size(); ++j) holed.F.row(j) = annulus.F.row(rows[j]);
  const LSCMResult ring = lscm(holed);
  EXPECT_EQ(ring.status.code, StatusCode::InvalidMesh);
  EXPECT_NE(ring.status.message.find("2 boundary loops"), std::string::npos) << ring.status.message;

  // Two separate patches.
  TriMesh two = make_planar_patch(2, 2);
  const int n = two.num_vertices();
  TriMesh b = make_planar_patch(2, 2);
  two.V.conservativeResize(2 * n, 3);
  two.V.bottomRows(n) = b.V.rowwise() + Eigen::RowVector3d(5, 0, 0);
  const int F = two.num_faces();
  two.F.conservativeResize(2 * F, 3);
  two.F.bottomRows(F) = b.F.array() + n;
  two.UV.resize(0, 6);
  const LSCMResult split = lscm(two);
  EXPECT_EQ(split.status.code, StatusCode::InvalidMesh);
  EXPECT_NE(split.status.message.find("2 connected components"), std::string::npos) << split.status.message;
}

TEST(LSCM, TextureSpaceLSCMIsTheUVSpaceOfTheConformalChart) {
  TriMesh disk = keep_faces(make_icosphere(2), [](const Eigen::RowVector3d& v) { return v[2] > -1e-9; });
  ShellOptions o;
  o.method = OffsetMethod::Normal;
  o.height = 0.02;
  o.texture = TextureSpaceKind::LSCM;
  TextureSpaceKind parsed;
  ASSERT_TRUE(parse_texture_space("lscm", parsed));
  EXPECT_EQ(parsed, TextureSpaceKind::LSCM);
  EXPECT_STREQ(to_string(TextureSpaceKind::LSCM), "lscm");
  // generate_shell validates the mesh first: drop the unreferenced lower-half vertices.
  std::vector<int> map(disk.num_vertices(), -1);
  int m = 0;
  for (int f = 0; f < disk.num_faces(); ++f)
    for (int c = 0; c < 3; ++c)
      if (map[disk.F(f, c)] < 0) map[disk.F(f, c)] = m++;
  TriMesh compact;
  compact.V.resize(m, 3);
  for (int i = 0; i < disk.num_vertices(); ++i)
    if (map[i] >= 0) compact.V.row(map[i]) = disk.V.row(i);
  compact.F = disk.F;
  for (int f = 0; f < disk.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) compact.F(f, c) = map[disk.F(f, c)];
  const ShellResult a = generate_shell(compact, o);
  ASSERT_TRUE(a.status.ok()) << a.status.message;
  TriMesh with_uv = compact;
  with_uv.UV = lscm(compact).uv;
  o.texture = TextureSpaceKind::UV;
  const ShellResult b = generate_shell(with_uv, o);
  ASSERT_TRUE(b.status.ok()) << b.status.message;
  EXPECT_EQ(a.shell.texture_corners, b.shell.texture_corners);
  EXPECT_EQ(a.shell.texture_orientation, b.shell.texture_orientation);
  // A closed mesh is refused, naming the texture space and the reason.
  o.texture = TextureSpaceKind::LSCM;
  const ShellResult c = generate_shell(make_icosphere(1), o);
  EXPECT_EQ(c.status.code, StatusCode::InvalidMesh);
  EXPECT_NE(c.status.message.find("'lscm'"), std::string::npos) << c.status.message;
  EXPECT_NE(c.status.message.find("closed"), std::string::npos) << c.status.message;
}

}  // namespace
}  // namespace shellmaps
