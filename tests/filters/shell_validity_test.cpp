// vtkShellValidity: the cell flags and field counts match the core detector on the same
// shell, a valid shell is reported valid, and a non-shell grid is an error.
#include "filters/vtkShellValidity.h"

#include <gtest/gtest.h>

#include "core/mesh/procedural_meshes.h"
#include "core/validity/shell_intersections.h"
#include "filters/shell_grid.h"
#include "hand_shell.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

using namespace shellmaps;

namespace {

Shell sphere_shell(bool dent) {
  const TriMesh m = make_icosphere(2);
  MatrixX3d top = m.V * 1.2;
  if (dent) top.row(11) = m.V.row(11) * 0.6;
  Shell s = test::hand_shell(m, {top});
  s.texture_corners = MatrixX12d::Zero(s.num_tets(), 12);
  return s;
}

double field(vtkUnstructuredGrid* g, const char* name) {
  vtkDataArray* a = g->GetFieldData()->GetArray(name);
  return a ? a->GetTuple1(0) : -1;
}

}  // namespace

TEST(ShellValidity, ValidShellIsReportedValid) {
  const Shell s = sphere_shell(false);
  vtkNew<vtkShellValidity> f;
  f->SetInputData(shell_to_grid(s, {"normal", "intrinsic"}));
  f->Update();
  vtkUnstructuredGrid* out = f->GetOutput();
  ASSERT_EQ(out->GetNumberOfCells(), s.num_tets());
  EXPECT_EQ(field(out, "Valid"), 1);
  EXPECT_EQ(field(out, "InvertedTets"), 0);
  EXPECT_EQ(field(out, "OffsetSelfIntersections"), 0);
  EXPECT_EQ(field(out, "OffsetBaseIntersections"), 0);
  vtkDataArray* any = out->GetCellData()->GetArray("Offending");
  ASSERT_NE(any, nullptr);
  EXPECT_EQ(any->GetRange()[1], 0);
}

TEST(ShellValidity, FlagsMatchTheCoreDetector) {
  const Shell s = sphere_shell(true);
  const ShellIntersections r = detect_shell_intersections(s);
  ASSERT_FALSE(r.valid());
  vtkNew<vtkShellValidity> f;
  f->SetInputData(shell_to_grid(s, {"normal", "intrinsic"}));
  f->Update();
  vtkUnstructuredGrid* out = f->GetOutput();
  EXPECT_EQ(field(out, "Valid"), 0);
  EXPECT_EQ(field(out, "InvertedTets"), r.num_inverted_tets());
  EXPECT_EQ(field(out, "OffsetSelfIntersections"), r.offset_self_intersections());
  EXPECT_EQ(field(out, "OffsetBaseIntersections"), r.offset_base_intersections());
  vtkDataArray* inv = out->GetCellData()->GetArray("InvertedTet");
  vtkDataArray* base = out->GetCellData()->GetArray("BaseIntersectingFace");
  ASSERT_TRUE(inv && base);
  int flagged = 0;
  for (vtkIdType t = 0; t < out->GetNumberOfCells(); ++t) {
    const bool expected = std::binary_search(r.inverted_tets.begin(), r.inverted_tets.end(), static_cast<int>(t));
    EXPECT_EQ(inv->GetTuple1(t) != 0, expected) << "tet " << t;
    flagged += base->GetTuple1(t) != 0;
  }
  // Each offending offset face flags the three tets of its prism.
  std::vector<int> faces;
  for (const FacePair& p : r.base_pairs) faces.push_back(p.face_a);
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  EXPECT_EQ(flagged, 3 * static_cast<int>(faces.size()));
}

TEST(ShellValidity, NonShellGridIsAnError) {
  vtkNew<vtkUnstructuredGrid> g;
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(0, 0, 0);
  g->SetPoints(pts);
  vtkNew<vtkShellValidity> f;
  f->SetInputData(g);
  f->GlobalWarningDisplayOff();
  f->Update();
  f->GlobalWarningDisplayOn();
  EXPECT_EQ(f->GetOutput()->GetFieldData()->GetArray("Valid"), nullptr);
}

#include "filters/vtkShellGenerator.h"
#include "readers/trimesh_polydata.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

TEST(ShellValidity, GeneratorPreventsIntersectionsByDefault) {
  const TriMesh m = make_bumpy_sphere(3, 0.4, 3.0);
  auto run = [&](bool prevent) {
    vtkNew<vtkShellGenerator> gen;
    vtkSmartPointer<vtkPolyData> pd = trimesh_to_polydata(m);
    gen->SetInputData(pd);
    gen->SetMethod(vtkShellGenerator::NORMAL);
    gen->SetHeight(0.15);
    if (!prevent) gen->PreventIntersectionsOff();
    vtkNew<vtkShellValidity> check;
    check->SetInputConnection(gen->GetOutputPort());
    check->Update();
    vtkSmartPointer<vtkUnstructuredGrid> out = check->GetOutput();
    return out;
  };
  vtkNew<vtkShellGenerator> probe;
  EXPECT_TRUE(probe->GetPreventIntersections());
  auto on = run(true), off = run(false);
  EXPECT_EQ(field(off, "Valid"), 0);  // the plain normal offset intersects at this height
  EXPECT_EQ(field(on, "Valid"), 1);
  vtkDataArray* ph = on->GetPointData()->GetArray("AchievedHeight");
  vtkDataArray* ch = on->GetCellData()->GetArray("AchievedHeight");
  ASSERT_TRUE(ph && ch);
  const double h = field(on, "HeightAbsolute");
  EXPECT_GT(h, 0);
  EXPECT_NEAR(ph->GetRange()[1], h, 1e-12 * h);  // some vertices keep the full height
  EXPECT_LT(ph->GetRange()[0], h);               // some were lowered
  EXPECT_GT(ph->GetRange()[0], 0);
  EXPECT_LT(field(on, "MinAchievedHeightFraction"), 1.0);
  EXPECT_GT(field(on, "PreventionIterations"), 1);
  EXPECT_EQ(off->GetPointData()->GetArray("AchievedHeight"), nullptr);
}
