// shellmap check SHELL.vtu [--json] [-o OUT.vtu]: exact validity of a shell (spec §5)
// through vtkShellValidity: offset self-intersections, offset-vs-base intersections,
// inverted tets, degenerate offset faces. Exit 0 whether or not the shell is valid
// (the answer is in the output), 2 on bad input.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "output_files.h"
#include "cli_options.h"
#include "command.h"
#include "filters/vtkShellValidity.h"
#include "progress_bar.h"
#include "shell_file.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"

namespace shellmap {

namespace {

long long field_count(vtkUnstructuredGrid* g, const char* name) {
  vtkDataArray* a = g->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() > 0 ? static_cast<long long>(a->GetTuple1(0)) : -1;
}

int run_check(const Args& args) {
  po::options_description opts("check options");
  opts.add_options()("json", "print one JSON object instead of text")(
      "output,o", po::value<std::string>(), "write the grid with the per-tet validity arrays (.vtu)")(
      "threads", po::value<int>()->default_value(0), "threads (0: 2)")("quiet,q", "no progress bar");
  po::options_description hidden;
  hidden.add_options()("shell", po::value<std::string>(), "shell grid");
  po::positional_options_description pos;
  pos.add("shell", 1);
  ParsedOptions p = parse_options(
      args, "check",
      "SHELL.vtu [--json] [-o OUT.vtu]\n\nExact validity of a shell (spec §5): offset-vs-offset and "
      "offset-vs-base triangle intersections, inverted (non-positive volume) tets, zero-area offset faces.\n"
      "Exit status 0 whether valid or not (see 'valid'), 2 on bad input.",
      opts, pos, hidden);
  if (p.help) return 0;
  if (!p.vm.count("shell")) throw UsageError("no shell file given");
  const std::string path = p.vm["shell"].as<std::string>();
  if (p.vm["threads"].as<int>() < 0) throw UsageError("--threads must be >= 0");
  OutputFiles files({path});
  if (p.vm.count("output")) files.add(p.vm["output"].as<std::string>(), OutputKind::Grid);
  const auto reader = read_shell_file(path);

  vtkNew<vtkShellValidity> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  filter->SetNumberOfThreads(p.vm["threads"].as<int>());
  {
    ProgressBar bar(filter, "check", p.vm.count("quiet") > 0);
    filter->GlobalWarningDisplayOff();
    filter->Update();
    filter->GlobalWarningDisplayOn();
  }
  vtkUnstructuredGrid* out = filter->GetOutput();
  if (!out || !out->GetFieldData()->GetArray("Valid"))
    throw InputError(path + ": not a tet shell of the shellmaps contract (needs TextureCorners and tets only)");

  const long long self = field_count(out, "OffsetSelfIntersections"), base = field_count(out, "OffsetBaseIntersections"),
                  inverted = field_count(out, "InvertedTets"), degenerate = field_count(out, "DegenerateFaces"),
                  pinned = field_count(out, "PinnedTets");
  const bool valid = field_count(out, "Valid") == 1;
  vtkDataArray* secs = out->GetFieldData()->GetArray("DetectionSeconds");
  const double seconds = secs ? secs->GetTuple1(0) : 0.0;
  if (p.vm.count("output")) files.write_dataset(p.vm["output"].as<std::string>(), out);
  files.commit();

  if (p.vm.count("json")) {
    nlohmann::json j;
    j["file"] = path;
    j["tets"] = static_cast<long long>(out->GetNumberOfCells());
    j["offset_self_intersections"] = self;
    j["offset_base_intersections"] = base;
    j["inverted_tets"] = inverted;
    j["degenerate_faces"] = degenerate;
    j["pinned_tets"] = pinned;  // spec §10: zero in shell and texture space, not counted as inverted
    j["valid"] = valid;
    j["seconds"] = seconds;
    print_json(j);
  } else {
    char line[320];
    std::cout << path << "\n";
    std::snprintf(line, sizeof line,
                  "  offset self-intersections  %lld\n  offset-base intersections  %lld\n"
                  "  inverted tets              %lld\n  degenerate offset faces    %lld\n"
                  "  pinned tets (left out)     %lld\n",
                  self, base, inverted, degenerate, pinned);
    std::cout << line << "  valid                      " << (valid ? "yes" : "no") << "\n";
  }
  return 0;
}

}  // namespace

SHELLMAP_COMMAND("check", "exact validity of a shell (.vtu): self-intersections, inverted tets", run_check);

}  // namespace shellmap
