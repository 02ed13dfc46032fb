// Tests of filters/distributed_shell.h through vtkShellGenerator's Solver property, in one
// process (the 2-rank runs are tests/python/test_mpi_distributed_shell.py and
// tests/distributed/): the distributed solve equals the direct one, the output numbers the
// serial shell, prevention (spec §5) reaches the direct run's heights, and the settings it does
// not serve are refused by name.
#include "filters/distributed_shell.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/mesh/procedural_meshes.h"
#include "readers/trimesh_polydata.h"
#include "support/algorithm_recorder.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkShellGenerator.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

namespace shellmaps {
namespace {

using test::Recorder;

std::string field_text(vtkFieldData* fd, const char* name) {
  auto* a = vtkStringArray::SafeDownCast(fd->GetAbstractArray(name));
  return a && a->GetNumberOfValues() > 0 ? a->GetValue(0) : std::string();
}

vtkSmartPointer<vtkShellGenerator> poisson(const TriMesh& m, int solver, int layers) {
  auto gen = vtkSmartPointer<vtkShellGenerator>::New();
  gen->SetInputData(trimesh_to_polydata(m));
  gen->SetMethod(vtkShellGenerator::POISSON);
  gen->SetSolver(solver);
  gen->SetPreventIntersections(false);
  gen->SetHeight(0.05);
  gen->SetLayers(layers);
  return gen;
}

// The largest distance from a point of `b` (the distributed output) to the point of `a` (the
// direct one) that its GlobalIds names.
double worst_point_distance(vtkUnstructuredGrid* a, vtkUnstructuredGrid* b) {
  vtkDataArray* pid = b->GetPointData()->GetGlobalIds();
  double worst = 0;
  for (vtkIdType p = 0; p < b->GetNumberOfPoints(); ++p) {
    double x[3], y[3];
    a->GetPoint(static_cast<vtkIdType>(pid->GetTuple1(p)), x);
    b->GetPoint(p, y);
    worst = std::max(worst, std::sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) +
                                      (x[2] - y[2]) * (x[2] - y[2])));
  }
  return worst;
}

// Updates the direct and the distributed generator (neither updated again afterwards): their
// errors, one per line, or "".
std::string update_both(vtkShellGenerator* direct, vtkShellGenerator* dist) {
  Recorder rd(direct), rs(dist);
  direct->Update();
  dist->Update();
  return rd.all() + rs.all();
}

TEST(DistributedShell, OneProcessEqualsTheDirectSolve) {
  if (!distributed_solver_available()) GTEST_SKIP() << "built without PETSc";
  const TriMesh m = make_bumpy_sphere(3);
  auto direct = poisson(m, vtkShellGenerator::SOLVER_DIRECT, 2);
  auto dist = poisson(m, vtkShellGenerator::SOLVER_DISTRIBUTED, 2);
  ASSERT_EQ(update_both(direct, dist), "");
  vtkUnstructuredGrid* a = direct->GetOutput();
  vtkUnstructuredGrid* b = dist->GetOutput();
  EXPECT_EQ(field_text(b->GetFieldData(), "Solver"), "distributed");
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  ASSERT_EQ(a->GetNumberOfCells(), b->GetNumberOfCells());
  vtkDataArray* pid = b->GetPointData()->GetGlobalIds();
  vtkDataArray* cid = b->GetCellData()->GetGlobalIds();
  ASSERT_TRUE(pid && cid);
  const double h = b->GetFieldData()->GetArray("HeightAbsolute")->GetTuple1(0);
  EXPECT_LT(worst_point_distance(a, b), 1e-8 * h);
  for (vtkIdType t = 0; t < b->GetNumberOfCells(); ++t) {
    const vtkIdType c = static_cast<vtkIdType>(cid->GetTuple1(t));
    for (int j = 0; j < 4; ++j)
      ASSERT_EQ(static_cast<vtkIdType>(pid->GetTuple1(b->GetCell(t)->GetPointId(j))), a->GetCell(c)->GetPointId(j))
          << "tet " << t;
  }
}

TEST(DistributedShell, RefusesWhatItDoesNotServeByName) {
  const TriMesh m = make_icosphere(2);
  auto gen = poisson(m, vtkShellGenerator::SOLVER_DISTRIBUTED, 1);
  gen->SetTextureSpace(vtkShellGenerator::TEXTURE_LSCM);
  Recorder rec(gen);
  gen->Update();
  ASSERT_FALSE(rec.errors.empty());
  const std::string msg = gen->GetLastErrorMessage();
  if (distributed_solver_available()) {
    EXPECT_NE(msg.find("intrinsic texture space only"), std::string::npos) << msg;
  } else {
    EXPECT_NE(msg.find("unavailable"), std::string::npos) << msg;
  }
  EXPECT_EQ(gen->GetOutput()->GetNumberOfCells(), 0);
}

