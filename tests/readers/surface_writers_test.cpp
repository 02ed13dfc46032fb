// Tests of readers/surface_writers.h: every graphics format round-trips through the project's
// readers (read_mesh for .obj .off .ply .stl; VTK's vtkGLTFReader for .glb, which the project
// does not read): the same triangles over the same positions (exactly for .obj and .off, at
// float precision for the binary formats), the same per-corner UVs where the format has them
// (.obj, .glb, .ply: its vertices split at UV seams and welded back on reading, so the mesh
// reads back closed with its own vertex count), across a mesh where every vertex is on a UV seam. Points flagged Outside go with
// their triangles; a surface with no triangle and an unknown extension are refused.
#include "readers/surface_writers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <vector>

#include "core/mesh/procedural_meshes.h"
#include "readers/read_mesh.h"
#include "readers/trimesh_polydata.h"
#include "support/test_paths.h"
#include "vtkCompositeDataIterator.h"
#include "vtkGLTFReader.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

namespace shellmaps {
namespace {

// A torus whose per-corner UVs differ on every face (a seam at every vertex).
TriMesh seamed_torus() {
  TriMesh m = make_torus(2.0, 0.5, 10, 6);
  m.UV.resize(m.num_faces(), 6);
  for (int f = 0; f < m.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) {
      m.UV(f, 2 * c) = 0.1 * m.V(m.F(f, c), 0) + 0.001 * f;
      m.UV(f, 2 * c + 1) = 0.1 * m.V(m.F(f, c), 1) - 0.002 * c;
    }
  return m;
}

// Each triangle keyed by its corners' positions at float precision, rotated so the smallest
// corner comes first (orientation kept), with its corner UVs in that order: the same map
// whatever the vertex numbering.
std::map<std::vector<float>, std::vector<double>> triangles(const TriMesh& m) {
  std::map<std::vector<float>, std::vector<double>> out;
  for (int f = 0; f < m.num_faces(); ++f) {
    std::vector<std::vector<float>> corner(3);
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) corner[c].push_back(static_cast<float>(m.V(m.F(f, c), k)));
    const int first = static_cast<int>(std::min_element(corner.begin(), corner.end()) - corner.begin());
    std::vector<float> key;
    std::vector<double> uv;
    for (int c = 0; c < 3; ++c) {
      const int q = (first + c) % 3;
      key.insert(key.end(), corner[q].begin(), corner[q].end());
      if (m.has_uv()) uv.insert(uv.end(), {m.UV(f, 2 * q), m.UV(f, 2 * q + 1)});
    }
    out[key] = uv;
  }
  return out;
}

// Same triangles over the same positions; corner UVs within tol when `uv`.
void expect_same_triangles(const TriMesh& back, const TriMesh& mesh, bool uv, double tol, const std::string& what) {
  const auto a = triangles(back), b = triangles(mesh);
  ASSERT_EQ(a.size(), b.size()) << what;
  for (const auto& [key, uvs] : b) {
    const auto it = a.find(key);
    ASSERT_NE(it, a.end()) << what << ": a triangle is missing";
    if (!uv) continue;
    ASSERT_EQ(it->second.size(), uvs.size()) << what;
    for (size_t i = 0; i < uvs.size(); ++i) EXPECT_NEAR(it->second[i], uvs[i], tol) << what;
  }
}

TriMesh read_glb(const std::string& path) {
  vtkNew<vtkGLTFReader> r;
  r->SetFileName(path.c_str());
  r->Update();
  TriMesh mesh;
  auto it = vtk::TakeSmartPointer(r->GetOutput()->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    if (auto* poly = vtkPolyData::SafeDownCast(it->GetCurrentDataObject())) {
      EXPECT_TRUE(polydata_to_trimesh(poly, mesh).ok());
      break;
    }
  return mesh;
}

TEST(SurfaceWriters, EveryFormatRoundTripsPositionsTrianglesAndUVs) {
  const TriMesh mesh = seamed_torus();
  vtkSmartPointer<vtkPolyData> poly = trimesh_to_polydata(mesh);
  const auto dir = test::scratch_dir("SurfaceWritersRoundTrip");
  for (const std::string ext : {".obj", ".off", ".ply", ".stl", ".glb"}) {
    const std::string path = (dir / ("torus" + ext)).string();
    const Status s = write_surface_file(path, poly);
    ASSERT_TRUE(s.ok()) << ext << ": " << s.message;
    TriMesh back;
    if (ext == ".glb") {
      back = read_glb(path);
      // glTF puts the texture origin top-left: v is stored as 1 - v (what glTF viewers and
      // Blender's importer expect), and VTK's reader hands it back as stored.
      for (int f = 0; f < back.UV.rows(); ++f)
        for (int c = 0; c < 3; ++c) back.UV(f, 2 * c + 1) = 1.0 - back.UV(f, 2 * c + 1);
    } else {
      ASSERT_TRUE(read_mesh(path, back).ok()) << ext;
    }
    ASSERT_EQ(back.num_faces(), mesh.num_faces()) << ext;
    const bool uv = ext == ".obj" || ext == ".glb" || ext == ".ply";
    EXPECT_EQ(back.has_uv(), uv) << ext;
    expect_same_triangles(back, mesh, uv, ext == ".glb" || ext == ".ply" ? 1e-6 : 0.0, ext);  // UVs as floats
    if (ext == ".obj" || ext == ".off") {  // text with 17 digits: exact, same numbering
      EXPECT_EQ(back.V, mesh.V) << ext;
      EXPECT_EQ(back.F, mesh.F) << ext;
      if (uv) EXPECT_EQ(back.UV, mesh.UV);
    }
    if (ext == ".glb") EXPECT_EQ(back.num_vertices(), 3 * mesh.num_faces());  // every corner its own UV
    else EXPECT_EQ(back.num_vertices(), mesh.num_vertices()) << ext;
  }
}

TEST(SurfaceWriters, PointsOutsideTheShellLeaveWithTheirTriangles) {
  const TriMesh mesh = make_planar_patch(4, 4);
  vtkSmartPointer<vtkPolyData> poly = trimesh_to_polydata(mesh);
  vtkNew<vtkUnsignedCharArray> outside;
  outside->SetName("Outside");
  outside->SetNumberOfTuples(mesh.num_vertices());
  int flagged = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const bool out = mesh.V(v, 0) < 0.2;  // the column x = 0
    outside->SetValue(v, out);
    flagged += out;
  }
  ASSERT_GT(flagged, 0);
  poly->GetPointData()->AddArray(outside);
  int inside_faces = 0;
  for (int f = 0; f < mesh.num_faces(); ++f)
    inside_faces += mesh.V(mesh.F(f, 0), 0) > 0.2 && mesh.V(mesh.F(f, 1), 0) > 0.2 && mesh.V(mesh.F(f, 2), 0) > 0.2;
  const std::string path = (test::scratch_dir("SurfaceWritersOutside") / "m.obj").string();
  ASSERT_TRUE(write_surface_file(path, poly).ok());
  TriMesh back;
  ASSERT_TRUE(read_mesh(path, back).ok());
  EXPECT_EQ(back.num_faces(), inside_faces);
  EXPECT_EQ(back.num_vertices(), mesh.num_vertices() - flagged);
  EXPECT_GT(back.V.col(0).minCoeff(), 0.2);
}

TEST(SurfaceWriters, RefusesNoTrianglesAndUnknownExtensions) {
  const auto dir = test::scratch_dir("SurfaceWritersRefuse");
  vtkNew<vtkPolyData> empty;
  const Status a = write_surface_file((dir / "e.stl").string(), empty);
  EXPECT_FALSE(a.ok());
  EXPECT_NE(a.message.find("no triangle"), std::string::npos) << a.message;
  EXPECT_FALSE(std::filesystem::exists(dir / "e.stl"));
  const Status b = write_surface_file((dir / "m.xyz").string(), trimesh_to_polydata(make_planar_patch(2, 2)));
  EXPECT_FALSE(b.ok());
  EXPECT_NE(b.message.find("'.xyz'"), std::string::npos) << b.message;
}

}  // namespace
}  // namespace shellmaps
