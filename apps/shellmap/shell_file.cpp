#include "shell_file.h"

#include <cmath>

#include "command.h"
#include "filters/shell_array_names.h"
#include "readers/read_vtk_xml.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

namespace shellmap {

namespace {

// The first tuple of `a` with a NaN or infinite component, -1 when none.
vtkIdType first_non_finite(vtkDataArray* a) {
  if (!a) return -1;
  const int nc = a->GetNumberOfComponents();
  for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
    for (int c = 0; c < nc; ++c)
      if (!std::isfinite(a->GetComponent(t, c))) return t;
  return -1;
}

}  // namespace

vtkSmartPointer<vtkXMLUnstructuredGridReader> read_shell_file(const std::string& path) {
  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  const shellmaps::Status st = shellmaps::read_vtk_xml(path, reader, "VTK XML unstructured grid (.vtu)");
  if (!st.ok()) throw InputError(st.message);
  vtkUnstructuredGrid* grid = reader->GetOutput();
  if (!grid || grid->GetNumberOfCells() == 0) throw InputError("'" + path + "': the grid has no cells");
  // A NaN point makes every stretch figure NaN and compares as "no distortion": refuse it.
  if (grid->GetPoints()) {
    const vtkIdType p = first_non_finite(grid->GetPoints()->GetData());
    if (p >= 0) throw InputError("'" + path + "': point " + std::to_string(p) + " is not finite");
  }
  // VTK's reader keeps any connectivity: an index past the points would be read out of bounds.
  const vtkIdType np = grid->GetNumberOfPoints();
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c) {
    vtkIdType npts;
    const vtkIdType* pts;
    grid->GetCellPoints(c, npts, pts);
    for (vtkIdType j = 0; j < npts; ++j)
      if (pts[j] < 0 || pts[j] >= np)
        throw InputError("'" + path + "': cell " + std::to_string(c) + " has point index " + std::to_string(pts[j]) +
                         " out of range [0, " + std::to_string(np) + ")");
  }
  const vtkIdType t = first_non_finite(grid->GetCellData()->GetArray(shellmaps::arrays::TextureCorners));
  if (t >= 0) throw InputError("'" + path + "': tet " + std::to_string(t) + " has a non-finite texture corner");
  return reader;
}

}  // namespace shellmap
