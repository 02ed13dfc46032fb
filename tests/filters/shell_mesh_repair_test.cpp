// Tests for filters/vtkShellMeshRepair: an icosphere with duplicated and flipped faces comes out
// as the icosphere with the counts in field data (and passes Shell Generator); a Moebius strip
// fails with the error naming an edge and an empty output.
#include "filters/vtkShellMeshRepair.h"

#include <gtest/gtest.h>

#include "core/mesh/mesh_checks.h"
#include "core/mesh/procedural_meshes.h"
#include "filters/vtkShellGenerator.h"
#include "moebius_strip.h"
#include "readers/trimesh_polydata.h"
#include "support/algorithm_recorder.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

using namespace shellmaps;

namespace {
double field(vtkPolyData* p, const char* name) {
  vtkDataArray* a = p->GetFieldData()->GetArray(name);
  return a ? a->GetTuple1(0) : -1;
}
}  // namespace

TEST(ShellMeshRepair, RepairsDuplicatesAndOrientationWithCounts) {
  const TriMesh good = make_icosphere(1);
  TriMesh m = good;
  const int nf = good.num_faces();
  m.F.conservativeResize(nf + 2, 3);
  m.F.row(nf) = good.F.row(4);
  m.F.row(nf + 1) = good.F.row(9);
  std::swap(m.F(30, 1), m.F(30, 2));
  vtkNew<vtkShellMeshRepair> repair;
  repair->SetInputData(trimesh_to_polydata(m));
  test::Recorder rec(repair);
  repair->Update();
  ASSERT_TRUE(rec.errors.empty()) << rec.all();
  vtkPolyData* out = repair->GetOutput();
  EXPECT_EQ(field(out, "DuplicateFaces"), 2);
  EXPECT_EQ(field(out, "ReorientedFaces"), 1);
  EXPECT_EQ(field(out, "NonManifoldEdges"), 0);
  TriMesh back;
  ASSERT_TRUE(polydata_to_trimesh(out, back).ok());
  EXPECT_EQ(back.F, good.F);
  EXPECT_TRUE(validate_for_shell(back).ok());
  ASSERT_FALSE(rec.progress.empty());
  EXPECT_EQ(rec.progress.back(), 1.0);
  // Straight into the generator.
  vtkNew<vtkShellGenerator> gen;
  gen->SetInputConnection(repair->GetOutputPort());
  gen->SetMethod(vtkShellGenerator::NORMAL);
  gen->Update();
  EXPECT_EQ(gen->GetOutput()->GetNumberOfCells(), 3 * nf);
}

TEST(ShellMeshRepair, AMoebiusStripFailsNamingAnEdge) {
  vtkNew<vtkShellMeshRepair> repair;
  repair->SetInputData(trimesh_to_polydata(test::moebius_strip(9)));
  test::Recorder rec(repair);
  repair->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, rec.on_error);
  repair->Update();
  ASSERT_FALSE(rec.errors.empty());
  EXPECT_NE(rec.all().find("not orientable"), std::string::npos) << rec.all();
  EXPECT_NE(rec.all().find("edge ("), std::string::npos) << rec.all();
  EXPECT_EQ(repair->GetOutput()->GetNumberOfCells(), 0);
}

// Two spheres passing through each other: Shell Generator refuses them (the base crosses
// itself); with SelfIntersections the filter replaces them by their union, counted in field
// data, which the generator takes. Off, the crossing is left as it is.
TEST(ShellMeshRepair, SelfIntersectionsUnitesPartsThatCross) {
  const TriMesh a = make_icosphere(2);
  TriMesh m;
  m.V.resize(2 * a.num_vertices(), 3);
  m.V << a.V, (a.V.rowwise() + Eigen::RowVector3d(1.0, 0.1, 0.05));
  m.F.resize(2 * a.num_faces(), 3);
  m.F << a.F, (a.F.array() + a.num_vertices()).matrix();
  for (const bool on : {false, true}) {
    vtkNew<vtkShellMeshRepair> repair;
    repair->SetInputData(trimesh_to_polydata(m));
    repair->SetSelfIntersections(on);
    test::Recorder rec(repair);
    repair->Update();
    ASSERT_TRUE(rec.errors.empty()) << rec.all();
    vtkPolyData* out = repair->GetOutput();
    EXPECT_EQ(field(out, "UnitedParts"), on ? 2 : 0);
    EXPECT_EQ(out->GetNumberOfPolys() == m.num_faces(), !on);
    vtkNew<vtkShellGenerator> gen;
    gen->SetInputConnection(repair->GetOutputPort());
    gen->SetHeight(0.02);
    test::Recorder grec(gen);
    gen->Update();
    EXPECT_EQ(grec.errors.empty(), on) << grec.all();
  }
}
