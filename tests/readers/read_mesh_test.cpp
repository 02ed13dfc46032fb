// read_mesh: every format written by write_mesh_file round-trips, bad files give clear errors.
#include "readers/read_mesh.h"
#include "readers/write_mesh_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <set>

#include "core/mesh/procedural_meshes.h"
#include "support/test_paths.h"

namespace shellmaps {
namespace {

namespace fs = std::filesystem;

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

// A 2 x 1 grid of quads (6 vertices) cut along its middle edge in UV: the two halves
// carry different (u, v) on the shared vertices 1 and 4, a UV seam with shared positions.
TriMesh seam_mesh() {
  TriMesh m;
  m.V.resize(6, 3);
  m.V << 0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 1, 1, 0, 2, 1, 0;
  m.F.resize(4, 3);
  m.F << 0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4;
  m.UV.resize(4, 6);
  m.UV << 0, 0, 0.5, 0, 0.5, 1,  //
      0, 0, 0.5, 1, 0, 1,        //
      0.6, 0, 1, 0, 1, 1,        //
      0.6, 0, 1, 1, 0.6, 1;
  return m;
}

void expect_same(const TriMesh& a, const TriMesh& b, bool uv) {
  ASSERT_EQ(a.V.rows(), b.V.rows());
  ASSERT_EQ(a.F.rows(), b.F.rows());
  EXPECT_TRUE(a.V == b.V);
  EXPECT_TRUE(a.F == b.F);
  if (uv) {
    ASSERT_TRUE(b.has_uv());
    EXPECT_TRUE(a.UV == b.UV);
  }
}

TEST(read_mesh, RoundTripsEveryWritableFormat) {
  const fs::path dir = test::scratch_dir("read_mesh_roundtrip");
  const TriMesh sphere = make_icosphere(2);
  for (const char* ext : {".obj", ".off", ".vtp", ".ply"}) {
    const std::string path = (dir / (std::string("sphere") + ext)).string();
    const Status w = write_mesh_file(path, sphere);
    ASSERT_TRUE(w.ok()) << ext << ": " << w.message;
    TriMesh back;
    std::vector<std::string> warnings;
    const Status s = read_mesh(path, back, &warnings);
    ASSERT_TRUE(s.ok()) << ext << ": " << s.message;
    EXPECT_TRUE(warnings.empty()) << ext;
    ASSERT_EQ(back.num_vertices(), sphere.num_vertices()) << ext;
    EXPECT_TRUE(back.F == sphere.F) << ext;
    // PLY stores float coordinates; the others keep doubles exactly.
    const double tol = std::string(ext) == ".ply" ? 1e-6 : 0.0;
    EXPECT_LE((back.V - sphere.V).cwiseAbs().maxCoeff(), tol) << ext;
  }
}

TEST(read_mesh, KeepsUVSeamsThroughOBJVTPAndPLY) {
  const fs::path dir = test::scratch_dir("read_mesh_seams");
  const TriMesh m = seam_mesh();
  for (const char* ext : {".obj", ".vtp", ".ply"}) {
    const std::string path = (dir / (std::string("seam") + ext)).string();
    ASSERT_TRUE(write_mesh_file(path, m).ok());
    TriMesh back;
    ASSERT_TRUE(read_mesh(path, back).ok());
    if (std::string(ext) != ".ply") {
      expect_same(m, back, true);
      continue;
    }
    // PLY: split at the seam on writing, welded on reading (its own vertex numbering, float UVs).
    ASSERT_EQ(back.num_vertices(), m.num_vertices());
    ASSERT_EQ(back.num_faces(), m.num_faces());
    ASSERT_TRUE(back.has_uv());
    for (int f = 0; f < m.num_faces(); ++f)
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(back.V.row(back.F(f, c)), m.V.row(m.F(f, c))) << "face " << f;
        EXPECT_FLOAT_EQ(back.UV(f, 2 * c), m.UV(f, 2 * c));
        EXPECT_FLOAT_EQ(back.UV(f, 2 * c + 1), m.UV(f, 2 * c + 1));
      }
  }
}

// PLY keeps UVs per vertex, so other tools store a UV seam as split vertices: a square of two
// triangles whose diagonal is a seam (its two ends written twice, with other UVs) reads back
// as 4 vertices with the file's UVs per corner, for the vertex property names VTK reads.
TEST(read_mesh, WeldsPLYVerticesSplitAtAUVSeam) {
  const fs::path dir = test::scratch_dir("read_mesh_ply_seam");
  for (const std::string names : {"u v", "texture_u texture_v"}) {
    const std::string u = names.substr(0, names.find(' ')), v = names.substr(names.find(' ') + 1);
    const std::string path = (dir / (u + ".ply")).string();
    write_file(path, "ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\nproperty float z\n"
                     "property float " + u + "\nproperty float " + v + "\nelement face 2\n"
                     "property list uchar int vertex_indices\nend_header\n"
                     "0 0 0 0 0\n1 0 0 0.5 0\n1 1 0 0.5 0.5\n0 1 0 0.75 1\n0 0 0 0.25 0.5\n1 1 0 1 1\n"
                     "3 0 1 2\n3 4 5 3\n");
    TriMesh m;
    ASSERT_TRUE(read_mesh(path, m).ok()) << names;
    ASSERT_EQ(m.num_vertices(), 4) << names;
    ASSERT_EQ(m.num_faces(), 2);
    ASSERT_TRUE(m.has_uv()) << names;
    EXPECT_EQ(m.F(1, 0), m.F(0, 0)) << names;  // the diagonal's ends are shared again
    EXPECT_EQ(m.F(1, 1), m.F(0, 2)) << names;
    const double uv[2][6] = {{0, 0, 0.5, 0, 0.5, 0.5}, {0.25, 0.5, 1, 1, 0.75, 1}};
    for (int f = 0; f < 2; ++f)
      for (int k = 0; k < 6; ++k) EXPECT_FLOAT_EQ(m.UV(f, k), uv[f][k]) << names << " face " << f;
  }
}

TEST(read_mesh, DropsUnreferencedVerticesWithAWarning) {
  const fs::path dir = test::scratch_dir("read_mesh_unref");
  const std::string path = (dir / "extra.off").string();
  write_file(path, "OFF\n5 1 0\n9 9 9\n0 0 0\n1 0 0\n0 1 0\n7 7 7\n3 1 2 3\n");
  TriMesh m;
  std::vector<std::string> warnings;
  ASSERT_TRUE(read_mesh(path, m, &warnings).ok());
  ASSERT_EQ(m.num_vertices(), 3);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("2 of 5"), std::string::npos) << warnings[0];
  EXPECT_EQ(m.V(0, 0), 0.0);
  EXPECT_EQ(m.V(1, 0), 1.0);
  EXPECT_EQ(m.F(0, 0), 0);
  EXPECT_EQ(m.F(0, 2), 2);
  // Turned off, the file is kept as it is.
  ReadMeshOptions keep;
  keep.drop_unreferenced_vertices = false;
  ASSERT_TRUE(read_mesh(path, m, nullptr, keep).ok());
  EXPECT_EQ(m.num_vertices(), 5);
}

