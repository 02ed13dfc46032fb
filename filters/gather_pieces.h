#ifndef shellmaps_gather_pieces_h
#define shellmaps_gather_pieces_h
// Distributed input (pvbatch / pvserver over MPI): the shell solve is global (one sparse
// system over the whole mesh), so the generator gathers the pieces of its input on rank 0.
#include "vtkSmartPointer.h"

class vtkMultiProcessController;
class vtkPolyData;

namespace shellmaps {

// Collective over `controller` (every rank must call it). On rank 0 returns the whole mesh,
// the pieces appended in rank order; when more than one rank holds cells, the points the
// pieces share are merged: by global point ids when the pieces carry them (the result is
// then numbered as the undistributed mesh, so the shell equals a serial run's), else by
// coordinates within 1e-10 of the bounding-box diagonal. A single non-empty piece is returned
// unchanged; the other ranks get nullptr. Point and cell arrays present on every piece are kept.
vtkSmartPointer<vtkPolyData> gather_pieces_on_root(vtkPolyData* piece, vtkMultiProcessController* controller);

}  // namespace shellmaps

#endif
