#include "shell_generation_run.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

#include "command.h"
#include "core/offset/offset_method.h"
#include "core/stretch/tet_stretch.h"
#include "filters/shell_array_names.h"
#include "filters/shell_grid.h"
#include "filters/vtkShellGenerator.h"
#include "progress_bar.h"
#include "readers/trimesh_polydata.h"
#include "vtkCallbackCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

namespace shellmap {

namespace {
double field(vtkFieldData* fd, const char* name) {
  vtkDataArray* a = fd ? fd->GetArray(name) : nullptr;
  return a && a->GetNumberOfTuples() > 0 ? a->GetTuple1(0) : 0.0;
}
}  // namespace

double estimated_shell_memory(long long faces, int layers, int method) {
  const double per_face_layer = method == 4 ? 9e3 : 1.5e3;  // 4: barrier (vtkShellGenerator::BARRIER)
  const double fill = std::pow(std::max(1.0, layers / 8.0), 0.8);
  return 64e6 + per_face_layer * static_cast<double>(faces) * layers * fill;
}

void check_shell_memory(long long faces, int layers, int method, const std::string& what) {
  double available = 0;
  std::ifstream meminfo("/proc/meminfo");
  for (std::string key; meminfo >> key;) {
    double kb = 0;
    meminfo >> kb;
    if (key == "MemAvailable:") available = kb * 1024;
    meminfo.ignore(64, '\n');
  }
  const double need = estimated_shell_memory(faces, layers, method);
  if (available <= 0 || need <= available) return;
  int fit = layers;
  while (fit > 1 && estimated_shell_memory(faces, fit, method) > available) fit = fit * 9 / 10;
  char line[200];
  std::snprintf(line, sizeof line, "%d layers of %lld faces need about %.1f GB, %.1f GB are available (at most %d layers fit)",
                layers, faces, need / 1e9, available / 1e9, fit);
  throw InputError(what + ": " + line);
}

GenerateRequest::GenerateRequest() {
  vtkNew<vtkShellGenerator> defaults;  // its defaults: core's ShellOptions and its own choices
  method = defaults->GetMethod();
  height = defaults->GetHeight();
  height_is_fraction = defaults->GetHeightIsFraction();
  layers = defaults->GetLayers();
  texture = defaults->GetTextureSpace();
  prevent_intersections = defaults->GetPreventIntersections();
  iterations = defaults->GetBarrierIterations();
  tolerance = defaults->GetBarrierTolerance();
  max_height_ratio = defaults->GetMaxHeightRatio();
}

int parse_method_option(const std::string& name) {
  shellmaps::OffsetMethod m;  // its value is vtkShellGenerator's method code
  if (shellmaps::parse_offset_method(name, m)) return static_cast<int>(m);
  throw UsageError("unknown method '" + name + "' (one of: poisson, poisson-lsq, normal, distance-gradient, barrier)");
}

vtkSmartPointer<vtkShellGenerator> run_shell_generator(vtkPolyData* input, const GenerateRequest& request,
                                                       const std::string& what, bool quiet) {
  auto gen = vtkSmartPointer<vtkShellGenerator>::New();
  gen->SetInputData(input);
  gen->SetMethod(request.method);
  gen->SetHeight(request.height);
  gen->SetHeightIsFraction(request.height_is_fraction);
  gen->SetLayers(request.layers);
  gen->SetTextureSpace(request.texture);
  gen->SetPreventIntersections(request.prevent_intersections);
  gen->SetBarrierIterations(request.iterations);
  gen->SetBarrierTolerance(request.tolerance);
  gen->SetMaxHeightRatio(request.max_height_ratio);
  if (!request.height_array.empty()) gen->SetHeightArrayName(request.height_array.c_str());
  // The CLI prints its own one-line message: keep VTK's multi-line error off stderr.
  vtkNew<vtkCallbackCommand> swallow;
  swallow->SetCallback([](vtkObject*, unsigned long, void*, void*) {});
  gen->AddObserver(vtkCommand::ErrorEvent, swallow);
  gen->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, swallow);  // "returned failure for request"
  // Its warnings (e.g. faces reoriented) as one line each: the text after "vtkShellGenerator (0x...): ".
  vtkNew<vtkCallbackCommand> warn;
  warn->SetClientData(&quiet);
  warn->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    if (*static_cast<const bool*>(client) || !call) return;
    std::string text = static_cast<const char*>(call);
    const size_t at = text.find("): ");
    if (at != std::string::npos) text = text.substr(at + 3);
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    std::cerr << "warning: " << text << "\n";
  });
  gen->AddObserver(vtkCommand::WarningEvent, warn);
  {
    ProgressBar bar(gen, std::string(shellmaps::to_string(static_cast<shellmaps::OffsetMethod>(request.method))) + " shell", quiet);
    gen->Update();
  }
  if (*gen->GetLastErrorMessage()) throw InputError(what + ": " + gen->GetLastErrorMessage());
  if (gen->GetOutput()->GetNumberOfCells() == 0) throw InputError(what + ": shell generation produced no tets");
  return gen;
}

