// shellmap demo [--out DIR] [--quiet]: the shells of a built-in mesh (bumpy-sphere, 5120
// faces, core/mesh/procedural_meshes.h) by every method, written into DIR with the base mesh
// and the offset surfaces, then the comparison table (paper Figure 5) measured on the
// shells as written: each .vtu is read back from DIR and measured, so the table describes
// the files (one computation, one truth), under the settings it prints.
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "atomic_write.h"
#include "cli_options.h"
#include "command.h"
#include "comparison_table.h"
#include "core/mesh/procedural_meshes.h"
#include "filters/shell_grid.h"
#include "filters/vtkShellGenerator.h"
#include "readers/trimesh_polydata.h"
#include "shell_file.h"
#include "shell_generation_run.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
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

// The Figure 5 row of the shell in `path`: read back, converted to the core shell and
// measured by measure_shell; its generation time is the one the file records.
shellmaps::MethodRow measure_written_shell(const shellmaps::TriMesh& mesh, const std::string& path,
                                           const std::string& method, std::string* texture) {
  const auto reader = read_shell_file(path);
  shellmaps::ShellResult result;
  shellmaps::ShellGridLabels labels;
  result.status = shellmaps::grid_to_shell(reader->GetOutput(), result.shell, &labels);
  if (!result.status.ok()) throw InputError(path + ": " + result.status.message);
  result.height = result.shell.height;
  result.requested_vertex_height = Eigen::VectorXd::Constant(result.shell.base_vertices, result.height);
  vtkDataArray* total = reader->GetOutput()->GetFieldData()->GetArray("TimeTotal");
  result.time.total = total && total->GetNumberOfTuples() > 0 ? total->GetTuple1(0) : 0.0;
  shellmaps::MethodRow row = shellmaps::measure_shell(mesh, result);
  row.name = method;
  row.full_height_face_share = -1;  // the file holds neither per-vertex achieved heights
  row.iterations = -1;              // nor the prevention loop's solves
  *texture = labels.texture_space;
  return row;
}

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
  write_mesh_atomically(mesh, base_path);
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
  // The table of the shells on disk, each read back and measured (spec §5, §6, §9).
  std::vector<shellmaps::MethodRow> rows;
  std::string texture;
  for (const DemoRun& run : runs) rows.push_back(measure_written_shell(mesh, run.shell_path, run.method, &texture));
  std::cout << "\n" << mesh_name << ": the shells written above, read back from " << dir.string()
            << " and measured (paper Figure 5)\nsettings: h = " << request.height * 100
            << "% of the bounding-box diagonal (" << runs.front().summary["height"] << "), k = " << request.layers
            << " layer, texture space " << texture << ", intersection prevention "
            << (request.prevent_intersections ? "on" : "off") << "\n";
  print_comparison_table(std::cout, "", rows);
  return 0;
}

}  // namespace

SHELLMAP_COMMAND("demo", "generate and write the shells of a built-in mesh with every method", run_demo);

}  // namespace shellmap