// The file's ids of every kept vertex and triangle, for OBJ (parser) and VTP (VTK's reader,
// a vertex cell before the polygons): recomputed from the positions and the face lines.
TEST(read_mesh, KeepsTheInputNumberingOfVerticesAndFaces) {
  const fs::path dir = test::scratch_dir("read_mesh_numbering");
  // OBJ vertices 0 and 3 unused; face 0 a quad (2 triangles), face 1 a triangle.
  const std::string obj = (dir / "n.obj").string();
  write_file(obj, "v 9 9 9\nv 0 0 0\nv 1 0 0\nv 8 8 8\nv 1 1 0\nv 0 1 0\nv 2 0 0\nf 2 3 5 6\nf 3 7 5\n");
  TriMesh m;
  InputNumbering ids;
  ASSERT_TRUE(read_mesh(obj, m, nullptr, {}, &ids).ok());
  ASSERT_EQ(m.num_vertices(), 5);
  ASSERT_EQ(ids.vertex.size(), 5);
  const double x_of_input[7] = {9, 0, 1, 8, 1, 0, 2};
  for (int v = 0; v < 5; ++v) EXPECT_EQ(m.V(v, 0), x_of_input[ids.input_vertex(v)]) << v;
  ASSERT_EQ(m.num_faces(), 3);
  EXPECT_EQ(ids.input_face(0), 0);
  EXPECT_EQ(ids.input_face(1), 0);
  EXPECT_EQ(ids.input_face(2), 1);
  // Nothing renumbered: the numbering stays empty (the identity).
  ASSERT_TRUE(read_mesh(obj, m, nullptr, ReadMeshOptions{false}, &ids).ok());
  EXPECT_TRUE(ids.vertex.size() == 0);
  // Legacy VTK through VTK's reader: a quad after a vertex cell is polygon 0; point 0 unused.
  const std::string vtk = (dir / "n.vtk").string();
  write_file(vtk, "# vtk DataFile Version 3.0\nq\nASCII\nDATASET POLYDATA\nPOINTS 5 double\n"
                  "7 7 7 0 0 0 1 0 0 1 1 0 0 1 0\nVERTICES 1 2\n1 0\nPOLYGONS 2 9\n4 1 2 3 4\n3 2 3 4\n");
  ASSERT_TRUE(read_mesh(vtk, m, nullptr, {}, &ids).ok());
  ASSERT_EQ(m.num_faces(), 3);
  EXPECT_EQ(ids.input_face(1), 0);
  EXPECT_EQ(ids.input_face(2), 1);
  for (int v = 0; v < m.num_vertices(); ++v) EXPECT_EQ(ids.input_vertex(v), v + 1);
}

