// shellmap optimize SHELL.vtu -o OUT.vtu [--iterations N] [--seed S] [--all-layers] [--json]:
// texture-space optimization (spec §7) through vtkShellTextureOptimizer; writes the shell with the
// optimized TextureCorners and prints L2/Linf before and after (text or JSON).
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "filters/shell_array_names.h"
#include "output_files.h"
#include "cli_options.h"
#include "command.h"
#include "filters/vtkShellTextureOptimizer.h"
#include "progress_bar.h"
#include "shell_file.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"

namespace shellmap {

namespace {

double field_value(vtkUnstructuredGrid* g, const char* name) {
  vtkDataArray* a = g->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() > 0 ? a->GetTuple1(0) : 0.0;
}

int run_optimize(const Args& args) {
  po::options_description opts("optimize options");
  opts.add_options()("output,o", po::value<std::string>(), "the optimized shell (.vtu), required")(
      "iterations", po::value<int>()->default_value(10), "passes over the movable texture vertices")(
      "seed", po::value<long long>()->default_value(1), "seed of the random search directions (0..2^31-1)")(
      "directions", po::value<int>()->default_value(4), "random directions per vertex and pass (1..64)")(
      "all-layers", "move every layer above the base, not only the top one")(
      "json", "print one JSON object instead of text")("quiet,q", "no progress bar");
  po::options_description hidden;
  hidden.add_options()("shell", po::value<std::string>(), "shell grid");
  po::positional_options_description pos;
  pos.add("shell", 1);
  ParsedOptions p = parse_options(
      args, "optimize",
      "SHELL.vtu -o OUT.vtu [--iterations N] [--seed S] [--all-layers] [--json]\n\nTexture-space optimization "
      "(spec §7, Sander et al.): moves the top-layer texture vertices within w = H to lower the normalized L2 "
      "stretch; chart-boundary vertices stay fixed and no texture tet inverts. Needs a 'uv' or 'lscm' texture space.",
      opts, pos, hidden);
  if (p.help) return 0;
  if (!p.vm.count("shell")) throw UsageError("no shell file given");
  if (!p.vm.count("output")) throw UsageError("no output file given (-o OUT.vtu)");
  const int iterations = p.vm["iterations"].as<int>();
  if (iterations < 0 || iterations > 100000) throw UsageError("--iterations must be in [0, 100000]");
  const long long seed = p.vm["seed"].as<long long>();
  if (seed < 0 || seed > 2147483647LL) throw UsageError("--seed must be in [0, 2147483647]");
  const int directions = p.vm["directions"].as<int>();
  if (directions < 1 || directions > 64) throw UsageError("--directions must be in [1, 64]");
  const std::string path = p.vm["shell"].as<std::string>();
  OutputFiles files({path});
  files.add(p.vm["output"].as<std::string>(), OutputKind::Shell);
  const auto reader = read_shell_file(path);
  // The optimizer moves layered (u, v) texture corners: an intrinsic shell has none.
  if (auto* space = vtkStringArray::SafeDownCast(
          reader->GetOutput()->GetFieldData()->GetAbstractArray(shellmaps::arrays::TextureSpace)))
    if (space->GetNumberOfValues() > 0 && space->GetValue(0) == "intrinsic")
      throw InputError(path + ": the shell's texture space is 'intrinsic'; optimize needs a 'uv' or 'lscm' texture "
                              "space (shellmap generate --texture uv|lscm)");

  vtkNew<vtkShellTextureOptimizer> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  filter->SetIterations(iterations);
  filter->SetSeed(static_cast<int>(seed));
  filter->SetDirections(directions);
  filter->SetAllLayers(p.vm.count("all-layers") > 0);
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
    ProgressBar bar(filter, "optimize", p.vm.count("quiet") > 0 || p.vm.count("json") > 0);
    filter->Update();
  }
  vtkUnstructuredGrid* out = filter->GetOutput();
  if (!error.empty() || !out || !out->GetFieldData()->GetArray("L2After")) {
    std::string what = error;
    const size_t colon = what.find("): ");
    if (colon != std::string::npos) what = what.substr(colon + 3);
    while (!what.empty() && (what.back() == '\n' || what.back() == ' ')) what.pop_back();
    throw InputError(path + ": " + (what.empty() ? std::string("not a tet shell") : what));
  }
  files.write_dataset(p.vm["output"].as<std::string>(), out);
  files.commit();

  const double l2b = field_value(out, "L2Before"), l2a = field_value(out, "L2After");
  const double lib = field_value(out, "LinfBefore"), lia = field_value(out, "LinfAfter");
  const long long its = static_cast<long long>(field_value(out, "OptimizerIterations"));
  const long long moved = static_cast<long long>(field_value(out, "MovedVertices"));
  const long long movable = static_cast<long long>(field_value(out, "MovableVertices"));
  const long long inv_b = static_cast<long long>(field_value(out, "InvertedBefore"));
  const long long inv_a = static_cast<long long>(field_value(out, "InvertedAfter"));
  const double time_s = field_value(out, "OptimizerTime");
  if (p.vm.count("json")) {
    nlohmann::json j;
    j["file"] = path;
    j["output"] = p.vm["output"].as<std::string>();
    j["L2_before"] = l2b;
    j["L2_after"] = l2a;
    j["Linf_before"] = lib;
    j["Linf_after"] = lia;
    j["inverted_before"] = inv_b;
    j["inverted_after"] = inv_a;
    j["iterations"] = its;
    j["moved_vertices"] = moved;
    j["movable_vertices"] = movable;
    j["accepted_moves"] = static_cast<long long>(field_value(out, "AcceptedMoves"));
    j["seed"] = seed;
    j["time_s"] = time_s;
    print_json(j);
  } else {
    char line[200];
    std::snprintf(line, sizeof line, "%s -> %s\n  L2 (normalized)    %.6f -> %.6f\n  Linf (normalized)  %.6f -> %.6f\n",
                  path.c_str(), p.vm["output"].as<std::string>().c_str(), l2b, l2a, lib, lia);
    std::cout << line;
    std::snprintf(line, sizeof line, "  iterations %lld, moved vertices %lld of %lld movable, %.3f s\n", its, moved,
                  movable, time_s);
    std::cout << line;
    if (inv_a > 0) std::cout << "  warning: the shell has inverted tets; it is not a valid shell map\n";
  }
  return 0;
}

}  // namespace

SHELLMAP_COMMAND("optimize", "texture-space optimization of a shell (.vtu): lower L2 stretch, write the new shell",
                 run_optimize);

}  // namespace shellmap