// The direct path's mesh checks and orientation fix: an inward sphere is turned outward to the
// direct shell, and a non-manifold edge is refused with the direct path's message.
TEST(DistributedShell, ChecksAndOrientsTheMeshAsTheDirectPath) {
  if (!distributed_solver_available()) GTEST_SKIP() << "built without PETSc";
  TriMesh m = make_bumpy_sphere(2);
  for (int f = 0; f < m.num_faces(); ++f) std::swap(m.F(f, 1), m.F(f, 2));
  auto direct = poisson(m, vtkShellGenerator::SOLVER_DIRECT, 1);
  auto dist = poisson(m, vtkShellGenerator::SOLVER_DISTRIBUTED, 1);
  direct->SetTextureSpace(vtkShellGenerator::TEXTURE_INTRINSIC);
  ASSERT_EQ(update_both(direct, dist), "");
  vtkUnstructuredGrid* a = direct->GetOutput();
  vtkUnstructuredGrid* b = dist->GetOutput();
  EXPECT_EQ(b->GetFieldData()->GetArray("ReorientedFaces")->GetTuple1(0), m.num_faces());
  EXPECT_EQ(a->GetFieldData()->GetArray("ReorientedFaces")->GetTuple1(0), m.num_faces());
  EXPECT_LT(worst_point_distance(a, b), 1e-8 * b->GetFieldData()->GetArray("HeightAbsolute")->GetTuple1(0));

  TriMesh bad = make_icosphere(1);  // a third face on edge (F(0,0), F(0,1))
  bad.V.conservativeResize(bad.num_vertices() + 1, 3);
  bad.V.row(bad.num_vertices() - 1) << 0.0, 0.0, 0.0;
  bad.F.conservativeResize(bad.num_faces() + 1, 3);
  bad.F.row(bad.num_faces() - 1) << bad.F(0, 1), bad.F(0, 0), bad.num_vertices() - 1;
  std::string messages[2];
  for (int solver : {vtkShellGenerator::SOLVER_DIRECT, vtkShellGenerator::SOLVER_DISTRIBUTED}) {
    auto g = poisson(bad, solver, 1);
    g->SetTextureSpace(vtkShellGenerator::TEXTURE_INTRINSIC);
    Recorder rec(g);
    g->Update();
    EXPECT_FALSE(rec.errors.empty());
    messages[solver == vtkShellGenerator::SOLVER_DISTRIBUTED] = g->GetLastErrorMessage();
  }
  EXPECT_NE(messages[0].find("is shared by 3 faces (non-manifold)"), std::string::npos) << messages[0];
  EXPECT_EQ(messages[1], messages[0]);
}

// Spec §5 through the filter: a U-channel whose walls are closer than 2h; the distributed
// generator with PreventIntersections reaches the direct one's heights in as many rounds.
TEST(DistributedShell, PreventionEqualsTheDirectRun) {
  if (!distributed_solver_available()) GTEST_SKIP() << "built without PETSc";
  const TriMesh m = make_u_channel(0.1, 0.5, 0.5, 6, 6, 6);
  vtkSmartPointer<vtkShellGenerator> gens[2] = {poisson(m, vtkShellGenerator::SOLVER_DIRECT, 2),
                                                poisson(m, vtkShellGenerator::SOLVER_DISTRIBUTED, 2)};
  for (auto& g : gens) {
    g->SetPreventIntersections(true);
    g->SetHeightIsFraction(false);
    g->SetHeight(0.15);
    g->SetTextureSpace(vtkShellGenerator::TEXTURE_INTRINSIC);
    Recorder rec(g);
    g->Update();
    ASSERT_TRUE(rec.errors.empty()) << rec.all();
  }
  vtkUnstructuredGrid* a = gens[0]->GetOutput();
  vtkUnstructuredGrid* b = gens[1]->GetOutput();
  for (const char* name : {"PreventionIterations", "MinAchievedHeightFraction", "RedirectedVertices"})
    EXPECT_EQ(a->GetFieldData()->GetArray(name)->GetTuple1(0), b->GetFieldData()->GetArray(name)->GetTuple1(0)) << name;
  EXPECT_EQ(field_text(b->GetFieldData(), "PreventionStop"), "converged");
  EXPECT_GT(b->GetFieldData()->GetArray("LoweredVertices")->GetTuple1(0), 0);
  EXPECT_EQ(b->GetFieldData()->GetArray("Valid")->GetTuple1(0), 1);
  vtkDataArray* pid = b->GetPointData()->GetGlobalIds();
  vtkDataArray* ha = a->GetPointData()->GetArray("AchievedHeight");
  vtkDataArray* hb = b->GetPointData()->GetArray("AchievedHeight");
  ASSERT_TRUE(pid && ha && hb);
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  int height_mismatch = 0;
  for (vtkIdType p = 0; p < b->GetNumberOfPoints(); ++p)
    height_mismatch += ha->GetTuple1(static_cast<vtkIdType>(pid->GetTuple1(p))) != hb->GetTuple1(p);
  EXPECT_EQ(height_mismatch, 0);
  EXPECT_LT(worst_point_distance(a, b), 1e-8 * 0.15);
}

// Methods other than poisson stay gathered on rank 0, say so, and refuse meshes above the limit.
TEST(DistributedShell, OtherMethodsStayGatheredAndSaySo) {
  const TriMesh m = make_icosphere(2);
  auto gen = poisson(m, vtkShellGenerator::SOLVER_DISTRIBUTED, 2);
  gen->SetMethod(vtkShellGenerator::NORMAL);
  Recorder rec(gen);
  gen->Update();
  ASSERT_TRUE(rec.errors.empty()) << rec.all();
  EXPECT_EQ(field_text(gen->GetOutput()->GetFieldData(), "Solver"), "direct (gathered on rank 0)");
  gen->SetMaxGatheredFaces(2 * m.num_faces() - 1);
  gen->Update();
  const std::string msg = gen->GetLastErrorMessage();
  EXPECT_NE(msg.find(std::to_string(m.num_faces()) + " faces x 2 layers exceed MaxGatheredFaces"), std::string::npos)
      << msg;
}

}  // namespace
}  // namespace shellmaps