TEST(read_mesh, TriangulatesPolygonsOfLegacyVTK) {
  const fs::path dir = test::scratch_dir("read_mesh_vtk");
  const std::string path = (dir / "quad.vtk").string();
  write_file(path,
             "# vtk DataFile Version 3.0\nquad\nASCII\nDATASET POLYDATA\nPOINTS 4 double\n"
             "0 0 0 1 0 0 1 1 0 0 1 0\nPOLYGONS 1 5\n4 0 1 2 3\n");
  TriMesh m;
  const Status s = read_mesh(path, m);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(m.num_faces(), 2);
  EXPECT_EQ(m.num_vertices(), 4);
}

TEST(read_mesh, ReadsASCIISTLWithSharedPoints) {
  const fs::path dir = test::scratch_dir("read_mesh_stl");
  const std::string path = (dir / "two.stl").string();
  write_file(path,
             "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nendloop\nendfacet\n"
             "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n");
  TriMesh m;
  const Status s = read_mesh(path, m);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(m.num_faces(), 2);
  EXPECT_EQ(m.num_vertices(), 4);  // merged: the diagonal's two points are shared
}

struct BadCase {
  const char* name;
  const char* content;
  const char* expect;  // a piece of the message
};

TEST(read_mesh, RejectsBadFilesNamingTheProblem) {
  const fs::path dir = test::scratch_dir("read_mesh_bad");
  const BadCase cases[] = {
      {"empty.off", "", "empty file"},
      {"truncated.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n", "truncated"},
      {"nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n", "vertex 1"},
      {"inf.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n", "vertex 2"},
      {"range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "out of range"},
      {"range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "line 4"},
      {"repeat.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2\n", "repeats vertex"},
      {"garbage.off", "\x7f\x45\x4c\x46\x02\x01\x01\x00\x00\x00", "OFF"},
      {"garbage.ply", "\x7f\x45\x4c\x46\x02\x01\x01\x00\x00\x00", "PLY"},
      {"garbage.vtp", "\x7f\x45\x4c\x46\x02\x01\x01\x00\x00\x00", "PolyData"},
      {"mesh.xyz", "1 2 3\n", "unknown extension"},
      {"repeat.vtk",
       "# vtk DataFile Version 3.0\nr\nASCII\nDATASET POLYDATA\nPOINTS 3 double\n0 0 0 1 0 0 0 1 0\n"
       "POLYGONS 1 4\n3 0 1 1\n",
       "repeats vertex"},
  };
  for (const BadCase& c : cases) {
    const fs::path p = dir / c.name;
    write_file(p, std::string(c.content, std::char_traits<char>::length(c.content) +
                                             (std::string(c.name).rfind("garbage", 0) == 0 ? 0 : 0)));
    TriMesh m;
    const Status s = read_mesh(p.string(), m);
    EXPECT_FALSE(s.ok()) << c.name;
    EXPECT_NE(s.message.find(c.expect), std::string::npos) << c.name << ": " << s.message;
    EXPECT_NE(s.message.find(c.name), std::string::npos) << c.name << ": the file is not named: " << s.message;
    EXPECT_EQ(m.num_faces(), 0) << c.name;
  }
  // Header counts no file of this size could hold: refused before VTK allocates them.
  std::string stl(84, '\x01');
  stl[80] = '\xff', stl[81] = '\xff', stl[82] = '\xff', stl[83] = '\x7f';
  stl += std::string(200, '\x80');
  const std::vector<std::pair<std::string, std::string>> huge = {
      {"huge.stl", stl},
      {"huge.ply", "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\n"
                   "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n"},
      {"huge.vtp",
       "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
       "<PolyData><Piece NumberOfPoints=\"4000000000\" NumberOfPolys=\"1\"><Points><DataArray type=\"Float64\" "
       "NumberOfComponents=\"3\" format=\"ascii\">0 0 0</DataArray></Points></Piece></PolyData></VTKFile>\n"},
      {"huge.vtk", "# vtk DataFile Version 3.0\nh\nASCII\nDATASET POLYDATA\nPOINTS 3000000000 double\n0 0 0\n"},
  };
  for (const auto& [name, content] : huge) {
    write_file(dir / name, content);
    TriMesh m;
    const Status s = read_mesh((dir / name).string(), m);
    EXPECT_FALSE(s.ok()) << name;
    EXPECT_NE(s.message.find("more than"), std::string::npos) << name << ": " << s.message;
  }
  TriMesh m;
  const Status missing = read_mesh((dir / "nope.obj").string(), m);
  EXPECT_FALSE(missing.ok());
  EXPECT_NE(missing.message.find("no such file"), std::string::npos) << missing.message;
}

}  // namespace
}  // namespace shellmaps