nlohmann::json shell_summary(vtkShellGenerator* generator, shellmaps::Shell* shell_out) {
  vtkUnstructuredGrid* grid = generator->GetOutput();
  shellmaps::Shell own;
  shellmaps::Shell& shell = shell_out ? *shell_out : own;
  shellmaps::ShellGridLabels labels;
  const shellmaps::Status st = shellmaps::grid_to_shell(grid, shell, &labels);
  if (!st.ok()) throw InputError("cannot read the generated shell back: " + st.message);
  const int n = shell.base_vertices, k = shell.layers;
  double mean_offset = 0;
  for (int i = 0; i < n; ++i) mean_offset += (shell.X.row(static_cast<Eigen::Index>(k) * n + i) - shell.X.row(i)).norm();
  mean_offset = n > 0 ? mean_offset / n : 0.0;
  // Inverted tets: det J <= 0 of the map from the texture corners (spec §6).
  const shellmaps::TetStretch s = shellmaps::compute_tet_stretch(shell);
  long long inverted = 0;
  for (Eigen::Index t = 0; t < s.det_j.size(); ++t) inverted += s.det_j[t] <= 0 ? 1 : 0;
  vtkFieldData* fd = grid->GetFieldData();
  nlohmann::json j;
  j["method"] = labels.method;
  j["texture_space"] = labels.texture_space;
  j["vertices"] = grid->GetNumberOfPoints();
  j["tets"] = grid->GetNumberOfCells();
  j["base_vertices"] = n;
  j["base_faces"] = shell.base_faces;
  j["layers"] = k;
  j["height"] = shell.height;
  j["mean_offset"] = mean_offset;
  j["max_offset_over_h"] = field(fd, "MaxOffsetOverH");
  j["mean_offset_over_h"] = field(fd, "MeanOffsetOverH");
  j["inverted_tets"] = inverted;
  if (fd && fd->GetArray("PinnedVertexCount")) {  // spec §10 (input numbering)
    j["pinned_vertices"] = nlohmann::json::array();
    if (vtkDataArray* ids = fd->GetArray("PinnedVertices"))
      for (vtkIdType q = 0; q < ids->GetNumberOfTuples(); ++q) j["pinned_vertices"].push_back(static_cast<long long>(ids->GetTuple1(q)));
    j["refined_faces"] = static_cast<long long>(field(fd, "RefinedFaces"));
  }
  if (fd && fd->GetArray("ReorientedFaces")) j["reoriented_faces"] = static_cast<long long>(field(fd, "ReorientedFaces"));
  if (fd && fd->GetArray("BarrierIterations")) {  // method barrier
    j["iterations"] = static_cast<long long>(field(fd, "BarrierIterations"));
    j["energy_start"] = field(fd, "EnergyStart");
    j["energy_end"] = field(fd, "EnergyEnd");
    j["kept_valid_poisson"] = field(fd, "GuardKeptPoisson") == 1;
    j["barrier_l2n"] = field(fd, "GuardBarrierL2n");
    j["valid_poisson_l2n"] = field(fd, "GuardPoissonL2n");
  }
  j["time_s"] = {{"assemble", field(fd, "TimeAssemble")},
                 {"factor", field(fd, "TimeFactor")},
                 {"solve", field(fd, "TimeSolve")},
                 {"total", field(fd, "TimeTotal")}};
  return j;
}

}  // namespace shellmap
