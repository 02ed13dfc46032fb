#include "shell_grid.h"

#include "core/validity/finite_values.h"

#include "shell_array_names.h"
#include "field_data.h"
#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkCellData.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

namespace shellmaps {

namespace {

vtkSmartPointer<vtkIntArray> int_array(const char* name, const Eigen::VectorXi& values) {
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  a->SetNumberOfTuples(values.size());
  for (Eigen::Index i = 0; i < values.size(); ++i) a->SetValue(i, values[i]);
  return a;
}

double field_number(vtkFieldData* fd, const char* name, double fallback) {
  vtkDataArray* a = fd ? fd->GetArray(name) : nullptr;
  return (a && a->GetNumberOfTuples() > 0) ? a->GetTuple1(0) : fallback;
}

std::string field_string(vtkFieldData* fd, const char* name) {
  auto* a = fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray(name)) : nullptr;
  return (a && a->GetNumberOfValues() > 0) ? a->GetValue(0) : std::string();
}

}  // namespace

vtkSmartPointer<vtkUnstructuredGrid> shell_to_grid(const Shell& shell, const ShellGridLabels& labels) {
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  const vtkIdType np = shell.num_points(), nt = shell.num_tets();
  const int n = shell.base_vertices;

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(np);
  for (vtkIdType i = 0; i < np; ++i) points->SetPoint(i, shell.X(i, 0), shell.X(i, 1), shell.X(i, 2));
  grid->SetPoints(points);

  vtkNew<vtkIdTypeArray> offsets, conn;
  offsets->SetNumberOfTuples(nt + 1);
  conn->SetNumberOfTuples(4 * nt);
  for (vtkIdType t = 0; t < nt; ++t) {
    offsets->SetValue(t, 4 * t);
    for (int j = 0; j < 4; ++j) conn->SetValue(4 * t + j, shell.T(t, j));
  }
  offsets->SetValue(nt, 4 * nt);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, conn);
  grid->SetCells(VTK_TETRA, cells);

  if (shell.texture_corners.rows() == nt) {
    vtkNew<vtkDoubleArray> tc;
    tc->SetName(arrays::TextureCorners);
    tc->SetNumberOfComponents(12);
    tc->SetNumberOfTuples(nt);
    std::copy(shell.texture_corners.data(), shell.texture_corners.data() + 12 * nt, tc->GetPointer(0));
    grid->GetCellData()->AddArray(tc);
  }
  Eigen::VectorXi orientation = shell.texture_orientation.size() == nt
                                    ? shell.texture_orientation
                                    : Eigen::VectorXi::Ones(nt);
  grid->GetCellData()->AddArray(int_array(arrays::TextureOrientation, orientation));
  if (shell.prism_id.size() == nt) grid->GetCellData()->AddArray(int_array(arrays::PrismId, shell.prism_id));
  if (shell.layer.size() == nt) grid->GetCellData()->AddArray(int_array(arrays::Layer, shell.layer));

  if (n > 0) {
    Eigen::VectorXi base_id(np), layer(np);
    const Eigen::VectorXi* input_id = labels.input && labels.input->vertex.size() > 0 ? &labels.input->vertex : nullptr;
    for (vtkIdType i = 0; i < np; ++i) {
      const int v = static_cast<int>(i % n);
      base_id[i] = !input_id ? v : v < input_id->size() ? (*input_id)[v] : -1;
      layer[i] = static_cast<int>(i / n);
    }
    grid->GetPointData()->AddArray(int_array(arrays::BaseVertexId, base_id));
    grid->GetPointData()->AddArray(int_array(arrays::Layer, layer));
  }

  vtkFieldData* fd = grid->GetFieldData();
  set_field_text(fd, arrays::Method, labels.method);
  set_field_text(fd, arrays::TextureSpace, labels.texture_space);
  set_field_value(fd, arrays::Height, shell.height);
  set_field_value(fd, arrays::Layers, shell.layers);
  set_field_value(fd, arrays::BaseVertices, shell.base_vertices);
  set_field_value(fd, arrays::BaseFaces, shell.base_faces);
  return grid;
}

Status grid_to_shell(vtkUnstructuredGrid* grid, Shell& shell, ShellGridLabels* labels) {
  if (!grid) return Status::Error(StatusCode::InvalidArgument, "no grid given");
  const vtkIdType np = grid->GetNumberOfPoints(), nt = grid->GetNumberOfCells();
  shell = Shell();
  shell.X.resize(np, 3);
  for (vtkIdType i = 0; i < np; ++i) grid->GetPoint(i, &shell.X(i, 0));
  shell.T.resize(nt, 4);
  for (vtkIdType t = 0; t < nt; ++t) {
    if (grid->GetCellType(t) != VTK_TETRA) {
      return Status::Error(StatusCode::InvalidMesh,
                           "cell " + std::to_string(t) + " is not a tetrahedron (VTK cell type " +
                               std::to_string(grid->GetCellType(t)) + ")")
          .at_face(static_cast<int>(t));
    }
    vtkIdType npts;
    const vtkIdType* pts;
    grid->GetCellPoints(t, npts, pts);
    for (int j = 0; j < 4; ++j) {
      if (pts[j] < 0 || pts[j] >= np)
        return Status::Error(StatusCode::InvalidMesh, "tet " + std::to_string(t) + " has point index " +
                                                          std::to_string(pts[j]) + " out of range [0, " +
                                                          std::to_string(np) + ")")
            .at_face(static_cast<int>(t));
      shell.T(t, j) = static_cast<int>(pts[j]);
    }
  }
  vtkDataArray* tc = grid->GetCellData()->GetArray(arrays::TextureCorners);
  if (!tc || tc->GetNumberOfComponents() != 12 || tc->GetNumberOfTuples() != nt)
    return Status::Error(StatusCode::InvalidMesh,
                         "the grid has no cell array 'TextureCorners' of 12 components per tet");
  shell.texture_corners.resize(nt, 12);
  for (vtkIdType t = 0; t < nt; ++t) tc->GetTuple(t, &shell.texture_corners(t, 0));
  if (Status finite = check_shell_finite(shell.X, shell.texture_corners); !finite.ok()) return finite;

  auto read_ints = [&](vtkDataArray* a, Eigen::VectorXi& out) {
    if (!a || a->GetNumberOfTuples() != nt) return;
    out.resize(nt);
    for (vtkIdType t = 0; t < nt; ++t) out[t] = static_cast<int>(a->GetTuple1(t));
  };
  read_ints(grid->GetCellData()->GetArray(arrays::TextureOrientation), shell.texture_orientation);
  read_ints(grid->GetCellData()->GetArray(arrays::PrismId), shell.prism_id);
  read_ints(grid->GetCellData()->GetArray(arrays::Layer), shell.layer);

  vtkFieldData* fd = grid->GetFieldData();
  shell.height = field_number(fd, arrays::Height, 0.0);
  shell.layers = static_cast<int>(field_number(fd, arrays::Layers, 1));
  shell.base_vertices = static_cast<int>(field_number(fd, arrays::BaseVertices, 0));
  shell.base_faces = static_cast<int>(field_number(fd, arrays::BaseFaces, 0));
  if (labels) {
    labels->method = field_string(fd, arrays::Method);
    labels->texture_space = field_string(fd, arrays::TextureSpace);
  }
  return Status::Success();
}

}  // namespace shellmaps
