#pragma once
// PETSc inside a program that already runs MPI (pvbatch, pvserver, the tests): started once,
// on first use, over the MPI the host initialized; never finalized here (the host finalizes MPI).
#include "core/status.h"

namespace shellmaps {

// Starts PETSc if it is not running (without its signal handlers, errors returned rather
// than printed with tracebacks). Fails (Unsupported) when MPI is not initialized.
Status ensure_petsc();

// A PETSc error code as a Status naming the call that failed (NumericalFailure).
Status petsc_error(int code, const char* call);

}  // namespace shellmaps
