// Tests of filters/vtkShellGenerator.h: the output contract (arrays, sizes, layer-major
// points), the offset-surface port, progress events, and bad input failing RequestData
// with an error naming the element.
#include "vtkShellGenerator.h"

#include <gtest/gtest.h>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>

#include <string>
#include <vector>

#include "core/mesh/procedural_meshes.h"
#include "core/generation/shell_generation.h"
#include "filters/shell_array_names.h"
#include "readers/trimesh_polydata.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"
#include "support/algorithm_recorder.h"

namespace shellmaps {
namespace {

using test::Recorder;

vtkSmartPointer<vtkPolyData> poly(const TriMesh& m) { return trimesh_to_polydata(m); }

std::string field_string(vtkFieldData* fd, const char* name) {
  auto* a = vtkStringArray::SafeDownCast(fd->GetAbstractArray(name));
  return a && a->GetNumberOfValues() > 0 ? a->GetValue(0) : std::string();
}

class ShellGeneratorMethods : public ::testing::TestWithParam<int> {};

TEST_P(ShellGeneratorMethods, OutputContractIsPresentAndSized) {
  const TriMesh m = make_icosphere(2);
  const int n = m.num_vertices(), F = m.num_faces(), k = 3;
  vtkNew<vtkShellGenerator> gen;
  gen->SetInputData(poly(m));
  gen->SetMethod(GetParam());
  gen->SetLayers(k);
  gen->SetHeight(0.05);
  Recorder rec(gen);
  gen->Update();
  ASSERT_TRUE(rec.errors.empty()) << rec.all();
  vtkUnstructuredGrid* g = gen->GetOutput();
  ASSERT_EQ(g->GetNumberOfPoints(), (k + 1) * n);
  ASSERT_EQ(g->GetNumberOfCells(), 3 * k * F);
  for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c) ASSERT_EQ(g->GetCellType(c), VTK_TETRA) << c;

  vtkDataArray* tc = g->GetCellData()->GetArray(arrays::TextureCorners);
  vtkDataArray* prism = g->GetCellData()->GetArray(arrays::PrismId);
  vtkDataArray* cell_layer = g->GetCellData()->GetArray(arrays::Layer);
  vtkDataArray* base_id = g->GetPointData()->GetArray(arrays::BaseVertexId);
  vtkDataArray* point_layer = g->GetPointData()->GetArray(arrays::Layer);
  ASSERT_TRUE(tc && prism && cell_layer && base_id && point_layer);
  EXPECT_EQ(tc->GetNumberOfComponents(), 12);
  EXPECT_EQ(tc->GetNumberOfTuples(), 3 * k * F);
  EXPECT_EQ(prism->GetNumberOfTuples(), 3 * k * F);
  EXPECT_EQ(cell_layer->GetNumberOfTuples(), 3 * k * F);
  // Tet 3 (l F + f) + j belongs to prism f of layer l.
  for (vtkIdType t = 0; t < g->GetNumberOfCells(); ++t) {
    ASSERT_EQ(prism->GetTuple1(t), (t / 3) % F) << t;
    ASSERT_EQ(cell_layer->GetTuple1(t), (t / 3) / F) << t;
  }
  // Points layer-major: point l n + i is shell vertex (l, i); layer 0 is the input.
  for (int l = 0; l <= k; ++l)
    for (int i = 0; i < n; ++i) {
      const vtkIdType p = static_cast<vtkIdType>(l) * n + i;
      ASSERT_EQ(base_id->GetTuple1(p), i);
      ASSERT_EQ(point_layer->GetTuple1(p), l);
      if (l == 0) {
        double x[3];
        g->GetPoint(p, x);
        EXPECT_NEAR((Eigen::RowVector3d(x[0], x[1], x[2]) - m.V.row(i)).norm(), 0.0, 1e-12);
      }
    }
  vtkFieldData* fd = g->GetFieldData();
  const char* names[] = {"poisson", "poisson-lsq", "normal", "distance-gradient", "barrier"};
  EXPECT_EQ(field_string(fd, arrays::Method), names[GetParam()]);
  EXPECT_EQ(field_string(fd, arrays::TextureSpace), "atlas");  // auto: no UVs on the icosphere, so the atlas
  ASSERT_TRUE(fd->GetArray(arrays::Height) && fd->GetArray(arrays::Layers));
  EXPECT_EQ(fd->GetArray(arrays::Layers)->GetTuple1(0), k);
  const double diag = (m.V.colwise().maxCoeff() - m.V.colwise().minCoeff()).norm();
  EXPECT_NEAR(fd->GetArray(arrays::Height)->GetTuple1(0), 0.05 * diag, 1e-12);
  for (const char* t : {"TimeAssemble", "TimeFactor", "TimeSolve", "TimeTotal"}) {
    ASSERT_TRUE(fd->GetArray(t)) << t;
    EXPECT_GE(fd->GetArray(t)->GetTuple1(0), 0.0) << t;
  }
  if (GetParam() == vtkShellGenerator::BARRIER) {  // issue 9: the descent's figures
    ASSERT_TRUE(fd->GetArray("BarrierIterations") && fd->GetArray("EnergyStart") && fd->GetArray("EnergyEnd"));
    EXPECT_GE(fd->GetArray("BarrierIterations")->GetTuple1(0), 1.0);
    EXPECT_LE(fd->GetArray("EnergyEnd")->GetTuple1(0), fd->GetArray("EnergyStart")->GetTuple1(0));
  } else {
    EXPECT_EQ(fd->GetArray("BarrierIterations"), nullptr);
  }

