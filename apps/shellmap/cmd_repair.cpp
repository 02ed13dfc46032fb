// shellmap repair MESH -o OUT [--merge-tolerance T] [--self-intersections] [--json] [--quiet]: core/mesh/mesh_repair.h on a
// mesh file (coincident vertices, collapsed, duplicate and zero-area faces, non-manifold edges
// and vertices, orientation, unreferenced vertices), each count reported; what cannot be
// repaired is named (exit 2, nothing written).
#include <nlohmann/json.hpp>

#include <iostream>
#include <string>
#include <vector>

#include "cli_options.h"
#include "command.h"
#include "core/mesh/mesh_repair.h"
#include "mesh_repair_json.h"
#include "output_files.h"
#include "readers/read_mesh.h"

namespace shellmap {

namespace {

int run_repair(const Args& args) {
  po::options_description opts("repair options");
  opts.add_options()("output,o", po::value<std::string>(), "repaired mesh (.obj .off .vtp .ply)")(
      "merge-tolerance", po::value<double>()->default_value(shellmaps::MeshRepairOptions{}.merge_tolerance, "1e-09"),
      "merge vertices closer than this fraction of the bounding-box diagonal (0: none)")(
      "self-intersections", "also remesh faces that cross others (CGAL PMP remove_self_intersections)")(
      "json", "print the counts as JSON on stdout")("quiet,q", "no messages");
  po::options_description hidden;
  hidden.add_options()("mesh", po::value<std::string>(), "input mesh");
  po::positional_options_description pos;
  pos.add("mesh", 1);
  ParsedOptions p = parse_options(args, "repair",
                                  "MESH -o OUT [options]\n\nRepairs a triangle mesh so that `shellmap generate` accepts "
                                  "it: merges coincident vertices, removes collapsed faces (also those that repeat a vertex, as `f 1 1 2`), "
                                  "duplicate faces (the same vertices in any order) and zero-area faces, "
                                  "splits non-manifold edges and vertices, reorients faces (majority, closed parts "
                                  "outward), drops unreferenced vertices.",
                                  opts, pos, hidden);
  if (p.help) return 0;
  const auto& vm = p.vm;
  if (!vm.count("mesh")) throw UsageError("no input mesh given");
  if (!vm.count("output")) throw UsageError("no output file given (-o OUT)");
  shellmaps::MeshRepairOptions options;
  options.merge_tolerance = vm["merge-tolerance"].as<double>();
  options.remove_self_intersections = vm.count("self-intersections") > 0;
  if (!(options.merge_tolerance >= 0 && options.merge_tolerance < 1))
    throw UsageError("--merge-tolerance must be in [0, 1)");
  const std::string path = vm["mesh"].as<std::string>(), out = vm["output"].as<std::string>();
  const bool quiet = vm.count("quiet") > 0, json = vm.count("json") > 0;
  OutputFiles files({path});  // checked before anything is computed
  files.add(out, OutputKind::Mesh);

  shellmaps::TriMesh mesh;
  std::vector<std::string> warnings;
  shellmaps::ReadMeshOptions read;
  read.drop_unreferenced_vertices = false;  // counted by the repair
  read.keep_repeated_corners = true;        // removed and counted as collapsed faces
  shellmaps::Status st = shellmaps::read_mesh(path, mesh, &warnings, read);
  if (!st.ok()) throw InputError(st.message);
  if (!quiet)
    for (const auto& w : warnings) std::cerr << "warning: " << w << "\n";
  const int vertices = mesh.num_vertices(), faces = mesh.num_faces();
  const shellmaps::MeshRepairReport report = shellmaps::repair_mesh(mesh, options);
  if (!report.status.ok()) throw InputError(path + ": " + report.status.message);
  files.write_mesh(out, mesh);
  files.commit();
  if (json) {
    nlohmann::json j = repair_json(report);
    j["input"] = path;
    j["output"] = out;
    j["vertices"] = {{"before", vertices}, {"after", mesh.num_vertices()}};
    j["faces"] = {{"before", faces}, {"after", mesh.num_faces()}};
    std::cout << j.dump(2) << "\n";
  } else if (!quiet) {
    std::cerr << "wrote " << out << ": " << mesh.num_vertices() << " vertices, " << mesh.num_faces() << " faces ("
              << shellmaps::describe(report) << ")\n";
  }
  return 0;
}

}  // namespace

SHELLMAP_COMMAND("repair", "repair a dirty mesh (duplicates, non-manifold, orientation, ...) for generate", run_repair);

}  // namespace shellmap
