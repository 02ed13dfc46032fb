// Tests of core/mesh/mesh_checks.h on small hand-made meshes whose answers are known, a
// brute-force recomputation on random triangle soups, and (when present) the shared
// real meshes against the counts of their README.
#include "core/mesh/mesh_checks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/mesh/mesh_cleanup.h"
#include "core/mesh/procedural_meshes.h"
#include "moebius_strip.h"
#include "test_paths.h"

namespace shellmaps {
namespace {

TriMesh make(const std::vector<std::array<double, 3>>& v, const std::vector<std::array<int, 3>>& f) {
  TriMesh m;
  m.V.resize(static_cast<Eigen::Index>(v.size()), 3);
  m.F.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (size_t i = 0; i < v.size(); ++i) m.V.row(i) << v[i][0], v[i][1], v[i][2];
  for (size_t i = 0; i < f.size(); ++i) m.F.row(i) << f[i][0], f[i][1], f[i][2];
  return m;
}

// Outward unit-corner tetrahedron: volume 1/6.
TriMesh tetrahedron() {
  return make({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
}

// A strip of `n` quads (2n triangles) between y = 0 and y = 1, normal +z.
TriMesh quad_strip(int n) {
  std::vector<std::array<double, 3>> v;
  std::vector<std::array<int, 3>> f;
  for (int i = 0; i <= n; ++i) {
    v.push_back({double(i), 0, 0});
    v.push_back({double(i), 1, 0});
  }
  for (int i = 0; i < n; ++i) {
    const int a = 2 * i, b = 2 * i + 2, c = 2 * i + 3, d = 2 * i + 1;
    f.push_back({a, b, c});
    f.push_back({a, c, d});
  }
  return make(v, f);
}

TriMesh moebius(int n) { return test::moebius_strip(n); }

TriMesh concat(const TriMesh& a, const TriMesh& b) {
  TriMesh m;
  m.V.resize(a.V.rows() + b.V.rows(), 3);
  m.V << a.V, b.V;
  m.F.resize(a.F.rows() + b.F.rows(), 3);
  m.F << a.F, (b.F.array() + a.num_vertices()).matrix();
  return m;
}

bool has_edge(const std::vector<std::array<int, 2>>& edges, int a, int b) {
  return std::find(edges.begin(), edges.end(), std::array<int, 2>{std::min(a, b), std::max(a, b)}) != edges.end();
}

TEST(MeshChecks, TetrahedronIsClosedGenusZero) {
  const MeshReport r = check_mesh(tetrahedron());
  EXPECT_EQ(r.vertices, 4);
  EXPECT_EQ(r.faces, 4);
  EXPECT_EQ(r.referenced_vertices, 4);
  EXPECT_EQ(r.edges, 6);
  EXPECT_TRUE(r.closed());
  EXPECT_TRUE(r.manifold());
  EXPECT_EQ(r.boundary_loops, 0);
  EXPECT_EQ(r.components, 1);
  ASSERT_EQ(r.euler_characteristic.size(), 1u);
  EXPECT_EQ(r.euler_characteristic[0], 2);
  EXPECT_EQ(r.genus, 0);
  EXPECT_TRUE(r.oriented);
  EXPECT_TRUE(r.orientable);
  EXPECT_NEAR(r.signed_volume, 1.0 / 6.0, 1e-15);
  EXPECT_TRUE(r.degenerate_faces.empty());
  EXPECT_TRUE(r.duplicate_faces.empty());
  EXPECT_FALSE(r.has_uv);
  EXPECT_TRUE(validate_for_shell(tetrahedron()).ok());
}

TEST(MeshChecks, ReversedTetrahedronHasNegativeVolume) {
  TriMesh m = tetrahedron();
  m.F.col(1).swap(m.F.col(2));
  const MeshReport r = check_mesh(m);
  EXPECT_TRUE(r.oriented);
  EXPECT_NEAR(r.signed_volume, -1.0 / 6.0, 1e-15);
}

TEST(MeshChecks, OpenQuadStripHasOneBoundaryLoop) {
  for (int n : {1, 2, 5}) {
    const MeshReport r = check_mesh(quad_strip(n));
    EXPECT_EQ(r.boundary_loops, 1) << n;
    EXPECT_EQ(r.boundary_edges, 2 * n + 2) << n;
    EXPECT_EQ(r.edges, 4 * n + 1) << n;  // n+1 rungs, 2n rails, n diagonals
    EXPECT_EQ(r.euler_characteristic[0], 1);
    EXPECT_EQ(r.genus, 0);
    EXPECT_TRUE(r.oriented);
    EXPECT_TRUE(r.manifold());
    EXPECT_EQ(r.signed_volume, 0.0);  // no closed component
  }
}

TEST(MeshChecks, MoebiusStripIsNotOrientable) {
  const TriMesh m = moebius(7);
  const MeshReport r = check_mesh(m);
  EXPECT_FALSE(r.orientable);
  EXPECT_FALSE(r.oriented);
  EXPECT_EQ(r.inconsistent_edges.size(), 1u);  // only the glued rung (0, 1)
  EXPECT_TRUE(has_edge(r.inconsistent_edges, 0, 1));
  EXPECT_TRUE(r.manifold());
  EXPECT_EQ(r.boundary_loops, 1);  // the Moebius strip's boundary is one circle
  EXPECT_EQ(r.euler_characteristic[0], 0);
  EXPECT_EQ(r.component_genus[0], -1);
  EXPECT_EQ(r.genus, -1);
  const Status s = validate_for_shell(m);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message.find("edge (0, 1)"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("not orientable"), std::string::npos) << s.message;
}

TEST(MeshChecks, AnOrientedQuadStripRingIsOrientable) {
  // The same ring glued without a twist: a cylinder, oriented, two boundary loops.
  TriMesh m = moebius(7);
  m.F(m.num_faces() - 2, 1) = 0;
  m.F(m.num_faces() - 2, 2) = 1;
  m.F(m.num_faces() - 1, 1) = 1;
  const MeshReport r = check_mesh(m);
  EXPECT_TRUE(r.orientable);
  EXPECT_TRUE(r.oriented);
  EXPECT_EQ(r.boundary_loops, 2);
  EXPECT_EQ(r.genus, 0);
}

TEST(MeshChecks, TwoTetrahedraSharingAnEdgeAreNonManifold) {
  TriMesh a = tetrahedron();
  TriMesh b = tetrahedron();
  b.V.row(2) << 0, -1, 0;  // mirrored copy on the other side of the plane y = 0 ...
  b.V.row(3) << 0, 0, -1;  // ... and of z = 0, so it shares only the edge (0, 1) with a
  TriMesh m = concat(a, b);
  // Glue: b's vertices 0 and 1 become a's 0 and 1.
  for (int f = 4; f < 8; ++f)
    for (int k = 0; k < 3; ++k)
      if (m.F(f, k) == 4) m.F(f, k) = 0;
      else if (m.F(f, k) == 5) m.F(f, k) = 1;
  const MeshReport r = check_mesh(m);
  ASSERT_EQ(r.non_manifold_edges.size(), 1u);
  EXPECT_TRUE(has_edge(r.non_manifold_edges, 0, 1));
  EXPECT_FALSE(r.manifold());
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.genus, -1);
  EXPECT_EQ(r.unreferenced_vertices, (std::vector<int>{4, 5}));
  const Status s = validate_for_shell(m);
  EXPECT_EQ(s.code, StatusCode::InvalidMesh);
  EXPECT_EQ(s.message, "edge (0, 1) is shared by 4 faces (non-manifold)");
  EXPECT_EQ(s.edge, (std::array<int, 2>{0, 1}));
}

TEST(MeshChecks, TwoTetrahedraSharingAVertexMakeANonManifoldVertex) {
  TriMesh b = tetrahedron();
  b.V = -b.V;  // point reflection through vertex 0 (touches a only there) ...
  b.F.col(1).swap(b.F.col(2));  // ... which turns it inside out: turn it back outward
  TriMesh m = concat(tetrahedron(), b);
  for (int f = 4; f < 8; ++f)
    for (int k = 0; k < 3; ++k)
      if (m.F(f, k) == 4) m.F(f, k) = 0;
  const MeshReport r = check_mesh(m);
  EXPECT_TRUE(r.non_manifold_edges.empty());
  EXPECT_EQ(r.non_manifold_vertices, (std::vector<int>{0}));
  EXPECT_EQ(r.components, 1);
  EXPECT_NEAR(r.signed_volume, 2.0 / 6.0, 1e-15);
  const Status s = validate_for_shell(m);
  EXPECT_EQ(s.vertex, 0);
  EXPECT_NE(s.message.find("vertex 0"), std::string::npos) << s.message;
}

TEST(MeshChecks, PinchedBoundaryCountsTwoLoops) {
  // Two triangles meeting at vertex 0 only: a bow tie, two boundary loops.
  const TriMesh m = make({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}}, {{0, 1, 2}, {0, 3, 4}});
  const MeshReport r = check_mesh(m);
  EXPECT_EQ(r.boundary_loops, 2);
  EXPECT_EQ(r.boundary_edges, 6);
  EXPECT_EQ(r.non_manifold_vertices, (std::vector<int>{0}));
}

TEST(MeshChecks, FlippedFaceIsReportedWithItsEdges) {
  TriMesh m = make_icosphere(1);
  const int flipped = 17;
  const int a = m.F(flipped, 0), b = m.F(flipped, 1), c = m.F(flipped, 2);
  std::swap(m.F(flipped, 1), m.F(flipped, 2));
  const MeshReport r = check_mesh(m);
  EXPECT_FALSE(r.oriented);
  EXPECT_TRUE(r.orientable);  // flipping face 17 back repairs it
  ASSERT_EQ(r.inconsistent_edges.size(), 3u);
  EXPECT_TRUE(has_edge(r.inconsistent_edges, a, b));
  EXPECT_TRUE(has_edge(r.inconsistent_edges, b, c));
  EXPECT_TRUE(has_edge(r.inconsistent_edges, c, a));
  EXPECT_EQ(r.genus, 0);
  const Status s = validate_for_shell(m);
  EXPECT_EQ(s.code, StatusCode::InvalidMesh);
  EXPECT_TRUE(has_edge(r.inconsistent_edges, s.edge[0], s.edge[1]));
  EXPECT_NE(s.message.find("inconsistent orientation"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find(std::to_string(flipped)), std::string::npos) << s.message;
}

TEST(MeshChecks, DuplicateFaceIsTheLaterOne) {
  TriMesh m = tetrahedron();
  m.F.conservativeResize(5, 3);
  m.F.row(4) << 2, 1, 0;  // face 0's vertices, rotated
  const MeshReport r = check_mesh(m);
  EXPECT_EQ(r.duplicate_faces, (std::vector<int>{4}));
  const Status s = validate_for_shell(m);
  EXPECT_EQ(s.face, 4);
  EXPECT_EQ(s.message, "face 4 duplicates face 0 (same vertices)");
}

TEST(MeshChecks, DegenerateFaces) {
  TriMesh m = make({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}}, {{0, 1, 3}, {0, 2, 1}, {1, 1, 3}});
  const MeshReport r = check_mesh(m);
  EXPECT_EQ(r.degenerate_faces, (std::vector<int>{1, 2}));  // collinear, repeated vertex
  EXPECT_TRUE(r.out_of_range_faces.empty());
  const Status s = validate_for_shell(m);
  EXPECT_EQ(s.face, 2);  // repeated indices are checked before areas
  EXPECT_NE(s.message.find("repeats a vertex"), std::string::npos);
  m.F.conservativeResize(2, 3);
  const Status s2 = validate_for_shell(m);
  EXPECT_EQ(s2.face, 1);
  EXPECT_NE(s2.message.find("zero area"), std::string::npos);
  // A tiny but honest triangle is not degenerate: the test is scale-free.
  TriMesh tiny = tetrahedron();
  tiny.V *= 1e-9;
  EXPECT_TRUE(check_mesh(tiny).degenerate_faces.empty());
}

TEST(MeshChecks, OutOfRangeIndicesAreReportedNotDereferenced) {
  TriMesh m = tetrahedron();
  m.F.conservativeResize(6, 3);
  m.F.row(4) << 0, 1, 7;
  m.F.row(5) << -1, 2, 3;
  const MeshReport r = check_mesh(m);
  EXPECT_EQ(r.out_of_range_faces, (std::vector<int>{4, 5}));
  EXPECT_EQ(r.degenerate_faces, (std::vector<int>{4, 5}));
  EXPECT_EQ(r.genus, 0);  // the valid faces still form the tetrahedron
  const Status s = validate_for_shell(m);
  EXPECT_EQ(s.face, 4);
  EXPECT_EQ(s.message, "face 4 uses vertex index 7, outside [0, 4)");
}

TEST(MeshChecks, NonFiniteCoordinatesAreRefused) {
  TriMesh m = tetrahedron();
  m.V(2, 1) = std::numeric_limits<double>::quiet_NaN();
  const Status s = validate_for_shell(m);
  EXPECT_EQ(s.vertex, 2);
  EXPECT_NE(s.message.find("vertex 2"), std::string::npos);
  EXPECT_NO_FATAL_FAILURE(check_mesh(m));
  EXPECT_FALSE(validate_for_shell(TriMesh{}).ok());
}

TEST(MeshChecks, UnreferencedVertices) {
  TriMesh m = tetrahedron();
  m.V.conservativeResize(7, 3);
  m.V.bottomRows(3).setConstant(5.0);
  // Renumber so that the unused vertices sit in the middle: 0 1 [2 3 4 unused] 5 6.
  for (int f = 0; f < 4; ++f)
    for (int k = 0; k < 3; ++k)
      if (m.F(f, k) >= 2) m.F(f, k) += 3;
  m.V.row(5) << 0, 1, 0;
  m.V.row(6) << 0, 0, 1;
  const MeshReport r = check_mesh(m);
  EXPECT_EQ(r.unreferenced_vertices, (std::vector<int>{2, 3, 4}));
  EXPECT_EQ(r.referenced_vertices, 4);
  EXPECT_EQ(r.euler_characteristic[0], 2);  // only used vertices count
  EXPECT_NEAR(r.signed_volume, 1.0 / 6.0, 1e-15);
}

TEST(MeshChecks, TorusHasGenusOne) {
  const MeshReport r = check_mesh(make_torus(2.0, 0.5, 24, 12));
  EXPECT_EQ(r.euler_characteristic[0], 0);
  EXPECT_EQ(r.genus, 1);
  EXPECT_TRUE(r.closed());
  EXPECT_TRUE(r.oriented);
  EXPECT_GT(r.signed_volume, 0.0);
}

TEST(MeshChecks, TwoComponentsAreCountedSeparately) {
  TriMesh b = make_torus(1.0, 0.3, 16, 8);
  b.V.col(0).array() += 10.0;
  TriMesh m = concat(tetrahedron(), b);
  const MeshReport r = check_mesh(m);
  EXPECT_EQ(r.components, 2);
  EXPECT_EQ(r.euler_characteristic, (std::vector<int>{2, 0}));
  EXPECT_EQ(r.component_genus, (std::vector<int>{0, 1}));
  EXPECT_EQ(r.genus, 1);
  EXPECT_NEAR(r.signed_volume, 1.0 / 6.0 + check_mesh(b).signed_volume, 1e-12);
}

TEST(MeshChecks, VolumeCountsOnlyClosedComponents) {
  TriMesh strip = quad_strip(3);
  strip.V.col(2).array() += 1.0;  // off the origin, so its cone volume would not vanish
  const MeshReport r = check_mesh(concat(tetrahedron(), strip));
  EXPECT_EQ(r.components, 2);
  EXPECT_NEAR(r.signed_volume, 1.0 / 6.0, 1e-15);
}

// Brute force on random soups: edges, boundary edges, non-manifold edges, duplicates,
// out-of-range faces and unreferenced vertices recomputed with std::map / std::set.
TEST(MeshChecks, RandomSoupsAgreeWithBruteForce) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 3 + static_cast<int>(rng() % 8);
    const int m = 1 + static_cast<int>(rng() % 14);
    TriMesh mesh;
    mesh.V = MatrixX3d::Random(n, 3);
    mesh.F.resize(m, 3);
    for (int f = 0; f < m; ++f)
      for (int k = 0; k < 3; ++k) mesh.F(f, k) = static_cast<int>(rng() % (n + 1)) - (rng() % 16 == 0 ? n + 1 : 0);
    const MeshReport r = check_mesh(mesh);
    std::map<std::pair<int, int>, int> count;
    std::set<std::array<int, 3>> seen;
    std::vector<int> dups, oor;
    std::set<int> used;
    for (int f = 0; f < m; ++f) {
      const int a = mesh.F(f, 0), b = mesh.F(f, 1), c = mesh.F(f, 2);
      const bool in = std::min({a, b, c}) >= 0 && std::max({a, b, c}) < n;
      if (!in) {
        oor.push_back(f);
        for (int v : {a, b, c})
          if (v >= 0 && v < n) used.insert(v);
        continue;
      }
      used.insert({a, b, c});
      std::array<int, 3> key{a, b, c};
      std::sort(key.begin(), key.end());
      if (!seen.insert(key).second) dups.push_back(f);
      if (a == b || b == c || c == a) continue;
      for (auto [p, q] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) ++count[std::minmax(p, q)];
    }
    int boundary = 0;
    std::vector<std::array<int, 2>> nm;
    for (const auto& [e, k] : count) {
      if (k == 1) ++boundary;
      if (k > 2) nm.push_back({e.first, e.second});
    }
    EXPECT_EQ(r.edges, static_cast<int>(count.size())) << trial;
    EXPECT_EQ(r.boundary_edges, boundary) << trial;
    EXPECT_EQ(r.non_manifold_edges, nm) << trial;
    EXPECT_EQ(r.duplicate_faces, dups) << trial;
    EXPECT_EQ(r.out_of_range_faces, oor) << trial;
    EXPECT_EQ(r.referenced_vertices, static_cast<int>(used.size())) << trial;
    EXPECT_EQ(r.vertices - r.referenced_vertices, static_cast<int>(r.unreferenced_vertices.size()));
  }
}

