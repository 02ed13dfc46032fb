#pragma once
// Conversion between the core Shell and the vtkUnstructuredGrid of the output
// contract (filters/shell_array_names.h). Used by every filter that reads or writes shells.
#include <string>

#include "core/mesh/input_numbering.h"
#include "core/shell/shell.h"
#include "core/base/status.h"
#include "shellmapsFiltersModule.h"
#include "vtkSmartPointer.h"

class vtkUnstructuredGrid;

namespace shellmaps {

struct ShellGridLabels {
  std::string method;         // field data Method, e.g. "poisson"
  std::string texture_space;  // field data TextureSpace, "intrinsic" or "uv"
  // The numbering of the file the base mesh came from (core/mesh/input_numbering.h): point array
  // BaseVertexId then names input ids, -1 for a base vertex the input does not have (added by the
  // refinement around a pinned vertex, spec §10). Null or identity: the shell's base vertex ids.
  const InputNumbering* input = nullptr;
};

// The tet grid of `shell`: points, VTK_TETRA cells, and the contract's arrays (BaseVertexId in
// the input's numbering when labels.input is given).
SHELLMAPSFILTERS_EXPORT vtkSmartPointer<vtkUnstructuredGrid> shell_to_grid(const Shell& shell,
                                                                          const ShellGridLabels& labels);

// Reads a grid of the contract back into `shell` (texture corners required, other arrays
// optional). Fails, naming the first cell that is not a tetrahedron or the missing array.
SHELLMAPSFILTERS_EXPORT Status grid_to_shell(vtkUnstructuredGrid* grid, Shell& shell,
                                             ShellGridLabels* labels = nullptr);

}  // namespace shellmaps
