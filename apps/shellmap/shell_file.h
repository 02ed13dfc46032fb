#pragma once
// Reading the shell grid a subcommand works on (check, stretch, optimize, map): the .vtu of
// the output contract, with tets. Throws InputError naming the file and the problem.
#include <string>

#include "vtkSmartPointer.h"
#include "vtkXMLUnstructuredGridReader.h"

namespace shellmap {

// The reader, updated, with a non-empty grid as its output.
vtkSmartPointer<vtkXMLUnstructuredGridReader> read_shell_file(const std::string& path);

}  // namespace shellmap
