#pragma once
// A failure on one rank, known to all: collective code calls this before each step that
// every rank must enter together, so no rank waits forever on one that gave up.
#include <mpi.h>

#include "core/base/status.h"

namespace shellmaps {

// Collective. Success when every rank's st is ok; else, on a failing rank its own st, on the
// others an error saying that another rank failed (with the lowest failing rank's number).
Status agree_across_ranks(MPI_Comm comm, const Status& st);

}  // namespace shellmaps
