// shell_to_grid (filters/shell_grid.h): point arrays BaseVertexId and Layer name every point's
// base vertex and layer, in the shell's own numbering or, given the input's numbering, in the
// file's ids with -1 for a base vertex the input does not have. Whole-array conversion equals
// the grid built and read cell by cell.
#include "filters/shell_grid.h"

#include <gtest/gtest.h>

#include <random>

#include "core/mesh/procedural_meshes.h"
#include "filters/shell_array_names.h"
#include "hand_shell.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

using namespace shellmaps;

namespace {

Shell two_layer_shell(int& n) {
  const TriMesh m = make_icosphere(1);
  n = m.num_vertices();
  return test::hand_shell(m, {MatrixX3d(m.V * 1.1), MatrixX3d(m.V * 1.2)});
}

// Texture corners and orientations of no pattern, so a shifted or transposed copy shows.
void fill_texture(Shell& s) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  s.texture_corners.resize(s.num_tets(), 12);
  for (Eigen::Index i = 0; i < s.texture_corners.size(); ++i) s.texture_corners.data()[i] = u(rng);
  s.texture_orientation.resize(s.num_tets());
  for (int t = 0; t < s.num_tets(); ++t) s.texture_orientation[t] = u(rng) < 0 ? -1 : 1;
}

// The grid of `s` built one point and one cell at a time (InsertNextCell, 32-bit cell storage
// after Use32BitStorage, float points): another layout of the same data.
vtkSmartPointer<vtkUnstructuredGrid> grid_cell_by_cell(const Shell& s, bool float_points) {
  auto g = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(float_points ? VTK_FLOAT : VTK_DOUBLE);
  for (int i = 0; i < s.num_points(); ++i) points->InsertNextPoint(s.X(i, 0), s.X(i, 1), s.X(i, 2));
  g->SetPoints(points);
  vtkNew<vtkCellArray> cells;
  cells->Use32BitStorage();
  for (int t = 0; t < s.num_tets(); ++t) {
    const vtkIdType ids[4] = {s.T(t, 0), s.T(t, 1), s.T(t, 2), s.T(t, 3)};
    cells->InsertNextCell(4, ids);
  }
  g->SetCells(VTK_TETRA, cells);
  vtkNew<vtkFloatArray> tc;  // a float copy: read through GetTuple
  tc->SetName(arrays::TextureCorners);
  tc->SetNumberOfComponents(12);
  for (int t = 0; t < s.num_tets(); ++t) {
    float row[12];
    for (int j = 0; j < 12; ++j) row[j] = static_cast<float>(s.texture_corners(t, j));
    tc->InsertNextTypedTuple(row);
  }
  g->GetCellData()->AddArray(tc);
  return g;
}

}  // namespace

TEST(ShellGrid, WholeArrayConversionEqualsTheCellByCellGrid) {
  int n = 0;
  Shell s = two_layer_shell(n);
  fill_texture(s);
  auto fast = shell_to_grid(s, {"normal", "intrinsic", nullptr});
  auto slow = grid_cell_by_cell(s, false);
  ASSERT_EQ(fast->GetNumberOfPoints(), s.num_points());
  ASSERT_EQ(fast->GetNumberOfCells(), s.num_tets());
  for (vtkIdType i = 0; i < s.num_points(); ++i) {
    double a[3], b[3];
    fast->GetPoint(i, a);
    slow->GetPoint(i, b);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(a[c], b[c]) << i;
  }
  for (vtkIdType t = 0; t < s.num_tets(); ++t) {
    ASSERT_EQ(fast->GetCellType(t), VTK_TETRA);
    vtkIdType na, nb;
    const vtkIdType *pa, *pb;
    fast->GetCellPoints(t, na, pa);
    slow->GetCellPoints(t, nb, pb);
    ASSERT_EQ(na, 4);
    ASSERT_EQ(nb, 4);
    for (int j = 0; j < 4; ++j) EXPECT_EQ(pa[j], pb[j]) << t;
  }
  // Read back through the whole-array path and through the cell-by-cell one: the same shell.
  Shell a, b;
  ASSERT_TRUE(grid_to_shell(fast, a).ok());
  EXPECT_EQ(a.X, s.X);
  EXPECT_EQ(a.T, s.T);
  EXPECT_EQ(a.texture_corners, s.texture_corners);
  EXPECT_EQ(a.texture_orientation, s.texture_orientation);
  EXPECT_EQ(a.prism_id, s.prism_id);
  EXPECT_EQ(a.layer, s.layer);
  for (bool float_points : {false, true}) {
    ASSERT_TRUE(grid_to_shell(grid_cell_by_cell(s, float_points), b).ok());
    EXPECT_EQ(b.T, s.T);
    EXPECT_TRUE(b.X.isApprox(s.X, 1e-6)) << float_points;
    EXPECT_TRUE(b.texture_corners.isApprox(s.texture_corners, 1e-6));
  }
}

TEST(ShellGrid, ACellThatIsNotATetIsNamedOnEitherPath) {
  int n = 0;
  Shell s = two_layer_shell(n);
  fill_texture(s);
  auto g = shell_to_grid(s, {"normal", "intrinsic", nullptr});
  // Cell 5 becomes a 4-point polygon (same connectivity, another type): only the types differ.
  g->GetCellTypesArray()->SetValue(5, VTK_QUAD);
  Shell out;
  const Status st = grid_to_shell(g, out);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message.find("cell 5 is not a tetrahedron"), std::string::npos) << st.message;
}

TEST(ShellGrid, BaseVertexIdIsTheShellsOwnWithoutANumbering) {
  int n = 0;
  const Shell s = two_layer_shell(n);
  const InputNumbering identity;
  for (const InputNumbering* numbering : {static_cast<const InputNumbering*>(nullptr), &identity}) {
    ShellGridLabels labels{"normal", "intrinsic", numbering};
    auto g = shell_to_grid(s, labels);
    vtkDataArray* id = g->GetPointData()->GetArray(arrays::BaseVertexId);
    vtkDataArray* layer = g->GetPointData()->GetArray(arrays::Layer);
    ASSERT_TRUE(id && layer);
    ASSERT_EQ(id->GetNumberOfTuples(), 3 * n);
    for (vtkIdType p = 0; p < 3 * n; ++p) {
      EXPECT_EQ(id->GetTuple1(p), p % n);
      EXPECT_EQ(layer->GetTuple1(p), p / n);
    }
  }
}

TEST(ShellGrid, BaseVertexIdNamesInputIdsAndMinusOneForAddedVertices) {
  // The input had 2 n + 5 vertices of which every other one is used (a file with unused
  // vertices); the last three base vertices stand for vertices a refinement added (no input id).
  int n = 0;
  const Shell s = two_layer_shell(n);
  InputNumbering numbering;
  numbering.vertex.resize(n - 3);
  for (int i = 0; i < n - 3; ++i) numbering.vertex[i] = 2 * i + 5;
  auto g = shell_to_grid(s, {"normal", "intrinsic", &numbering});
  vtkDataArray* id = g->GetPointData()->GetArray(arrays::BaseVertexId);
  ASSERT_TRUE(id);
  for (int l = 0; l < 3; ++l)
    for (int i = 0; i < n; ++i) EXPECT_EQ(id->GetTuple1(l * n + i), i < n - 3 ? 2 * i + 5 : -1) << l << " " << i;
}
