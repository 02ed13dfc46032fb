// Tests for filters/vtkTextureAtlas: the output carries the core atlas exactly (CornerUV,
// ChartId, field data), survives an OBJ round trip through write_mesh_file/read_mesh with the
// same charts and seams, reports progress, and fails clearly on a non-manifold mesh.
#include "filters/vtkTextureAtlas.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/mesh/procedural_meshes.h"
#include "core/texture/texture_atlas.h"
#include "core/mesh/uv_charts.h"
#include "readers/read_mesh.h"
#include "readers/write_mesh_file.h"
#include "readers/trimesh_polydata.h"
#include "support/test_paths.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "support/algorithm_recorder.h"

namespace shellmaps {
namespace {

using test::Recorder;

double field(vtkPolyData* p, const char* name) {
  vtkDataArray* a = p->GetFieldData()->GetArray(name);
  EXPECT_NE(a, nullptr) << name;
  return a ? a->GetTuple1(0) : NAN;
}

TEST(vtkTextureAtlas, OutputIsTheCoreAtlas) {
  const TriMesh m = make_torus(1.0, 0.35, 32, 12);
  vtkNew<vtkTextureAtlas> f;
  f->SetInputData(trimesh_to_polydata(m));
  f->SetMaxStretch(1.1);
  Recorder rec(f);
  f->Update();
  ASSERT_TRUE(rec.errors.empty()) << rec.errors[0];
  vtkPolyData* out = f->GetOutput();
  ASSERT_EQ(out->GetNumberOfCells(), m.num_faces());
  ASSERT_EQ(out->GetNumberOfPoints(), m.num_vertices());
  vtkDataArray* uv = out->GetCellData()->GetArray(arrays::CornerUV);
  ASSERT_NE(uv, nullptr);
  EXPECT_EQ(uv->GetNumberOfComponents(), 6);
  TextureAtlasOptions o;
  o.max_stretch = 1.1;
  const TextureAtlas a = compute_texture_atlas(m, o);
  ASSERT_TRUE(a.status.ok());
  TriMesh back;
  ASSERT_TRUE(polydata_to_trimesh(out, back).ok());
  EXPECT_EQ(back.F, m.F);
  EXPECT_EQ(back.V, m.V);
  EXPECT_EQ(back.UV, a.uv);  // deterministic, carried exactly
  vtkDataArray* chart = out->GetCellData()->GetArray("ChartId");
  ASSERT_NE(chart, nullptr);
  for (int c = 0; c < m.num_faces(); ++c) EXPECT_EQ(chart->GetTuple1(c), a.face_chart[c]);
  ASSERT_NE(out->GetCellData()->GetArray("L2Stretch2D"), nullptr);
  EXPECT_EQ(field(out, "Charts"), a.charts);
  EXPECT_DOUBLE_EQ(field(out, "GlobalL2Stretch2D"), a.l2_stretch_2d);
  EXPECT_DOUBLE_EQ(field(out, "GlobalLinfStretch2D"), a.linf_stretch_2d);
  EXPECT_DOUBLE_EQ(field(out, "PackingEfficiency"), a.packing_efficiency);
  EXPECT_LE(a.l2_stretch_2d, 1.1);
  ASSERT_FALSE(rec.progress.empty());
  EXPECT_DOUBLE_EQ(rec.progress.back(), 1.0);
}

TEST(vtkTextureAtlas, ObjRoundTripKeepsChartsAndSeams) {
  const TriMesh m = make_implicit_blob(14);
  vtkNew<vtkTextureAtlas> f;
  f->SetInputData(trimesh_to_polydata(m));
  f->Update();
  TriMesh atlas;
  ASSERT_TRUE(polydata_to_trimesh(f->GetOutput(), atlas).ok());
  ASSERT_TRUE(atlas.has_uv());
  const auto dir = test::scratch_dir("texture_atlas_obj");
  const std::string path = (dir / "atlas.obj").string();
  ASSERT_TRUE(write_mesh_file(path, atlas).ok());
  TriMesh read;
  const Status st = read_mesh(path, read);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_EQ(read.V, atlas.V);
  EXPECT_EQ(read.F, atlas.F);
  EXPECT_EQ(read.UV, atlas.UV);
  const UVCharts a = compute_uv_charts(atlas), b = compute_uv_charts(read);
  EXPECT_EQ(b.count, a.count);
  EXPECT_EQ(b.seam_edges, a.seam_edges);
  EXPECT_EQ(b.face_chart, a.face_chart);
  EXPECT_EQ(b.count, static_cast<int>(field(f->GetOutput(), "Charts")));
  EXPECT_GT(b.seam_edges, 0);
}

TEST(vtkTextureAtlas, NonManifoldInputFailsNamingTheEdge) {
  TriMesh m;
  m.V.resize(5, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1;
  m.F.resize(3, 3);
  m.F << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  vtkNew<vtkTextureAtlas> f;
  f->SetInputData(trimesh_to_polydata(m));
  Recorder rec(f);
  f->Update();
  ASSERT_FALSE(rec.errors.empty());
  EXPECT_NE(rec.errors[0].find("edge (0, 1)"), std::string::npos) << rec.errors[0];
  EXPECT_EQ(f->GetOutput()->GetNumberOfCells(), 0);
}

TEST(vtkTextureAtlas, PropertiesAreClamped) {
  vtkNew<vtkTextureAtlas> f;
  f->SetMaxStretch(0.2);
  EXPECT_EQ(f->GetMaxStretch(), 1.0);
  f->SetGutter(0.5);
  EXPECT_LT(f->GetGutter(), 0.1);
  f->SetMaxCharts(-4);
  EXPECT_EQ(f->GetMaxCharts(), 0);
}

}  // namespace
}  // namespace shellmaps
