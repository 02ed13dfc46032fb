#pragma once
// PETSc inside a host program: started once, on first use, over the MPI the host initialized
// (pvbatch, pvserver, the tests; the host finalizes it), or, in a program without MPI, over
// an MPI that PETSc starts itself and finalizes at exit (one rank).
#include "core/base/status.h"

namespace shellmaps {

// Starts PETSc if it is not running (without its signal handlers, errors returned rather
// than printed with tracebacks). Fails (NumericalFailure) when PETSc cannot start.
Status ensure_petsc();

// Ends PETSc if it runs (for programs that own MPI and finalize it afterwards: benchmarks,
// tests); prints PETSc's -log_view report when PETSC_OPTIONS asks for it.
void finish_petsc();

// A PETSc error code as a Status naming the call that failed (NumericalFailure).
Status petsc_error(int code, const char* call);

}  // namespace shellmaps
