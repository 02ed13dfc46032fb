// Tests for filters/vtkShellCheckerboard: on a planar unit patch (normal offset, UVs = x, y,
// H = h) the texture point of (x, y, z) is (x, y, z) and the colour is the closed-form parity
// of its cube (cubes of side H/2 by default, shifted down by half a cube in w); points outside
// the shell get -1; a grid that is not a shell is an error.
#include "filters/vtkShellCheckerboard.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "core/mesh/procedural_meshes.h"
#include "core/generation/shell_generation.h"
#include "filters/shell_grid.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

using namespace shellmaps;

namespace {

struct PlaneShell {
  vtkSmartPointer<vtkUnstructuredGrid> grid;
  double h = 0;
};

PlaneShell plane_shell() {
  ShellOptions o;
  o.method = OffsetMethod::Normal;
  o.height = 0.1;
  o.texture = TextureSpaceKind::UV;
  const ShellResult r = generate_shell(make_planar_patch(6, 6), o);
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  return {shell_to_grid(r.shell, {"normal", "uv"}), r.height};
}

vtkSmartPointer<vtkPolyData> cloud(const std::vector<std::array<double, 3>>& pts) {
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> p;
  p->SetDataTypeToDouble();
  for (const auto& q : pts) p->InsertNextPoint(q.data());
  pd->SetPoints(p);
  return pd;
}

TEST(ShellCheckerboard, ColoursMatchTheClosedFormParity) {
  const PlaneShell s = plane_shell();
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0.001, 0.999);
  std::vector<std::array<double, 3>> pts;
  for (int i = 0; i < 500; ++i) pts.push_back({u(rng), u(rng), u(rng) * s.h});
  pts.push_back({0.5, 0.5, 2.0 * s.h});  // above the shell
  pts.push_back({1.5, 0.5, 0.5 * s.h});  // beside it
  vtkNew<vtkShellCheckerboard> f;
  f->SetInputData(0, cloud(pts));
  f->SetInputData(1, s.grid);
  f->Update();
  vtkDataSet* out = vtkDataSet::SafeDownCast(f->GetOutputDataObject(0));
  ASSERT_NE(out, nullptr);
  vtkDataArray* board = out->GetPointData()->GetArray("Checkerboard");
  vtkDataArray* tex = out->GetPointData()->GetArray("TexturePoint");
  ASSERT_TRUE(board && tex);
  const double c = out->GetFieldData()->GetArray("CheckerboardCellSize")->GetTuple1(0);
  EXPECT_NEAR(c, 0.5 * s.h, 1e-12);
  EXPECT_EQ(out->GetFieldData()->GetArray("OutsidePoints")->GetTuple1(0), 2);
  int ones = 0;
  for (int i = 0; i < 500; ++i) {
    const auto& p = pts[i];
    const long long sum = static_cast<long long>(std::floor(p[0] / c)) + static_cast<long long>(std::floor(p[1] / c)) +
                          static_cast<long long>(std::floor((p[2] + 0.5 * c) / c));
    EXPECT_EQ(board->GetTuple1(i), static_cast<double>(((sum % 2) + 2) % 2)) << "point " << i;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(tex->GetComponent(i, k), p[k], 1e-12);
    ones += board->GetTuple1(i) == 1;
  }
  EXPECT_GT(ones, 100);
  EXPECT_LT(ones, 400);
  EXPECT_EQ(board->GetTuple1(500), -1);
  EXPECT_EQ(board->GetTuple1(501), -1);
  // An explicit cell size is used as given.
  f->SetCellSize(0.25);
  f->Update();
  out = vtkDataSet::SafeDownCast(f->GetOutputDataObject(0));
  EXPECT_EQ(out->GetFieldData()->GetArray("CheckerboardCellSize")->GetTuple1(0), 0.25);
}

TEST(ShellCheckerboard, NonShellGridIsAnError) {
  const PlaneShell s = plane_shell();
  vtkNew<vtkUnstructuredGrid> not_a_shell;
  not_a_shell->ShallowCopy(s.grid);
  not_a_shell->GetCellData()->RemoveArray("TextureCorners");
  vtkNew<vtkShellCheckerboard> f;
  f->SetInputData(0, cloud({{0.5, 0.5, 0.01}}));
  f->SetInputData(1, not_a_shell);
  f->GlobalWarningDisplayOff();
  f->Update();
  f->GlobalWarningDisplayOn();
  vtkDataSet* out = vtkDataSet::SafeDownCast(f->GetOutputDataObject(0));
  EXPECT_TRUE(!out || !out->GetPointData()->GetArray("Checkerboard"));
}

}  // namespace