// Relabelling vertices and shuffling faces (with a rotation of each face's corners)
// changes no count.
TEST(MeshChecks, InvariantUnderRelabelling) {
  TriMesh m = concat(make_torus(1.0, 0.4, 12, 8), quad_strip(4));
  m.V.bottomRows(10).col(0).array() += 5;
  std::mt19937 rng(3);
  std::vector<int> perm(m.num_vertices()), order(m.num_faces());
  std::iota(perm.begin(), perm.end(), 0);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  std::shuffle(order.begin(), order.end(), rng);
  TriMesh p;
  p.V.resize(m.V.rows(), 3);
  p.F.resize(m.F.rows(), 3);
  for (int v = 0; v < m.num_vertices(); ++v) p.V.row(perm[v]) = m.V.row(v);
  for (int f = 0; f < m.num_faces(); ++f) {
    const int s = f % 3;
    for (int k = 0; k < 3; ++k) p.F(order[f], k) = perm[m.F(f, (k + s) % 3)];
  }
  const MeshReport a = check_mesh(m), b = check_mesh(p);
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.boundary_loops, b.boundary_loops);
  EXPECT_EQ(a.boundary_loops, 1);
  EXPECT_EQ(a.components, b.components);
  std::vector<int> ca = a.component_genus, cb = b.component_genus;
  std::sort(ca.begin(), ca.end());
  std::sort(cb.begin(), cb.end());
  EXPECT_EQ(ca, cb);
  EXPECT_EQ(a.genus, 1);
  EXPECT_EQ(b.genus, 1);
  EXPECT_TRUE(b.oriented);
  EXPECT_NEAR(a.signed_volume, b.signed_volume, 1e-12);
}

