// Tests for filters/vtkTetStretch: agreement with core/stretch/tet_stretch.h on a generated shell,
// the contract's arrays and field data, closed forms through the filter, clear failures.
#include "filters/vtkTetStretch.h"

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "core/mesh/procedural_meshes.h"
#include "core/generation/shell_generation.h"
#include "core/stretch/tet_stretch.h"
#include "filters/shell_array_names.h"
#include "filters/shell_grid.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

namespace {

double field(vtkUnstructuredGrid* g, const char* name) {
  vtkDataArray* a = g->GetFieldData()->GetArray(name);
  EXPECT_NE(a, nullptr) << name;
  return a ? a->GetTuple1(0) : NAN;
}

// A grid of `t` copies of one tet: texture corners the unit corner tet, shell corners A p.
vtkSmartPointer<vtkUnstructuredGrid> mapped_grid(const Eigen::Matrix3d& A, int t, bool with_tc = true) {
  auto g = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> pts;
  vtkNew<vtkDoubleArray> tc;
  tc->SetName(shellmaps::arrays::TextureCorners);
  tc->SetNumberOfComponents(12);
  const Eigen::Vector3d P[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  g->Allocate(t);
  for (int i = 0; i < t; ++i) {
    vtkIdType ids[4];
    double c[12];
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d p = P[k] + Eigen::Vector3d(2.0 * i, 0, 0);
      const Eigen::Vector3d q = A * p;
      ids[k] = pts->InsertNextPoint(q[0], q[1], q[2]);
      for (int d = 0; d < 3; ++d) c[3 * k + d] = p[d];
    }
    g->InsertNextCell(VTK_TETRA, 4, ids);
    tc->InsertNextTuple(c);
  }
  g->SetPoints(pts);
  if (with_tc) g->GetCellData()->AddArray(tc);
  return g;
}

TEST(vtkTetStretch, MatchesCoreOnAGeneratedShell) {
  shellmaps::ShellOptions o;
  o.method = shellmaps::OffsetMethod::Normal;
  o.height = 0.05;
  o.layers = 2;
  const shellmaps::ShellResult r = shellmaps::generate_shell(shellmaps::make_icosphere(2), o);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  auto grid = shellmaps::shell_to_grid(r.shell, {"normal", "intrinsic"});
  vtkNew<vtkTetStretch> f;
  f->SetInputData(grid);
  f->Update();
  vtkUnstructuredGrid* out = f->GetOutput();
  ASSERT_EQ(out->GetNumberOfCells(), r.shell.num_tets());
  const shellmaps::TetStretch s = shellmaps::compute_tet_stretch(r.shell);
  const shellmaps::GlobalStretch g = shellmaps::finalize_stretch(shellmaps::stretch_sums(s));
  for (const char* name : {"L2Stretch", "LinfStretch", "MinSingularValue", "JacobianDeterminant", "ShellVolume",
                           "TextureVolume"})
    ASSERT_NE(out->GetCellData()->GetArray(name), nullptr) << name;
  for (vtkIdType t = 0; t < out->GetNumberOfCells(); t += 7) {
    EXPECT_EQ(out->GetCellData()->GetArray("L2Stretch")->GetTuple1(t), s.l2[t]);
    EXPECT_EQ(out->GetCellData()->GetArray("JacobianDeterminant")->GetTuple1(t), s.det_j[t]);
  }
  EXPECT_EQ(field(out, "GlobalL2Stretch"), g.l2);
  EXPECT_EQ(field(out, "GlobalL2StretchRaw"), g.l2_raw);
  EXPECT_EQ(field(out, "GlobalLinfStretch"), g.linf);
  EXPECT_EQ(field(out, "GlobalLinfStretchRaw"), g.linf_raw);
  EXPECT_EQ(field(out, "InvertedTetCount"), 0.0);
  EXPECT_EQ(field(out, "TetCount"), static_cast<double>(r.shell.num_tets()));
  EXPECT_GE(g.l2, 1.0 - 1e-12);
  // The input's field data (Method, Height, ...) is kept.
  EXPECT_NE(out->GetFieldData()->GetAbstractArray(shellmaps::arrays::Method), nullptr);
}

TEST(vtkTetStretch, DiagonalMapClosedFormThroughTheFilter) {
  const double a = 3.0, b = 1.0, c = 0.5;
  vtkNew<vtkTetStretch> f;
  f->SetInputData(mapped_grid(Eigen::Vector3d(a, b, c).asDiagonal(), 5));
  f->SetNumberOfThreads(2);
  f->Update();
  vtkUnstructuredGrid* out = f->GetOutput();
  const double l2 = std::sqrt((a * a + b * b + c * c) / 3.0);
  EXPECT_NEAR(field(out, "GlobalL2StretchRaw"), l2, 1e-12);
  EXPECT_NEAR(field(out, "GlobalL2Stretch"), l2 / std::cbrt(a * b * c), 1e-12);
  EXPECT_NEAR(field(out, "GlobalLinfStretchRaw"), a, 1e-12);
  EXPECT_NEAR(out->GetCellData()->GetArray("MinSingularValue")->GetTuple1(2), c, 1e-12);
  EXPECT_NEAR(out->GetCellData()->GetArray("ShellVolume")->GetTuple1(0), a * b * c / 6.0, 1e-12);
}

TEST(vtkTetStretch, NormalizedL2StretchIsScaleFreeAndAveragesToTheGlobalFigure) {
  // A similarity of scale 2.5: every tet's L2Stretch is 2.5, its normalized stretch 1.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  vtkNew<vtkTetStretch> f;
  f->SetInputData(mapped_grid(2.5 * R, 4));
  f->Update();
  vtkDataArray* n = f->GetOutput()->GetCellData()->GetArray("NormalizedL2Stretch");
  ASSERT_NE(n, nullptr);
  EXPECT_STREQ(f->GetOutput()->GetCellData()->GetScalars()->GetName(), "NormalizedL2Stretch");
  for (vtkIdType t = 0; t < 4; ++t) {  // points are stored in single precision
    EXPECT_NEAR(f->GetOutput()->GetCellData()->GetArray("L2Stretch")->GetTuple1(t), 2.5, 1e-6);
    EXPECT_NEAR(n->GetTuple1(t), 1.0, 1e-6);
  }
  // On a generated shell: the shell-volume weighted RMS of the per-tet figure is GlobalL2Stretch.
  shellmaps::ShellOptions o;
  o.method = shellmaps::OffsetMethod::Normal;
  o.height = 0.08;
  const shellmaps::ShellResult r = shellmaps::generate_shell(shellmaps::make_icosphere(2), o);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  vtkNew<vtkTetStretch> g;
  g->SetInputData(shellmaps::shell_to_grid(r.shell, {"normal", "intrinsic"}));
  g->Update();
  vtkCellData* cd = g->GetOutput()->GetCellData();
  double sq = 0.0, v = 0.0;
  for (vtkIdType t = 0; t < g->GetOutput()->GetNumberOfCells(); ++t) {
    const double nt = cd->GetArray("NormalizedL2Stretch")->GetTuple1(t), vt = cd->GetArray("ShellVolume")->GetTuple1(t);
    sq += nt * nt * vt;
    v += vt;
  }
  EXPECT_NEAR(std::sqrt(sq / v), field(g->GetOutput(), "GlobalL2Stretch"), 1e-12);
  EXPECT_GT(field(g->GetOutput(), "GlobalL2Stretch"), 1.0);
}

TEST(vtkTetStretch, ReflectionCountsInvertedAndOrientationUndoesIt) {
  auto grid = mapped_grid(Eigen::Vector3d(1, -1, 1).asDiagonal(), 4);
  vtkNew<vtkTetStretch> f;
  f->SetInputData(grid);
  f->Update();
  EXPECT_EQ(field(f->GetOutput(), "InvertedTetCount"), 4.0);
  vtkNew<vtkDoubleArray> o;
  o->SetName(shellmaps::arrays::TextureOrientation);
  for (double v : {-1.0, -1.0, -1.0, 1.0}) o->InsertNextValue(v);
  grid->GetCellData()->AddArray(o);
  f->Modified();
  f->Update();
  EXPECT_EQ(field(f->GetOutput(), "InvertedTetCount"), 1.0);
}

TEST(vtkTetStretch, FailsWithoutTextureCorners) {
  vtkNew<vtkTetStretch> f;
  f->SetInputData(mapped_grid(Eigen::Matrix3d::Identity(), 2, false));
  f->GlobalWarningDisplayOff();
  f->Update();
  f->GlobalWarningDisplayOn();
  EXPECT_EQ(f->GetOutput()->GetCellData()->GetArray("L2Stretch"), nullptr);
  EXPECT_EQ(f->GetOutput()->GetNumberOfCells(), 0);
}

// A mapped grid with one more cell of `type` on points 0, 1, 2 (texture corners zero), and
// whether the filter refused it (no L2Stretch array out).
bool refuses_extra_cell(int type, vtkSmartPointer<vtkUnstructuredGrid>& grid) {
  grid = mapped_grid(Eigen::Matrix3d::Identity(), 2);
  vtkIdType three[3] = {0, 1, 2};
  grid->InsertNextCell(type, 3, three);
  double zero[12] = {};
  grid->GetCellData()->GetArray(shellmaps::arrays::TextureCorners)->InsertNextTuple(zero);
  vtkNew<vtkTetStretch> f;
  f->SetInputData(grid);
  f->GlobalWarningDisplayOff();
  f->Update();
  f->GlobalWarningDisplayOn();
  return f->GetOutput()->GetCellData()->GetArray("L2Stretch") == nullptr;
}

TEST(vtkTetStretch, FailsOnANonTetCell) {
  vtkSmartPointer<vtkUnstructuredGrid> grid;
  EXPECT_TRUE(refuses_extra_cell(VTK_TRIANGLE, grid));
}

// A file's cell types and offsets may disagree: a VTK_TETRA cell of three points (a fuzzed .vtu
// read that far: SIGSEGV reading its fourth point) is refused, by the filter and by grid_to_shell.
TEST(vtkTetStretch, FailsOnATetCellWithoutFourPoints) {
  vtkSmartPointer<vtkUnstructuredGrid> grid;
  EXPECT_TRUE(refuses_extra_cell(VTK_TETRA, grid));
  shellmaps::Shell shell;
  const shellmaps::Status st = shellmaps::grid_to_shell(grid, shell);
  ASSERT_FALSE(st.ok());
  const std::string expected = "tet " + std::to_string(grid->GetNumberOfCells() - 1) + " has 3 points, not 4";
  EXPECT_EQ(st.message, expected);
}

}  // namespace
