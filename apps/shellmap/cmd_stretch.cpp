// shellmap stretch SHELL.vtu [-o OUT.vtu] [--json] [--histogram FILE.csv]: tetrahedron
// stretch of a shell (spec §6) through vtkTetStretch; prints the global figures (text or
// JSON), optionally writes the grid with the per-tet arrays and the stretch histogram.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "analysis/stretch_histogram.h"
#include "output_files.h"
#include "cli_options.h"
#include "command.h"
#include "core/stretch/tet_stretch.h"
#include "filters/vtkTetStretch.h"
#include "progress_bar.h"
#include "shell_file.h"
#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"

namespace shellmap {

namespace {

Eigen::VectorXd cell_values(vtkUnstructuredGrid* g, const char* name) {
  vtkDataArray* a = g->GetCellData()->GetArray(name);
  Eigen::VectorXd v(a ? a->GetNumberOfTuples() : 0);
  for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = a->GetTuple1(i);
  return v;
}

double field_value(vtkUnstructuredGrid* g, const char* name) {
  vtkDataArray* a = g->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() > 0 ? a->GetTuple1(0) : 0.0;
}

int run_stretch(const Args& args) {
  po::options_description opts("stretch options");
  opts.add_options()("output,o", po::value<std::string>(), "write the grid with the per-tet stretch arrays (.vtu)")(
      "json", "print one JSON object instead of text")(
      "histogram", po::value<std::string>(), "write the volume-weighted L2 stretch histogram (CSV)")(
      "threads", po::value<int>()->default_value(0), "threads (0: all cores)")("quiet,q", "no progress bar");
  po::options_description hidden;
  hidden.add_options()("shell", po::value<std::string>(), "shell grid");
  po::positional_options_description pos;
  pos.add("shell", 1);
  ParsedOptions p = parse_options(
      args, "stretch",
      "SHELL.vtu [-o OUT.vtu] [--json] [--histogram FILE.csv]\n\nTetrahedron stretch of a shell (spec §6): "
      "per-tet L2/Linf, global raw and normalized L2 and Linf, inverted tets.\nHistogram bins: L2(T) (sum V'/sum "
      "V)^(1/3) weighted by shell volume, 40 bins of 0.05 from 1.0 to 3.0 plus underflow and overflow.",
      opts, pos, hidden);
  if (p.help) return 0;
  if (!p.vm.count("shell")) throw UsageError("no shell file given");
  const std::string path = p.vm["shell"].as<std::string>();
  if (p.vm["threads"].as<int>() < 0) throw UsageError("--threads must be >= 0");
  OutputFiles files({path});
  const std::string histogram_out = p.vm.count("histogram") ? p.vm["histogram"].as<std::string>() : "";
  const std::string grid_out = p.vm.count("output") ? p.vm["output"].as<std::string>() : "";
  if (!histogram_out.empty()) files.add(histogram_out, OutputKind::Text);
  if (!grid_out.empty()) files.add(grid_out, OutputKind::Grid);
  const auto reader = read_shell_file(path);

  vtkNew<vtkTetStretch> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  filter->SetNumberOfThreads(p.vm["threads"].as<int>());
  // Capture the filter's error message for a one-line InputError.
  std::string error;
  vtkNew<vtkCallbackCommand> on_error;
  on_error->SetClientData(&error);
  on_error->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    std::string& e = *static_cast<std::string*>(client);
    if (e.empty() && call) e = static_cast<const char*>(call);
  });
  filter->AddObserver(vtkCommand::ErrorEvent, on_error);
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, on_error);
  {
    ProgressBar bar(filter, "stretch", p.vm.count("quiet") > 0);
    filter->Update();
  }
  vtkUnstructuredGrid* out = filter->GetOutput();
  if (!error.empty() || !out || !out->GetCellData()->GetArray("L2Stretch")) {
    // VTK's message is "ERROR: In file, line N\nvtkTetStretch (0x..): <what>"; keep <what>.
    std::string what = error;
    const size_t colon = what.find("): ");
    if (colon != std::string::npos) what = what.substr(colon + 3);
    while (!what.empty() && (what.back() == '\n' || what.back() == ' ')) what.pop_back();
    throw InputError(path + ": " + (what.empty() ? std::string("not a tet shell") : what));
  }

  shellmaps::GlobalStretch g;
  g.l2 = field_value(out, "GlobalL2Stretch");
  g.l2_raw = field_value(out, "GlobalL2StretchRaw");
  g.linf = field_value(out, "GlobalLinfStretch");
  g.linf_raw = field_value(out, "GlobalLinfStretchRaw");
  g.inverted = static_cast<long long>(field_value(out, "InvertedTetCount"));
  g.tets = static_cast<long long>(field_value(out, "TetCount"));

  shellmaps::TetStretch ts;
  ts.l2 = cell_values(out, "L2Stretch");
  ts.shell_volume = cell_values(out, "ShellVolume");
  ts.texture_volume = cell_values(out, "TextureVolume");
  const shellmaps::StretchHistogram h = shellmaps::stretch_histogram(ts);

  if (!histogram_out.empty()) files.write_text(histogram_out, shellmaps::histogram_to_csv(h));
  if (!grid_out.empty()) files.write_dataset(grid_out, out);
  files.commit();

  if (p.vm.count("json")) {
    nlohmann::json j;
    j["file"] = path;
    j["L2"] = g.l2;
    j["L2_raw"] = g.l2_raw;
    j["Linf"] = g.linf;
    j["Linf_raw"] = g.linf_raw;
    j["inverted"] = g.inverted;
    j["tets"] = g.tets;
    j["histogram"] = nlohmann::json::parse(shellmaps::histogram_to_json(h));
    print_json(j);
  } else {
    char line[160];
    std::cout << path << "\n";
    std::snprintf(line, sizeof line, "  tets               %lld\n  inverted tets      %lld\n", g.tets, g.inverted);
    std::cout << line;
    std::snprintf(line, sizeof line, "  L2 (normalized)    %.6f\n  L2 raw             %.6f\n", g.l2, g.l2_raw);
    std::cout << line;
    std::snprintf(line, sizeof line, "  Linf (normalized)  %.6f\n  Linf raw           %.6f\n", g.linf, g.linf_raw);
    std::cout << line;
    if (g.inverted > 0) std::cout << "  warning: the shell has inverted tets; it is not a valid shell map\n";
  }
  return 0;
}

}  // namespace

SHELLMAP_COMMAND("stretch", "tetrahedron stretch of a shell (.vtu): L2, Linf, inverted tets, histogram", run_stretch);

}  // namespace shellmap