// ---- The shared real meshes (../shared/data/meshes), read by a tiny loader kept in this
// test (the project's readers are tested on their own). ----

// OBJ: v, vt, f with v/vt/vn forms; 1-based or negative indices; polygons fanned.
TriMesh load_obj(const std::string& path) {
  std::ifstream in(path);
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector2d> vt;
  std::vector<std::array<int, 3>> f;
  std::vector<std::array<int, 3>> ft;
  std::string line;
  bool any_uv = true;
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    std::string tag;
    ss >> tag;
    if (tag == "v") {
      Eigen::Vector3d p;
      ss >> p[0] >> p[1] >> p[2];
      v.push_back(p);
    } else if (tag == "vt") {
      Eigen::Vector2d p;
      ss >> p[0] >> p[1];
      vt.push_back(p);
    } else if (tag == "f") {
      std::vector<int> pv, pt;
      std::string tok;
      while (ss >> tok) {
        const auto s1 = tok.find('/');
        int iv = std::stoi(tok.substr(0, s1));
        pv.push_back(iv < 0 ? static_cast<int>(v.size()) + iv : iv - 1);
        if (s1 != std::string::npos && s1 + 1 < tok.size() && tok[s1 + 1] != '/') {
          const int it = std::stoi(tok.substr(s1 + 1));
          pt.push_back(it < 0 ? static_cast<int>(vt.size()) + it : it - 1);
        }
      }
      if (pt.size() != pv.size()) any_uv = false;
      for (size_t k = 1; k + 1 < pv.size(); ++k) {
        f.push_back({pv[0], pv[k], pv[k + 1]});
        if (pt.size() == pv.size()) ft.push_back({pt[0], pt[k], pt[k + 1]});
      }
    }
  }
  TriMesh m;
  m.V.resize(static_cast<Eigen::Index>(v.size()), 3);
  for (size_t i = 0; i < v.size(); ++i) m.V.row(i) = v[i].transpose();
  m.F.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (size_t i = 0; i < f.size(); ++i) m.F.row(i) << f[i][0], f[i][1], f[i][2];
  if (any_uv && !vt.empty() && ft.size() == f.size()) {
    m.UV.resize(m.F.rows(), 6);
    for (size_t i = 0; i < f.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        m.UV(i, 2 * k) = vt[ft[i][k]][0];
        m.UV(i, 2 * k + 1) = vt[ft[i][k]][1];
      }
  }
  return m;
}

