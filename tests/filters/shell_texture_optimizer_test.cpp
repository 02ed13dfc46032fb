// Tests for filters/vtkShellTextureOptimizer: agreement with core/texture/texture_optimizer.h, the
// TextureCorners it writes, its field data, progress, clear failures; spot (when present):
// a mirrored-chart UV shell reports no inverted tet and the optimizer lowers its L2n.
#include "filters/vtkShellTextureOptimizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/mesh/procedural_meshes.h"
#include "core/generation/shell_generation.h"
#include "core/mesh/uv_charts.h"
#include "core/stretch/tet_stretch.h"
#include "core/texture/texture_optimizer.h"
#include "filters/shell_array_names.h"
#include "filters/shell_grid.h"
#include "readers/read_mesh.h"
#include "support/test_paths.h"
#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"

namespace {

double field(vtkUnstructuredGrid* g, const char* name) {
  vtkDataArray* a = g->GetFieldData()->GetArray(name);
  EXPECT_NE(a, nullptr) << name;
  return a ? a->GetTuple1(0) : NAN;
}

shellmaps::Shell perturbed_planar_shell(int nx, double amp) {
  shellmaps::ShellOptions o;
  o.method = shellmaps::OffsetMethod::Normal;
  o.height = 0.1;
  o.height_is_fraction = false;
  o.texture = shellmaps::TextureSpaceKind::UV;
  shellmaps::ShellResult r = shellmaps::generate_shell(shellmaps::make_planar_patch(nx, nx), o);
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  shellmaps::Shell s = r.shell;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> U(-amp / nx, amp / nx);
  std::vector<double> d(2 * s.num_points());
  for (double& x : d) x = U(rng);
  for (int t = 0; t < s.num_tets(); ++t)
    for (int q = 0; q < 4; ++q) {
      const int g = s.T(t, q);
      const double x = s.X(g, 0), y = s.X(g, 1);
      if (g < s.base_vertices || x < 1e-9 || y < 1e-9 || x > 1 - 1e-9 || y > 1 - 1e-9) continue;
      s.texture_corners(t, 3 * q) += d[2 * g];
      s.texture_corners(t, 3 * q + 1) += d[2 * g + 1];
    }
  return s;
}

TEST(vtkShellTextureOptimizer, MatchesCoreAndWritesTheNewTextureCorners) {
  const shellmaps::Shell s = perturbed_planar_shell(6, 0.3);
  auto grid = shellmaps::shell_to_grid(s, {"normal", "uv"});
  vtkNew<vtkShellTextureOptimizer> f;
  f->SetInputData(grid);
  f->SetIterations(5);
  f->SetSeed(9);
  double last_progress = -1;
  int progress_events = 0;
  vtkNew<vtkCallbackCommand> cb;
  struct P { double* last; int* count; } pd{&last_progress, &progress_events};
  cb->SetClientData(&pd);
  cb->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    auto* p = static_cast<P*>(client);
    *p->last = *static_cast<double*>(call);
    ++*p->count;
  });
  f->AddObserver(vtkCommand::ProgressEvent, cb);
  f->Update();
  vtkUnstructuredGrid* out = f->GetOutput();
  ASSERT_EQ(out->GetNumberOfCells(), s.num_tets());
  shellmaps::TextureOptimizerOptions o;
  o.iterations = 5;
  o.seed = 9;
  const shellmaps::TextureOptimizerResult r = shellmaps::optimize_texture_space(s, o);
  ASSERT_TRUE(r.status.ok());
  vtkDataArray* tc = out->GetCellData()->GetArray(shellmaps::arrays::TextureCorners);
  ASSERT_NE(tc, nullptr);
  ASSERT_EQ(tc->GetNumberOfComponents(), 12);
  for (vtkIdType t = 0; t < out->GetNumberOfCells(); ++t)
    for (int j = 0; j < 12; ++j) ASSERT_EQ(tc->GetComponent(t, j), r.texture_corners(t, j));
  EXPECT_EQ(field(out, "L2Before"), r.before.l2);
  EXPECT_EQ(field(out, "L2After"), r.after.l2);
  EXPECT_EQ(field(out, "LinfBefore"), r.before.linf);
  EXPECT_EQ(field(out, "LinfAfter"), r.after.linf);
  EXPECT_EQ(field(out, "OptimizerIterations"), 5.0);
  EXPECT_EQ(field(out, "MovedVertices"), static_cast<double>(r.moved_vertices));
  EXPECT_EQ(field(out, "InvertedAfter"), 0.0);
  EXPECT_LT(field(out, "L2After"), field(out, "L2Before"));
  EXPECT_EQ(last_progress, 1.0);
  EXPECT_GE(progress_events, 2);
  // The input is untouched and the contract's other arrays and field data pass through.
  vtkDataArray* tc_in = grid->GetCellData()->GetArray(shellmaps::arrays::TextureCorners);
  for (vtkIdType t = 0; t < grid->GetNumberOfCells(); ++t)
    for (int j = 0; j < 12; ++j) ASSERT_EQ(tc_in->GetComponent(t, j), s.texture_corners(t, j));
  EXPECT_NE(out->GetCellData()->GetArray(shellmaps::arrays::PrismId), nullptr);
  EXPECT_NE(out->GetFieldData()->GetAbstractArray(shellmaps::arrays::Method), nullptr);
  // The output reads back as a shell whose stretch is the reported L2After.
  shellmaps::Shell back;
  ASSERT_TRUE(shellmaps::grid_to_shell(out, back).ok());
  EXPECT_NEAR(shellmaps::finalize_stretch(shellmaps::stretch_sums(shellmaps::compute_tet_stretch(back))).l2,
              field(out, "L2After"), 1e-14);
}

