#include "distributed/petsc_session.h"

#include <cstdlib>
#include <string>

#include <mpi.h>
#include <petscsys.h>

namespace shellmaps {

Status ensure_petsc() {
  PetscBool running = PETSC_FALSE;
  PetscInitialized(&running);
  if (running) return Status::Success();
  int mpi_running = 0;
  MPI_Initialized(&mpi_running);
  // The host owns the signals (ParaView, gtest); option values come from PETSC_OPTIONS.
  static char name[] = "shellmaps", nosig[] = "-no_signal_handler";
  static char* argv_storage[] = {name, nosig, nullptr};
  int argc = 2;
  char** argv = argv_storage;
  if (PetscInitialize(&argc, &argv, nullptr, nullptr) != 0)
    return Status::Error(StatusCode::NumericalFailure, "PETSc failed to start");
  PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
  if (!mpi_running) std::atexit([] { PetscFinalize(); });  // PETSc started MPI: it ends it
  return Status::Success();
}

void finish_petsc() {
  PetscBool running = PETSC_FALSE, finalized = PETSC_FALSE;
  PetscInitialized(&running);
  PetscFinalized(&finalized);
  if (running && !finalized) PetscFinalize();
}

Status petsc_error(int code, const char* call) {
  const char* text = nullptr;
  PetscErrorMessage(static_cast<PetscErrorCode>(code), &text, nullptr);
  return Status::Error(StatusCode::NumericalFailure,
                       std::string("PETSc ") + call + " failed (" + (text ? text : "error") + ", code " +
                           std::to_string(code) + ")");
}

}  // namespace shellmaps
