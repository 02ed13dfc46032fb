#include "shell_grid.h"

#include <algorithm>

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
  std::copy(values.data(), values.data() + values.size(), a->GetPointer(0));
  return a;
}

// The 4 point ids of every cell when all cells are tets stored in order (types, offsets 4 t):
// a view of the cell array's connectivity, null otherwise (then read cell by cell).
template <typename Ids>
bool read_tets_in_order(vtkUnstructuredGrid* grid, Ids* connectivity, vtkDataArray* offsets, MatrixX4i& T) {
  const vtkIdType nt = grid->GetNumberOfCells(), np = grid->GetNumberOfPoints();
  vtkUnsignedCharArray* types = grid->GetCellTypesArray();
  if (!connectivity || !offsets || !types || types->GetNumberOfValues() != nt) return false;
  if (connectivity->GetNumberOfValues() != 4 * nt || offsets->GetNumberOfTuples() != nt + 1) return false;
  const unsigned char* type = types->GetPointer(0);
  for (vtkIdType t = 0; t < nt; ++t)
    if (type[t] != VTK_TETRA) return false;
  auto* off = vtkArrayDownCast<Ids>(offsets);
  if (!off) return false;
  for (vtkIdType t = 0; t <= nt; ++t)
    if (off->GetValue(t) != 4 * t) return false;
  const auto* c = connectivity->GetPointer(0);
  T.resize(nt, 4);
  for (vtkIdType i = 0; i < 4 * nt; ++i) {
    if (c[i] < 0 || c[i] >= np) return false;  // named by the cell-by-cell reading
    T.data()[i] = static_cast<int>(c[i]);
  }
  return true;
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

  // Whole arrays at once: X and T are row-major, as VTK's arrays of tuples.
  vtkNew<vtkDoubleArray> xyz;
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(np);
  std::copy(shell.X.data(), shell.X.data() + 3 * np, xyz->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(xyz);
  grid->SetPoints(points);

  vtkNew<vtkIdTypeArray> offsets, conn;
  offsets->SetNumberOfTuples(nt + 1);
  conn->SetNumberOfTuples(4 * nt);
  vtkIdType* off = offsets->GetPointer(0);
  for (vtkIdType t = 0; t <= nt; ++t) off[t] = 4 * t;
  std::copy(shell.T.data(), shell.T.data() + 4 * nt, conn->GetPointer(0));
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
  auto* xyz = grid->GetPoints() ? vtkDoubleArray::SafeDownCast(grid->GetPoints()->GetData()) : nullptr;
  if (xyz && xyz->GetNumberOfComponents() == 3 && xyz->GetNumberOfTuples() == np)
    std::copy(xyz->GetPointer(0), xyz->GetPointer(0) + 3 * np, shell.X.data());
  else
    for (vtkIdType i = 0; i < np; ++i) grid->GetPoint(i, &shell.X(i, 0));
  // All tets in order (as shell_to_grid writes them): the connectivity as it lies; else cell by cell.
  vtkCellArray* cells = grid->GetCells();
  const bool in_order =
      cells && (cells->IsStorage64Bit()
                    ? read_tets_in_order(grid, cells->GetConnectivityArray64(), cells->GetOffsetsArray(), shell.T)
                    : read_tets_in_order(grid, cells->GetConnectivityArray32(), cells->GetOffsetsArray(), shell.T));
  if (!in_order) shell.T.resize(nt, 4);
  for (vtkIdType t = 0; t < nt && !in_order; ++t) {
    if (grid->GetCellType(t) != VTK_TETRA) {
      return Status::Error(StatusCode::InvalidMesh,
                           "cell " + std::to_string(t) + " is not a tetrahedron (VTK cell type " +
                               std::to_string(grid->GetCellType(t)) + ")")
          .at_face(static_cast<int>(t));
    }
    vtkIdType npts;
    const vtkIdType* pts;
    grid->GetCellPoints(t, npts, pts);
    if (npts != 4)  // a file's cell type and its offsets may disagree
      return Status::Error(StatusCode::InvalidMesh, "tet " + std::to_string(t) + " has " + std::to_string(npts) +
                                                        " points, not 4")
          .at_face(static_cast<int>(t));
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
  if (auto* d = vtkDoubleArray::SafeDownCast(tc))
    std::copy(d->GetPointer(0), d->GetPointer(0) + 12 * nt, shell.texture_corners.data());
  else
    for (vtkIdType t = 0; t < nt; ++t) tc->GetTuple(t, &shell.texture_corners(t, 0));
  if (Status finite = check_shell_finite(shell.X, shell.texture_corners); !finite.ok()) return finite;

  auto read_ints = [&](vtkDataArray* a, Eigen::VectorXi& out) {
    if (!a || a->GetNumberOfTuples() != nt) return;
    out.resize(nt);
    if (auto* i = vtkIntArray::SafeDownCast(a); i && i->GetNumberOfComponents() == 1)
      std::copy(i->GetPointer(0), i->GetPointer(0) + nt, out.data());
    else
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