// OFF and ASCII PLY (x y z first among the vertex properties, a list of indices per face).
TriMesh load_off_or_ply(const std::string& path) {
  std::ifstream in(path);
  std::string word;
  long nv = 0, nf = 0;
  int vertex_props = 3;
  in >> word;
  if (word == "ply") {
    std::string line;
    int props = 0;
    bool in_vertex = false;
    while (std::getline(in, line) && line.rfind("end_header", 0) != 0) {
      std::istringstream ss(line);
      std::string a, b;
      ss >> a >> b;
      if (a == "element") {
        in_vertex = b == "vertex";
        (in_vertex ? nv : nf) = [&] { long x; ss >> x; return x; }();
      } else if (a == "property" && in_vertex) {
        ++props;
      }
    }
    vertex_props = props;
  } else {
    long ne;
    in >> nv >> nf >> ne;
  }
  TriMesh m;
  m.V.resize(nv, 3);
  std::vector<std::array<int, 3>> f;
  for (long i = 0; i < nv; ++i)
    for (int k = 0; k < vertex_props; ++k) {
      double x;
      in >> x;
      if (k < 3) m.V(i, k) = x;
    }
  for (long i = 0; i < nf; ++i) {
    int c;
    in >> c;
    std::vector<int> p(c);
    for (int& x : p) in >> x;
    for (int k = 1; k + 1 < c; ++k) f.push_back({p[0], p[k], p[k + 1]});
  }
  m.F.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (size_t i = 0; i < f.size(); ++i) m.F.row(i) << f[i][0], f[i][1], f[i][2];
  return m;
}

