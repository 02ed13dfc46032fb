#pragma once
// Running vtkShellGenerator for the CLI (shellmap generate, shellmap demo): one request,
// a progress bar, errors turned into InputError, and the JSON summary of a shell.
#include <nlohmann/json.hpp>

#include <string>

#include "core/generation/shell_generation.h"
#include "core/mesh/tri_mesh.h"
#include "vtkSmartPointer.h"

class vtkPolyData;
class vtkShellGenerator;

namespace shellmap {

// The settings of one generator run; a default request holds vtkShellGenerator's defaults
// (core's ShellOptions, and the filter's own for the texture space and prevention).
struct GenerateRequest {
  GenerateRequest();
  int method;                   // vtkShellGenerator::MethodType
  double height;                // fraction of the bbox diagonal or absolute
  bool height_is_fraction;
  int layers;
  std::string height_array;     // point array of the mesh's polydata ("" = global height)
  int texture;                  // vtkShellGenerator::TextureSpaceType
  bool prevent_intersections;   // spec §5 (vtkShellGenerator::PreventIntersections)
  int iterations;               // method barrier: descent iterations in all
  double tolerance;             // method barrier: relative energy drop that stops it
  double max_height_ratio;      // spec §10 height ceiling R
};

// Parses "poisson|poisson-lsq|normal|distance-gradient|barrier" into vtkShellGenerator's Method;
// throws UsageError listing the choices on anything else.
int parse_method_option(const std::string& name);

// Peak memory (bytes) a shell of `faces` base faces and `layers` layers is expected to
// take, from peak RSS measured on icosphere shells (k = 4, 16, 64; poisson 67/104/658 MB,
// barrier 107/382 MB): per face and layer 1.5 KB (barrier 9 KB), growing like
// (k / 8)^0.8 past 8 layers as the sparse factor fills in through the thickness.
double estimated_shell_memory(long long faces, int layers, int method);

// Throws InputError when estimated_shell_memory exceeds the memory available now
// (MemAvailable), naming the estimate and the number of layers that would fit.
void check_shell_memory(long long faces, int layers, int method, const std::string& what);

// Runs the generator on `input` (a triangle polydata; request.height_array, when set, names
// one of its point arrays). Throws InputError("<what>: <message>") when it fails; the
// message names the face, edge or vertex.
vtkSmartPointer<vtkShellGenerator> run_shell_generator(vtkPolyData* input, const GenerateRequest& request,
                                                       const std::string& what, bool quiet);

// The summary of a finished generator: method, vertices, tets, layers, height (absolute),
// mean_offset (mean |top vertex - base vertex|), max_offset_over_h / mean_offset_over_h (spec §10),
// inverted_tets (det J <= 0 against the texture corners, spec §6), texture_space,
// time_s {assemble, factor, solve, total}. `shell`, when given, receives the core shell the
// summary read back from the grid (for further checks without converting it again).
nlohmann::json shell_summary(vtkShellGenerator* generator, shellmaps::Shell* shell = nullptr);

}  // namespace shellmap
