// Tests for filters/vtkShellVolumeTexture: on the shell of a planar unit patch (normal offset,
// UVs = x, y: the inverse map is (x, y, z) -> (x, y, z H / h), H = h) an image of a linear
// function of the tile coordinates is reproduced at every inside point, outside points carry
// vtkGhostType HIDDENPOINT, the counts are in the field data, the shell output carries the
// texture at its points, and a grid without texture corners fails with a message.
#include "filters/vtkShellVolumeTexture.h"

#include <gtest/gtest.h>

#include "filters/shell_grid.h"
#include "support/planar_uv_shell.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

using namespace shellmaps;

namespace {

TEST(ShellVolumeTexture, LinearImageIsReproducedInsideOutsideIsHidden) {
  const ShellResult r = test::planar_uv_shell(4);
  ASSERT_TRUE(r.status.ok());
  const double h = r.height;
  vtkNew<vtkImageData> image;  // 3 x 3 x 2 samples with spacing 7 (ignored: stretched onto the tile)
  image->SetDimensions(3, 3, 2);
  image->SetSpacing(7, 7, 7);
  vtkNew<vtkFloatArray> f;
  f->SetName("f");
  f->SetNumberOfTuples(18);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) f->SetValue((k * 3 + j) * 3 + i, static_cast<float>(i / 2.0 - j + 2.0 * k));  // a - 2 b + 2 c
  image->GetPointData()->SetScalars(f);
  vtkNew<vtkShellVolumeTexture> v;
  v->SetInputData(0, shell_to_grid(r.shell, {"normal", "uv"}));
  v->SetInputData(1, image);
  v->SetSamplingDimensions(21, 17, 6);
  v->Update();
  ASSERT_EQ(v->GetLastErrorMessage(), "");
  auto* out = vtkImageData::SafeDownCast(v->GetOutputDataObject(0));
  ASSERT_NE(out, nullptr);
  vtkDataArray* values = out->GetPointData()->GetArray("VolumeTexture");
  vtkDataArray* ghost = out->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName());
  ASSERT_TRUE(values && ghost);
  long long inside = 0;
  double worst = 0;
  const double tol = 1e-9;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i) {
    double p[3];
    out->GetPoint(i, p);
    const bool in = p[0] > tol && p[0] < 1 - tol && p[1] > tol && p[1] < 1 - tol && p[2] > tol && p[2] < h - tol;
    const bool out_ = p[0] < -tol || p[0] > 1 + tol || p[1] < -tol || p[1] > 1 + tol || p[2] < -tol || p[2] > h + tol;
    const bool hidden = ghost->GetTuple1(i) == vtkDataSetAttributes::HIDDENPOINT;
    if (in) {
      EXPECT_FALSE(hidden) << i;
      worst = std::max(worst, std::abs(values->GetTuple1(i) - (p[0] - 2 * p[1] + 2 * p[2] / h)));
    }
    if (out_) EXPECT_TRUE(hidden) << i;
    inside += !hidden;
  }
  EXPECT_GT(inside, 0);
  EXPECT_LT(worst, 1e-5);
  EXPECT_EQ(out->GetFieldData()->GetArray("InsideVoxels")->GetTuple1(0), inside);
  EXPECT_EQ(out->GetFieldData()->GetArray("Voxels")->GetTuple1(0), out->GetNumberOfPoints());
  int d[3];
  out->GetDimensions(d);
  EXPECT_TRUE(d[0] == 21 && d[1] == 17 && d[2] == 6);
  // The shell output: the texture at each shell point (its texture corner: (x, y, l H)).
  auto* shell = vtkUnstructuredGrid::SafeDownCast(v->GetOutputDataObject(1));
  ASSERT_NE(shell, nullptr);
  vtkDataArray* at = shell->GetPointData()->GetArray("VolumeTexture");
  ASSERT_NE(at, nullptr);
  for (vtkIdType i = 0; i < shell->GetNumberOfPoints(); ++i) {
    double p[3];
    shell->GetPoint(i, p);
    EXPECT_NEAR(at->GetTuple1(i), p[0] - 2 * p[1] + 2 * p[2] / h, 1e-5) << i;
  }
}

TEST(ShellVolumeTexture, NotAShellFailsWithAMessage) {
  const ShellResult r = test::planar_uv_shell(2);
  ASSERT_TRUE(r.status.ok());
  vtkSmartPointer<vtkUnstructuredGrid> g = shell_to_grid(r.shell, {"normal", "uv"});
  g->GetCellData()->RemoveArray("TextureCorners");
  vtkNew<vtkShellVolumeTexture> v;
  v->SetInputData(0, g);
  v->GlobalWarningDisplayOff();
  v->Update();
  v->GlobalWarningDisplayOn();
  EXPECT_NE(v->GetLastErrorMessage().find("TextureCorners"), std::string::npos) << v->GetLastErrorMessage();
}

}  // namespace
