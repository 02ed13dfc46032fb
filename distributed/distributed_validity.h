#pragma once
// Validity of a shell spread over MPI ranks (spec §5 across pieces): each rank holds the
// prisms of its own faces; the prisms whose bounding boxes reach another rank's piece are sent
// there, and each rank runs the exact detection of core/validity/shell_intersections.h on its prisms
// plus those it received (vertices merged by global id, so faces that share a vertex across
// ranks are judged as neighbours, as in the serial shell). A pair is counted by one rank: the
// owner of both faces, or the lower of the two owners; inverted tets and degenerate faces by
// their owner. The counts summed over the ranks equal the serial detection's.
#include <vector>

#include <mpi.h>

#include "core/shell/shell.h"
#include "core/validity/shell_intersections.h"
#include "core/base/status.h"

namespace shellmaps {

// A finding between faces known by their ids in the whole mesh.
struct GlobalFacePair {
  int layer_a = 0;
  long long face_a = 0;
  int layer_b = 0;
  long long face_b = 0;
  int rank_b = 0;  // the rank that owns face_b (face_a is this rank's)
};

struct DistributedValidity {
  Status status;
  // This rank's share of the findings (faces by global id).
  std::vector<GlobalFacePair> offset_pairs, base_pairs;
  std::vector<long long> inverted_tets;  // global tet ids 3 (l F + f) + j
  std::vector<long long> degenerate_faces;  // zero-area offset faces l F + f (l >= 1), global f
  // Summed over the ranks (the same on every rank).
  long long offset_self_intersections = 0, offset_base_intersections = 0, inverted = 0, degenerate = 0;
  long long cross_rank_pairs = 0;  // pairs whose faces live on two ranks
  long long prisms_sent = 0;       // this rank's prisms sent to other ranks (with repeats)
  double seconds = 0;
  bool valid() const {
    return status.ok() && offset_self_intersections == 0 && offset_base_intersections == 0 && inverted == 0 &&
           degenerate == 0;
  }
};

// Collective. local: this rank's shell over its own faces (core/shell/shell.h layout, vertices in
// ascending global id so that its tets are the serial ones), faces: those faces (local
// vertex ids, in their winding); point_gid: per base vertex of `local`, its id in the whole
// mesh; face_gid: per face, its id in the whole mesh (global_faces in all). Fails on every
// rank when one rank's input is inconsistent.
DistributedValidity distributed_shell_validity(MPI_Comm comm, const Shell& local, const MatrixX3i& faces,
                                               const std::vector<long long>& point_gid,
                                               const std::vector<long long>& face_gid, long long global_faces);

}  // namespace shellmaps