  // Port 1 is the top layer with the base connectivity.
  vtkPolyData* top = gen->GetOffsetSurface();
  ASSERT_EQ(top->GetNumberOfPoints(), n);
  ASSERT_EQ(top->GetNumberOfCells(), F);
  for (int i = 0; i < n; ++i) {
    double a[3], b[3];
    top->GetPoint(i, a);
    g->GetPoint(static_cast<vtkIdType>(k) * n + i, b);
    EXPECT_EQ(a[0], b[0]);
    EXPECT_EQ(a[1], b[1]);
    EXPECT_EQ(a[2], b[2]);
  }
  for (vtkIdType f = 0; f < F; ++f) {
    vtkIdType npts;
    const vtkIdType* pts;
    top->GetCellPoints(f, npts, pts);
    ASSERT_EQ(npts, 3);
    for (int j = 0; j < 3; ++j) EXPECT_EQ(pts[j], m.F(f, j));
  }

  // Progress: emitted, non-decreasing, ending at 1.
  ASSERT_GE(rec.progress.size(), 3u);
  for (size_t j = 1; j < rec.progress.size(); ++j) EXPECT_GE(rec.progress[j], rec.progress[j - 1]);
  EXPECT_EQ(rec.progress.back(), 1.0);
}

INSTANTIATE_TEST_SUITE_P(AllMethods, ShellGeneratorMethods, ::testing::Values(0, 1, 2, 3, 4));

TEST(ShellGenerator, PlanarPatchUvShellIsExactlyVPlusHN) {
  const TriMesh m = make_planar_patch(4, 3);  // has per-corner UVs: texture space auto -> uv
  const int n = m.num_vertices();
  vtkNew<vtkShellGenerator> gen;
  gen->SetInputData(poly(m));
  gen->SetMethod(vtkShellGenerator::NORMAL);
  gen->HeightIsFractionOff();
  gen->SetHeight(0.25);
  gen->Update();
  vtkUnstructuredGrid* g = gen->GetOutput();
  ASSERT_EQ(g->GetNumberOfPoints(), 2 * n);
  EXPECT_EQ(field_string(g->GetFieldData(), arrays::TextureSpace), "uv");
  for (int i = 0; i < n; ++i) {
    double x[3];
    g->GetPoint(n + i, x);
    EXPECT_NEAR((Eigen::RowVector3d(x[0], x[1], x[2]) - m.V.row(i) - Eigen::RowVector3d(0, 0, 0.25)).norm(), 0, 1e-12);
  }
}

TEST(ShellGenerator, ConstantHeightArrayEqualsTheGlobalHeight) {
  const TriMesh m = make_icosphere(1);
  auto p = poly(m);
  vtkNew<vtkDoubleArray> h;
  h->SetName("thickness");
  h->SetNumberOfTuples(m.num_vertices());
  h->Fill(0.2);
  p->GetPointData()->AddArray(h);
  vtkNew<vtkShellGenerator> a, b, c;
  for (vtkShellGenerator* gen : {a.Get(), b.Get(), c.Get()}) {
    gen->SetInputData(p);
    gen->SetMethod(vtkShellGenerator::DISTANCE_GRADIENT);
    gen->HeightIsFractionOff();
    gen->SetHeight(0.2);
  }
  b->SetHeightArrayName("thickness");
  c->SetHeightArrayName("None");  // the plugin's "no array" choice: the global height
  a->Update();
  b->Update();
  c->Update();
  ASSERT_EQ(a->GetOutput()->GetNumberOfPoints(), c->GetOutput()->GetNumberOfPoints());
  for (vtkIdType i = 0; i < a->GetOutput()->GetNumberOfPoints(); ++i) {
    double x[3], y[3];
    a->GetOutput()->GetPoint(i, x);
    c->GetOutput()->GetPoint(i, y);
    EXPECT_EQ(x[0], y[0]);
    EXPECT_EQ(x[1], y[1]);
    EXPECT_EQ(x[2], y[2]);
  }
  ASSERT_EQ(a->GetOutput()->GetNumberOfPoints(), b->GetOutput()->GetNumberOfPoints());
  for (vtkIdType i = 0; i < a->GetOutput()->GetNumberOfPoints(); ++i) {
    double x[3], y[3];
    a->GetOutput()->GetPoint(i, x);
    b->GetOutput()->GetPoint(i, y);
    EXPECT_NEAR(x[0] - y[0], 0, 1e-12);
    EXPECT_NEAR(x[1] - y[1], 0, 1e-12);
    EXPECT_NEAR(x[2] - y[2], 0, 1e-12);
  }
}

// Runs the generator on bad input and returns the error messages (expecting a failure).
std::string expect_failure(vtkPolyData* input, double height = 0.1, const char* height_array = nullptr) {
  vtkNew<vtkShellGenerator> gen;
  gen->SetInputData(input);
  gen->SetMethod(vtkShellGenerator::NORMAL);
  gen->SetHeight(height);
  if (height_array) gen->SetHeightArrayName(height_array);
  Recorder rec(gen);
  gen->Update();
  EXPECT_FALSE(rec.errors.empty());
  EXPECT_EQ(gen->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(std::string(gen->GetLastErrorMessage()).empty(), rec.errors.empty());
  return rec.all();
}

TEST(ShellGenerator, NonManifoldEdgeFailsNamingTheEdge) {
  // Two tetrahedra's surfaces sharing the edge (0, 1): four faces on that edge.
  TriMesh m;
  m.V.resize(6, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, 0.3, 1, 0.5, -1, 0, 0.5, -0.3, -1;
  m.F.resize(8, 3);
  m.F << 0, 2, 1, 0, 1, 3, 1, 2, 3, 2, 0, 3,  // tet (0, 1, 2, 3)
      0, 1, 4, 0, 5, 1, 1, 5, 4, 4, 5, 0;     // tet (0, 1, 4, 5)
  const std::string err = expect_failure(poly(m));
  EXPECT_NE(err.find("edge"), std::string::npos) << err;
  EXPECT_TRUE(err.find("(0, 1)") != std::string::npos || err.find("0-1") != std::string::npos ||
              err.find("0 1") != std::string::npos || err.find("(0,1)") != std::string::npos)
      << err;
}

TEST(ShellGenerator, DegenerateFaceFailsNamingTheFace) {
  TriMesh m = make_icosphere(1);
  // Collapse face 7 by moving one of its corners onto another: zero area.
  const int f = 7;
  m.V.row(m.F(f, 2)) = 0.5 * (m.V.row(m.F(f, 0)) + m.V.row(m.F(f, 1)));
  const std::string err = expect_failure(poly(m));
  EXPECT_NE(err.find("face " + std::to_string(f)), std::string::npos) << err;
}

TEST(ShellGenerator, ZeroHeightFails) {
  const std::string err = expect_failure(poly(make_icosphere(1)), 0.0);
  EXPECT_NE(err.find("height"), std::string::npos) << err;
}

TEST(ShellGenerator, BadHeightArrayFailsNamingTheVertex) {
  const TriMesh m = make_icosphere(1);
  auto p = poly(m);
  vtkNew<vtkDoubleArray> h;
  h->SetName("thickness");
  h->SetNumberOfTuples(m.num_vertices());
  h->Fill(0.1);
  h->SetValue(5, -0.1);
  p->GetPointData()->AddArray(h);
  std::string err = expect_failure(p, 0.1, "thickness");
  EXPECT_NE(err.find("vertex 5"), std::string::npos) << err;
  err = expect_failure(p, 0.1, "no-such-array");
  EXPECT_NE(err.find("no-such-array"), std::string::npos) << err;
}

TEST(ShellGenerator, UvTextureSpaceWithoutUvsFails) {
  vtkNew<vtkShellGenerator> gen;
  gen->SetInputData(poly(make_icosphere(1)));
  gen->SetTextureSpace(vtkShellGenerator::TEXTURE_UV);
  Recorder rec(gen);
  gen->Update();
  ASSERT_EQ(rec.errors.size(), 1u);
  EXPECT_NE(rec.errors[0].find("uv"), std::string::npos);
}

TEST(ShellGenerator, AbortDuringTheRunLeavesAnEmptyOutputWithoutError) {
  vtkNew<vtkShellGenerator> gen;
  gen->SetInputData(poly(make_icosphere(3)));
  gen->SetMethod(vtkShellGenerator::DISTANCE_GRADIENT);
  vtkNew<vtkCallbackCommand> abort_at_start;
  abort_at_start->SetClientData(gen.Get());
  abort_at_start->SetCallback([](vtkObject*, unsigned long, void* self, void* data) {
    if (*static_cast<double*>(data) > 0.0) static_cast<vtkShellGenerator*>(self)->SetAbortExecute(1);
  });
  gen->AddObserver(vtkCommand::ProgressEvent, abort_at_start);
  Recorder rec(gen);
  gen->Update();
  EXPECT_TRUE(rec.errors.empty()) << rec.all();
  EXPECT_EQ(gen->GetOutput()->GetNumberOfCells(), 0);
}

// default_values of every property of the plugin's ShellGenerator.xml, by property name.
static std::map<std::string, std::string> xml_default_values() {
  std::ifstream in(std::string(SHELLMAPS_SOURCE_DIR) + "/paraview_plugin/ShellMaps/xml/ShellGenerator.xml");
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::regex property(R"re(<\w+VectorProperty\s+name="(\w+)"[^>]*\sdefault_values="([^"]*)")re");
  std::map<std::string, std::string> out;
  for (std::sregex_iterator it(xml.begin(), xml.end(), property), e; it != e; ++it) out[(*it)[1]] = (*it)[2];
  return out;
}

TEST(ShellGenerator, PluginXmlDefaultsAreCoresAndTheFiltersOwn) {
  // The filter reads core's ShellOptions for these; the XML keeps them as literals.
  const std::map<std::string, std::string> xml = xml_default_values();
  ASSERT_EQ(xml.size(), 12u) << "properties with default_values in ShellGenerator.xml";
  const shellmaps::ShellOptions core;
  vtkNew<vtkShellGenerator> g;
  auto number = [&](const char* name) {
    EXPECT_EQ(xml.count(name), 1u) << name;
    return xml.count(name) ? std::stod(xml.at(name)) : std::nan("");
  };
  EXPECT_EQ(number("Method"), static_cast<int>(core.method));
  EXPECT_EQ(number("Height"), core.height);
  EXPECT_EQ(number("HeightIsFraction"), core.height_is_fraction ? 1.0 : 0.0);
  EXPECT_EQ(number("Layers"), core.layers);
  EXPECT_EQ(number("BarrierIterations"), core.barrier.max_iterations);
  EXPECT_EQ(number("BarrierTolerance"), core.barrier.tolerance);
  EXPECT_EQ(number("MaxHeightRatio"), core.max_height_ratio);
  // The filter's own choices.
  EXPECT_EQ(number("PreventIntersections"), g->GetPreventIntersections() ? 1.0 : 0.0);
  EXPECT_EQ(number("TextureSpace"), g->GetTextureSpace());
  EXPECT_EQ(number("Solver"), g->GetSolver());
  EXPECT_EQ(number("MaxGatheredFaces"), g->GetMaxGatheredFaces());
  EXPECT_EQ(xml.at("HeightArrayName"), "");
  // And the filter starts from core's values.
  EXPECT_EQ(g->GetMethod(), static_cast<int>(core.method));
  EXPECT_EQ(g->GetHeight(), core.height);
  EXPECT_EQ(g->GetBarrierIterations(), core.barrier.max_iterations);
  EXPECT_EQ(g->GetBarrierTolerance(), core.barrier.tolerance);
  EXPECT_EQ(g->GetMaxHeightRatio(), core.max_height_ratio);
}

TEST(ShellGenerator, PropertiesClampAndPrint) {
  vtkNew<vtkShellGenerator> gen;
  gen->SetLayers(0);
  EXPECT_EQ(gen->GetLayers(), 1);
  gen->SetTextureSpace(7);
  EXPECT_EQ(gen->GetTextureSpace(), vtkShellGenerator::TEXTURE_ATLAS);  // the largest kind
  gen->SetHeight(-1);
  EXPECT_EQ(gen->GetHeight(), 0.0);
  EXPECT_TRUE(gen->GetHeightIsFraction());
  std::ostringstream os;
  gen->Print(os);
  for (const char* p : {"Method", "Height", "HeightIsFraction", "HeightArrayName", "Layers", "TextureSpace",
                        "PreventIntersections", "BarrierIterations", "BarrierTolerance"})
    EXPECT_NE(os.str().find(p), std::string::npos) << p;
}

}  // namespace
}  // namespace shellmaps
