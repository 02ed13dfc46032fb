// shellmap compare MESH [--height-fraction F] [--layers K] [--subdivide N] [--methods a,b] [--json]: every offset method
// on one mesh, one row each (the paper's Figure 5 table): L2n, L2 raw, Linf, inverted tets,
// average distance (spec §9), mean offset / h, time. Stretch is measured against the intrinsic texture
// space (the shell apart from any parameterization), and the output says so.
#include <iostream>
#include <string>

#include "cli_options.h"
#include "command.h"
#include "comparison_table.h"
#include "core/generation/shell_options.h"
#include "core/mesh/loop_subdivision.h"
#include "readers/read_mesh.h"

namespace shellmap {

namespace {

int run_compare(const Args& args) {
  const shellmaps::ShellOptions defaults;  // core's
  po::options_description opts("compare options");
  opts.add_options()("height-fraction", po::value<double>()->default_value(defaults.height),
                     "shell height h as a fraction of the bounding-box diagonal")(
      "layers", po::value<int>()->default_value(defaults.layers), "layers k >= 1")(
      "subdivide", po::value<int>()->default_value(0), "rounds of Loop subdivision of MESH first (0-6)")(
      "no-prevent-intersections", "keep every method at full height, even where its shell self-intersects")(
      "methods", po::value<std::string>(), "comma-separated subset, e.g. normal,poisson (default: all five)")(
      "json", "print one JSON object instead of text");
  po::options_description hidden;
  hidden.add_options()("mesh", po::value<std::string>(), "mesh file");
  po::positional_options_description pos;
  pos.add("mesh", 1);
  ParsedOptions p = parse_options(args, "compare",
                                  "MESH [--height-fraction F] [--layers K] [--subdivide N] [--methods a,b] [--json]\n\nRuns every offset method "
                                  "(normal, distance-gradient, poisson, poisson-lsq, barrier) on MESH and prints one row each.",
                                  opts, pos, hidden);
  if (p.help) return 0;
  if (!p.vm.count("mesh")) throw UsageError("no mesh file given");
  const double f = p.vm["height-fraction"].as<double>();
  const int k = p.vm["layers"].as<int>();
  if (!(f > 0)) throw UsageError("--height-fraction must be > 0");
  if (k < 1) throw UsageError("--layers must be >= 1");
  const std::string path = p.vm["mesh"].as<std::string>();
  shellmaps::TriMesh mesh;
  shellmaps::InputNumbering ids;  // messages name the file's vertices and faces
  const shellmaps::Status s = shellmaps::read_mesh(path, mesh, nullptr, {}, &ids);
  if (!s.ok()) throw InputError(s.message);
  const int levels = p.vm["subdivide"].as<int>();
  if (levels < 0 || levels > 6) throw UsageError("--subdivide must be in 0..6");
  if (levels > 0) {
    shellmaps::Status ls;
    mesh = shellmaps::loop_subdivide(mesh, levels, &ls);
    if (!ls.ok()) throw InputError(ls.message);
  }

  shellmaps::ComparisonOptions o;
  o.shell.height = f;
  o.shell.height_is_fraction = true;
  o.shell.layers = k;
  o.shell.texture = shellmaps::TextureSpaceKind::Intrinsic;  // the shell apart from any parameterization
  o.shell.prevent_intersections = p.vm.count("no-prevent-intersections") == 0;  // spec §5, on by default
  if (p.vm.count("methods")) {
    o.methods.clear();
    std::string list = p.vm["methods"].as<std::string>() + ",";
    for (size_t at = 0, c; (c = list.find(',', at)) != std::string::npos; at = c + 1) {
      const std::string name = list.substr(at, c - at);
      if (name.empty()) continue;
      shellmaps::OffsetMethod m;
      if (!shellmaps::parse_offset_method(name, m)) throw UsageError("unknown method '" + name + "' in --methods");
      o.methods.push_back(m);
    }
    if (o.methods.empty()) throw UsageError("--methods names no method");
  }
  const auto rows = shellmaps::compare_methods(mesh, o);
  bool any = false;
  for (const auto& r : rows) any = any || r.status.ok();
  if (p.vm.count("json")) {
    nlohmann::json j = comparison_json(rows);
    j["file"] = path;
    j["height_fraction"] = f;
    j["layers"] = k;
    j["vertices"] = mesh.num_vertices();
    j["faces"] = mesh.num_faces();
    j["texture_space"] = shellmaps::to_string(o.shell.texture);
    print_json(j);
  } else {
    print_comparison_table(std::cout,
                           path + ": " + std::to_string(mesh.num_vertices()) + " vertices, h = " + std::to_string(f) +
                               " of the diagonal, " + std::to_string(k) + " layer(s), texture space " +
                               shellmaps::to_string(o.shell.texture) + " (the shell apart from any parameterization)",
                           rows);
  }
  if (!any) throw InputError(path + ": no method produced a shell (" + (rows.empty() ? std::string("none ran")
                                                                  : levels > 0 ? rows[0].status.message
                                                                               : shellmaps::in_input_numbering(rows[0].status.message, ids)) + ")");
  return 0;
}

}  // namespace

SHELLMAP_COMMAND("compare", "run every offset method on a mesh and print the Figure 5 table", run_compare);

}  // namespace shellmap