struct Expected {
  const char* file;
  int referenced, faces, loops, genus;  // genus -1: not defined (non-manifold)
  bool manifold, oriented;
};

TEST(MeshChecks, SharedMeshesAgreeWithTheirReadme) {
  const std::vector<Expected> table = {
      {"bunny_closed_30k.obj", 29834, 59664, 0, 0, true, true},
      {"bunny_closed_10k_decimated.obj", 10000, 19996, 0, 0, true, true},
      {"bunny_npm_1839.obj", 1839, 3674, 0, 0, true, true},
      {"gargoyle_10k.off", 10002, 20000, 0, 0, true, true},
      {"tweety_192.off", 192, 380, 0, 0, true, true},
      {"lion_8k.off", 8356, 16674, 1, 0, true, true},
      {"spot_triangulated.obj", 2930, 5856, 0, 0, true, true},
      {"torus_2k.obj", 2304, 4608, 0, 1, true, true},
      {"camelhead_11k.off", 11381, 22704, 1, 0, true, true},
      {"bunny_stanford_res2.ply", 8146, 16301, 5, -1, false, false},
  };
  int checked = 0;
  for (const auto& e : table) {
    const std::string path = test::shared_mesh(e.file);
    if (path.empty()) continue;
    const std::string name = e.file;
    const bool obj = name.size() > 4 && name.substr(name.size() - 4) == ".obj";
    const TriMesh m = obj ? load_obj(path) : load_off_or_ply(path);
    const MeshReport r = check_mesh(m);
    EXPECT_EQ(r.referenced_vertices, e.referenced) << e.file;
    EXPECT_EQ(r.faces, e.faces) << e.file;
    EXPECT_EQ(r.boundary_loops, e.loops) << e.file;
    EXPECT_EQ(r.genus, e.genus) << e.file;
    EXPECT_EQ(r.components, 1) << e.file;
    EXPECT_EQ(r.manifold(), e.manifold) << e.file;
    if (e.manifold) {
      EXPECT_EQ(r.oriented, e.oriented) << e.file;
    }
    if (name == "lion_8k.off") {
      EXPECT_EQ(r.boundary_edges, 36);
    }
    if (name == "camelhead_11k.off") {
      EXPECT_EQ(r.boundary_edges, 56);
    }
    if (name == "spot_triangulated.obj") {
      EXPECT_TRUE(r.has_uv);
      EXPECT_EQ(r.uv_charts, 13);
      EXPECT_EQ(r.mirrored_uv_faces.size(), 177u);  // one mirrored chart of 176 and one flipped face
    }
    if (name == "bunny_stanford_res2.ply") {
      EXPECT_EQ(r.non_manifold_edges.size(), 150u);
      EXPECT_EQ(r.duplicate_faces.size(), 87u);
      EXPECT_EQ(r.vertices, 8171);
      EXPECT_FALSE(validate_for_shell(m).ok());
    } else {
      EXPECT_TRUE(validate_for_shell(m).ok()) << e.file << ": " << validate_for_shell(m).message;
    }
    ++checked;
  }
  if (checked == 0) GTEST_SKIP() << "../shared/data/meshes is absent";
}

}  // namespace
}  // namespace shellmaps
