#pragma once
// Preventing self-intersection (spec §5) for the distributed Poisson shell: the serial loop of
// core/generation/intersection_prevention.h, collective over MPI ranks. Each round solves the
// offset over all ranks (distributed/distributed_poisson.h, the lowered vertices held as the
// serial loop holds them: PreventionOptions::hold), moves points beyond the height
// ceiling back onto it (spec §10), redirects displacements no height can fix, and detects
// across the ranks (distributed/distributed_validity.h); the offending faces (by global id) go
// to the ranks that own them, their vertices and rings agree on every rank that holds them
// (distributed/shared_vertices.h), and the heights follow the serial per-vertex rule
// (core/generation/prevention_brackets.h), so the lowered vertices, the rounds and the shell
// are the serial ones. The rounds keep one DistributedPoissonSolver (numbering, matrix pattern,
// multigrid while it serves); the abort flag is asked inside CG and between the rounds.
#include <string>
#include <vector>

#include <mpi.h>

#include "core/base/eigen_types.h"
#include "core/base/progress.h"
#include "core/base/status.h"
#include "core/generation/prevention_options.h"
#include "core/mesh/tri_mesh.h"
#include "distributed/distributed_poisson.h"
#include "distributed/distributed_validity.h"
#include "distributed/prevention_figures.h"

namespace shellmaps {

struct DistributedPreventionOptions {
  PreventionOptions prevention;   // the serial loop's bounds, steps and hold (its threads are unused)
  double max_height_ratio = 1.0;  // R of the height ceiling (spec §10), >= 1, +inf: none
  DistributedPoissonOptions solve;
};

struct DistributedPreventionResult {
  Status status;                // not ok (on every rank) when no valid shell was found
  MatrixX3d layer_points;       // the valid shell's layers 1..k of this piece (k n x 3)
  Eigen::VectorXd fraction;     // per piece vertex: achieved / requested height, in (0, 1]
  DistributedValidity initial;  // findings at the full height
  DistributedValidity final_check;  // findings on the returned shell (valid)
  DistributedPreventionFigures figures;
};

// Collective over comm. piece, global_ids: as distributed_poisson_offset takes them, with the
// piece's vertices in ascending global id (the serial split, spec §2); face_gid: per piece
// face, its id in the whole mesh (global_faces in all); requested: absolute heights per piece
// vertex. Fails on every rank as the serial loop does (InvalidMesh naming the global vertex or
// face), when a vertex has no valid extrusion direction (the serial path pins it on a refined
// mesh, spec §10, which this one does not), or when the solve or the detection fails.
DistributedPreventionResult distributed_valid_shell(MPI_Comm comm, const TriMesh& piece,
                                                    const std::vector<long long>& global_ids,
                                                    const std::vector<long long>& face_gid, long long global_faces,
                                                    const Eigen::VectorXd& requested, int layers,
                                                    const DistributedPreventionOptions& options = {},
                                                    const Progress& progress = {});

}  // namespace shellmaps
