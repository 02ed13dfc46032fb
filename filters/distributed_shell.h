#ifndef shellmaps_distributed_shell_h
#define shellmaps_distributed_shell_h
// The Poisson shell of a mesh spread over MPI ranks, solved where it lies (distributed/,
// PETSc): the VTK side of vtkShellGenerator's Solver "distributed". Each rank turns its
// piece (its own triangles, non-ghost, with global point ids) into a core mesh, the ranks
// solve one global system, and each rank outputs the tets of its own faces.
#include <array>
#include <string>

#include "core/base/progress.h"
#include "core/base/status.h"
#include "distributed/prevention_figures.h"

class vtkMultiProcessController;
class vtkPolyData;
class vtkUnstructuredGrid;

namespace shellmaps {

struct DistributedShellSettings {
  double height = 0.1;          // as vtkShellGenerator's Height / HeightIsFraction (fraction of
  bool height_is_fraction = true;  // the whole mesh's bounding-box diagonal, over all ranks)
  std::string height_array;     // optional per-point height (read like height)
  int layers = 1;
  double max_height_ratio = 1.0;  // the height ceiling R (spec §10), as MaxHeightRatio
  // Spec §5 across the ranks (distributed/distributed_prevention.h): the serial loop's rounds
  // and lowered vertices, with AchievedHeight arrays and the prevention field data.
  bool prevent_intersections = false;
};

struct DistributedShellFigures {
  int ranks = 1;
  std::array<int, 3> cg_iterations{};
  double seconds_assemble = 0, seconds_setup = 0, seconds_solve = 0, seconds_total = 0;
  long long unknowns = 0, ghost_values_all_ranks = 0;
  double height_absolute = 0;
  long long cg_iterations_total = 0;  // over every solve (the prevention loop's rounds)
  DistributedPreventionFigures prevention;  // with prevent_intersections
  // The orientation fix over the whole mesh (as the direct path's orient_faces).
  int reoriented_faces = 0, minority_faces = 0, inverted_components = 0;
};

// True when this build has the distributed solve (PETSc and VTK's MPI).
bool distributed_solver_available();

// Collective over controller's ranks (or this process alone when it has none or one rank).
// Fills this rank's grid (the output contract of filters/shell_array_names.h over the piece's
// own faces: BaseVertices / BaseFaces are the piece's, point GlobalIds l N + g and cell
// GlobalIds 3 (l F + f) + j number the whole shell as a serial run does) and its offset
// surface, and field data reduced over the ranks: the exact validity of the whole shell
// (distributed/distributed_validity.h: OffsetSelfIntersections, OffsetBaseIntersections,
// InvertedTets, DegenerateFaces, Valid, CrossRankPairs) and the solve's figures. Needs
// triangles and, on more than one rank, point global ids. With prevent_intersections, also
// the heights reached (point and cell AchievedHeight, MinAchievedHeightFraction,
// PreventionIterations, PreventionStop, RedirectedVertices, LoweredVertices), as the serial
// generator outputs them. The mesh is checked and oriented as the direct path does, on the whole
// mesh (distributed/distributed_mesh_checks.h, distributed_orientation.h: the same refusals,
// naming global ids; ReorientedFaces). On failure every rank returns an error and writes nothing;
// progress.aborted on any rank ends every rank's loop (status Aborted).
Status distributed_shell(vtkPolyData* piece, vtkMultiProcessController* controller,
                         const DistributedShellSettings& settings, vtkUnstructuredGrid* grid_out,
                         vtkPolyData* surface_out, DistributedShellFigures& figures, const Progress& progress = {});

}  // namespace shellmaps

#endif
