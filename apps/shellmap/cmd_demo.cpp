// shellmap demo [--out DIR] [--quiet]: the shells of a built-in mesh (bumpy-sphere, 5120
// faces, core/procedural_meshes.h) by every method, written into DIR with the base mesh
// and the offset surfaces. The runs are a list and a loop so that more methods, or a
// comparison table over `runs`, can be added at the end.
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "atomic_write.h"
#include "cli_options.h"
#include "command.h"
#include "comparison_table.h"
#include "core/procedural_meshes.h"
#include "filters/vtkShellGenerator.h"
#include "readers/read_mesh.h"
#include "readers/trimesh_polydata.h"
#include "shell_generation_run.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

namespace shellmap {

namespace {

struct DemoMethod {
  const char* name;  // also the file-name stem
  int method;        // vtkShellGenerator::MethodType
};

const std::vector<DemoMethod>& demo_methods() {
  static const std::vector<DemoMethod> all = {{"barrier", vtkShellGenerator::BARRIER},
                                              {"poisson", vtkShellGenerator::POISSON},
                                              {"poisson-lsq", vtkShellGenerator::POISSON_LSQ},
                                              {"normal", vtkShellGenerator::NORMAL},
                                              {"distance-gradient", vtkShellGenerator::DISTANCE_GRADIENT}};
  return all;
}

struct DemoRun {
  std::string method;
  vtkSmartPointer<vtkShellGenerator> generator;  // outputs: the shell and the offset surface
  nlohmann::json summary;                        // shell_summary()
  std::string shell_path, surface_path;
};

int run_demo(const Args& args) {
  po::options_description opts("demo options");
  opts.add_options()("out", po::value<std::string>()->default_value("shellmaps-demo"), "output folder")(
      "quiet,q", "no progress bars or messages");
  ParsedOptions p = parse_options(args, "demo", "[--out DIR] [--quiet]\n\nGenerates the shells of the built-in "
                                  "bumpy sphere with every method and writes them into DIR.", opts);
  if (p.help) return 0;
  const bool quiet = p.vm.count("quiet") > 0;
  const std::filesystem::path dir = p.vm["out"].as<std::string>();
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) throw InputError("cannot create folder '" + dir.string() + "'");

  const std::string mesh_name = "bumpy-sphere";
  shellmaps::Status st;
  const shellmaps::TriMesh mesh = shellmaps::make_named_mesh(mesh_name, &st);
  if (!st.ok()) throw InputError(st.message);
  const std::string base_path = (dir / (mesh_name + ".obj")).string();
  st = shellmaps::write_mesh(base_path, mesh);
  if (!st.ok()) throw InputError(st.message);
  std::cout << "wrote " << base_path << " (base mesh: " << mesh.num_vertices() << " vertices, " << mesh.num_faces()
            << " faces)\n";

  GenerateRequest request;  // defaults: h = 10% of the diagonal, one layer, auto texture space
  vtkSmartPointer<vtkPolyData> input = shellmaps::trimesh_to_polydata(mesh);
  std::vector<DemoRun> runs;
  for (const DemoMethod& m : demo_methods()) {
    request.method = m.method;
    DemoRun run;
    run.method = m.name;
    run.generator = run_shell_generator(input, request, mesh_name + " (" + m.name + ")", quiet);
    run.summary = shell_summary(run.generator);
    run.shell_path = (dir / (mesh_name + "_" + m.name + ".vtu")).string();
    run.surface_path = (dir / (mesh_name + "_" + m.name + "_offset.vtp")).string();
    write_dataset_atomically(run.generator->GetOutput(), run.shell_path);
    write_dataset_atomically(run.generator->GetOffsetSurface(), run.surface_path);
    std::cout << "wrote " << run.shell_path << " (" << run.summary["tets"] << " tets, mean offset "
              << run.summary["mean_offset"] << ", " << run.summary["inverted_tets"] << " inverted, "
              << run.summary["time_s"]["total"] << " s) and " << run.surface_path << "\n";
    runs.push_back(std::move(run));
  }
  // More reports over `runs` (e.g. a stretch comparison table) go here.
  std::cout << "\n";
  print_method_comparison(std::cout, mesh, 0.1, 1, mesh_name + ": stretch by method (paper Figure 5), h = 10% of the diagonal, k = 1");
  return 0;
}

}  // namespace

SHELLMAP_COMMAND("demo", "generate and write the shells of a built-in mesh with every method", run_demo);

}  // namespace shellmap