TEST(vtkShellTextureOptimizer, FailsClearlyOnAnIntrinsicShellOrAGridWithoutTextureCorners) {
  shellmaps::ShellOptions o;
  o.method = shellmaps::OffsetMethod::Normal;
  const shellmaps::ShellResult r = shellmaps::generate_shell(shellmaps::make_icosphere(1), o);
  ASSERT_TRUE(r.status.ok());
  for (bool strip : {false, true}) {
    auto grid = shellmaps::shell_to_grid(r.shell, {"normal", "intrinsic"});
    if (strip) grid->GetCellData()->RemoveArray(shellmaps::arrays::TextureCorners);
    vtkNew<vtkShellTextureOptimizer> f;
    f->SetInputData(grid);
    std::string error;
    vtkNew<vtkCallbackCommand> on_error;
    on_error->SetClientData(&error);
    on_error->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
      if (call) *static_cast<std::string*>(client) += static_cast<const char*>(call);
    });
    f->AddObserver(vtkCommand::ErrorEvent, on_error);
    f->Update();
    EXPECT_NE(error.find(strip ? "TextureCorners" : "layered"), std::string::npos) << error;
    EXPECT_EQ(f->GetOutput()->GetNumberOfCells(), 0);
  }
}

TEST(vtkShellTextureOptimizer, SpotMirroredChartsAreNotInvertedAndTheOptimizerHelps) {
  const std::string path = shellmaps::test::shared_mesh("spot_triangulated.obj");
  if (path.empty()) GTEST_SKIP() << "spot_triangulated.obj not present";
  shellmaps::TriMesh mesh;
  ASSERT_TRUE(shellmaps::read_mesh(path, mesh).ok());
  ASSERT_TRUE(mesh.has_uv());
  shellmaps::ShellOptions o;
  o.method = shellmaps::OffsetMethod::Normal;
  o.height = 0.002;  // thin: every offset prism is close to its base triangle raised
  o.texture = shellmaps::TextureSpaceKind::UV;
  const shellmaps::ShellResult sr = shellmaps::generate_shell(mesh, o);
  ASSERT_TRUE(sr.status.ok()) << sr.status.message;
  int mirrored = 0;
  for (int t = 0; t < sr.shell.num_tets(); ++t) mirrored += sr.shell.texture_orientation[t] < 0;
  EXPECT_GT(mirrored, 0);  // spot has a mirrored chart
  // A mirrored chart inverts nothing; only faces folded against their own chart's sign do
  // (spot has one such UV fold), and each folds the three tets of its prism.
  const shellmaps::UVCharts charts = shellmaps::compute_uv_charts(mesh);
  int folded = 0;
  for (int f = 0; f < mesh.num_faces(); ++f)
    folded += shellmaps::signed_uv_area(mesh, f) * charts.chart_sign[charts.face_chart[f]] <= 0;
  const shellmaps::GlobalStretch g =
      shellmaps::finalize_stretch(shellmaps::stretch_sums(shellmaps::compute_tet_stretch(sr.shell)));
  EXPECT_EQ(g.inverted, 3 * folded);
  vtkNew<vtkShellTextureOptimizer> f;
  f->SetInputData(shellmaps::shell_to_grid(sr.shell, {"normal", "uv"}));
  f->SetIterations(1);
  f->Update();
  vtkUnstructuredGrid* out = f->GetOutput();
  EXPECT_NEAR(field(out, "L2Before"), g.l2, 1e-12 * g.l2);
  EXPECT_LT(field(out, "L2After"), field(out, "L2Before"));  // a strict drop: the optimizer did something
  EXPECT_LE(field(out, "InvertedAfter"), static_cast<double>(g.inverted));  // no new inversion
}

}  // namespace
