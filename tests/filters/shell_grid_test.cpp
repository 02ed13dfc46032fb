// shell_to_grid (filters/shell_grid.h): point arrays BaseVertexId and Layer name every point's
// base vertex and layer, in the shell's own numbering or, given the input's numbering, in the
// file's ids with -1 for a base vertex the input does not have.
#include "filters/shell_grid.h"

#include <gtest/gtest.h>

#include "core/mesh/procedural_meshes.h"
#include "filters/shell_array_names.h"
#include "hand_shell.h"
#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

using namespace shellmaps;

namespace {

Shell two_layer_shell(int& n) {
  const TriMesh m = make_icosphere(1);
  n = m.num_vertices();
  return test::hand_shell(m, {MatrixX3d(m.V * 1.1), MatrixX3d(m.V * 1.2)});
}

}  // namespace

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
