// shellmap generate MESH -o SHELL.vtu [--method M] [--height H | --height-fraction F]
// [--layers K] [--height-array NAME] [--texture auto|intrinsic|uv|lscm|atlas] [--offset-surface OUT.vtp]
// [--iterations N] [--tolerance T] (method barrier) [--no-prevent-intersections]
// [--max-height-ratio R] [--compression lz4|zlib|none]
// [--repair] [--json] [--quiet]: the shell of a mesh file (vtkShellGenerator), written atomically.
#include <algorithm>
#include <chrono>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "output_files.h"
#include "cli_options.h"
#include "command.h"
#include "core/mesh/mesh_checks.h"
#include "core/texture/texture_space_kind.h"
#include "core/mesh/mesh_orientation.h"
#include "core/mesh/mesh_repair.h"
#include "core/offset/offset_method.h"
#include "mesh_repair_json.h"
#include "filters/vtkShellGenerator.h"
#include "core/validity/shell_intersections.h"
#include "readers/read_mesh.h"
#include "readers/read_vtk_xml.h"
#include "readers/trimesh_polydata.h"
#include "shell_generation_run.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkPointData.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkPolyDataReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkUnstructuredGrid.h"

namespace shellmap {

namespace {

vtkSmartPointer<vtkPolyData> read_polydata_with_arrays(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".vtp" && ext != ".vtk") throw UsageError("--height-array needs a .vtp or .vtk mesh (point arrays), got '" + path + "'");
  if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": no such file");
  vtkSmartPointer<vtkPolyData> out;
  if (ext == ".vtp") {
    vtkNew<vtkXMLPolyDataReader> r;
    const shellmaps::Status st = shellmaps::read_vtk_xml(path, r, "VTK XML polydata file (.vtp)");
    if (!st.ok()) throw InputError(st.message);
    out = r->GetOutput();
  } else {
    // Legacy .vtk through read_mesh's checks first (counts, indices), then read with its arrays.
    shellmaps::TriMesh checked;
    const shellmaps::Status st = shellmaps::read_mesh(path, checked);
    if (!st.ok()) throw InputError(st.message);
    vtkNew<vtkPolyDataReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    out = r->GetOutput();
  }
  if (!out || out->GetNumberOfPolys() + out->GetNumberOfStrips() == 0) throw InputError(path + ": no triangles read");
  return out;
}

// --height-array NAME: h_i = NAME_i * s, with s = --height (mesh units per array unit), or
// s = --height-fraction (then times the bounding-box diagonal), or s = 1 when neither is
// given (the array holds absolute heights). The scaled copy replaces the array.
void scale_height_array(vtkPolyData* input, GenerateRequest& req, bool scaled) {
  vtkDataArray* a = input->GetPointData()->GetArray(req.height_array.c_str());
  if (!a) return;  // the generator names the missing array
  const double s = scaled ? req.height : 1.0;
  if (!scaled) req.height_is_fraction = false;
  vtkSmartPointer<vtkDoubleArray> copy = vtkSmartPointer<vtkDoubleArray>::New();
  copy->SetName(a->GetName());
  copy->SetNumberOfComponents(a->GetNumberOfComponents());
  copy->SetNumberOfTuples(a->GetNumberOfTuples());
  for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
    for (int c = 0; c < a->GetNumberOfComponents(); ++c) copy->SetComponent(t, c, a->GetComponent(t, c) * s);
  input->GetPointData()->RemoveArray(req.height_array.c_str());
  input->GetPointData()->AddArray(copy);
  req.height = 1.0;
}

// The validity keys of `shellmap check` (spec §5: the exact detection vtkShellValidity runs,
// here on the shell the summary read back) and the prevention figures of the generator's field data.
void add_validity(nlohmann::json& summary, const shellmaps::Shell& shell, vtkUnstructuredGrid* grid) {
  const shellmaps::ShellIntersections r = shellmaps::detect_shell_intersections(shell);
  if (!r.status.ok()) throw InputError("validity check failed: " + r.status.message);
  vtkFieldData* fd = grid->GetFieldData();
  auto value = [fd](const char* name, double fallback) {
    vtkDataArray* a = fd ? fd->GetArray(name) : nullptr;
    return a && a->GetNumberOfTuples() > 0 ? a->GetTuple1(0) : fallback;
  };
  summary["offset_self_intersections"] = static_cast<long long>(r.offset_self_intersections());
  summary["offset_base_intersections"] = static_cast<long long>(r.offset_base_intersections());
  summary["degenerate_faces"] = static_cast<long long>(r.degenerate_faces.size());
  summary["valid"] = r.valid();
  summary["min_achieved_height_fraction"] = value("MinAchievedHeightFraction", 1.0);
  summary["redirected_vertices"] = static_cast<long long>(value("RedirectedVertices", 0));
  // The method's own loop: the barrier's descent steps, else the prevention solves.
  if (!summary.contains("iterations"))
    summary["iterations"] = static_cast<long long>(value("PreventionIterations", 1));
  // Why the prevention loop stopped ("converged", "iteration limit", ...), when it ran.
  vtkAbstractArray* stop = fd ? fd->GetAbstractArray("PreventionStop") : nullptr;
  if (auto* text = vtkStringArray::SafeDownCast(stop); text && text->GetNumberOfValues() > 0)
    summary["prevention_stop"] = text->GetValue(0);
}

// A mesh the shell preconditions refuse (after the orientation the generator fixes itself) but
// that `--repair` would fix: refused here with the precondition's message and that hint.
void refuse_repairable(const shellmaps::TriMesh& mesh, const std::string& path, const shellmaps::InputNumbering& ids) {
  shellmaps::TriMesh probe = mesh;
  if (!shellmaps::orient_faces(probe).status.ok()) return;  // the generator names the Moebius edge
  const shellmaps::Status st = shellmaps::validate_for_shell(probe);
  if (st.ok()) return;
  if (shellmaps::repair_mesh(probe).status.ok())
    throw InputError(path + ": " + shellmaps::in_input_numbering(st.message, ids) + "; --repair (or shellmap repair) fixes this");
}

// A default value as the help prints it: 0.003, not 0.0030000000000000001.
std::string shortest(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

int run_generate(const Args& args) {
  const GenerateRequest defaults;  // vtkShellGenerator's, which are core's ShellOptions
  const std::string default_method = shellmaps::to_string(static_cast<shellmaps::OffsetMethod>(defaults.method));
  po::options_description opts("generate options");
  opts.add_options()("output,o", po::value<std::string>(), "output shell (.vtu)")(
      "method", po::value<std::string>()->default_value(default_method), "barrier | poisson | poisson-lsq | normal | distance-gradient")(
      "height", po::value<double>(), "absolute height h (units of the mesh)")(
      "height-fraction", po::value<double>(), ("height as a fraction of the bounding-box diagonal (default " + shortest(defaults.height) + ")").c_str())(
      "layers", po::value<int>()->default_value(defaults.layers), "number of layers k >= 1")(
      "height-array", po::value<std::string>(),
      "per-vertex height: a point array of a .vtp/.vtk input, in mesh units; times --height S, or times "
      "--height-fraction F and the bounding-box diagonal, when given")(
      "texture", po::value<std::string>(), "texture space: auto | intrinsic | uv | lscm | atlas (auto, the default: uv when the mesh has UVs, else atlas)")(
      "offset-surface", po::value<std::string>(), ("also write the offset surface S' (" + extension_list(OutputKind::Surface) + ")").c_str())(
      "iterations", po::value<int>()->default_value(defaults.iterations), "method barrier: descent iterations in all (>= 1)")(
      "tolerance", po::value<double>()->default_value(defaults.tolerance, shortest(defaults.tolerance)),
      "method barrier: stop when one step lowers the energy by less than this fraction")(
      "max-height-ratio", po::value<double>()->default_value(defaults.max_height_ratio),
      "height ceiling R >= 1: no shell vertex farther than R h from its base vertex")(
      "compression", po::value<std::string>()->default_value("lz4"), "compressor of the .vtu: lz4 | zlib | none")(
      "no-prevent-intersections", "keep the full height everywhere, even where the shell self-intersects (not barrier: always certified)")(
      "repair", "repair the mesh first, as `shellmap repair --self-intersections` does (duplicates, faces that "
                "repeat a vertex, non-manifold, zero-area faces, ..., faces that cross others; when CGAL cannot "
                "remove every crossing, the rest is repaired and the crossing named)")(
      "json", "print a JSON summary on stdout")("quiet,q", "no progress bar or messages");
  po::options_description hidden;
  hidden.add_options()("mesh", po::value<std::string>(), "input mesh");
  po::positional_options_description pos;
  pos.add("mesh", 1);
  ParsedOptions p = parse_options(args, "generate",
                                  "MESH -o SHELL.vtu [options]\n\nBuilds the tet shell of a triangle mesh "
                                  "(spec sections 2-4) and writes it as a .vtu.",
                                  opts, pos, hidden);
  if (p.help) return 0;
  const auto& vm = p.vm;
  if (!vm.count("mesh")) throw UsageError("no input mesh given");
  if (!vm.count("output")) throw UsageError("no output file given (-o SHELL.vtu)");
  if (vm.count("height") && vm.count("height-fraction"))
    throw UsageError("give either --height or --height-fraction, not both");
  GenerateRequest req;
  req.method = parse_method_option(vm["method"].as<std::string>());
  if (vm.count("height")) {
    req.height = vm["height"].as<double>();
    req.height_is_fraction = false;
  } else if (vm.count("height-fraction")) {
    req.height = vm["height-fraction"].as<double>();
  }
  if (!(req.height > 0)) throw UsageError("the height must be > 0, got " + std::to_string(req.height));
  if (!std::isfinite(req.height)) throw UsageError("the height must be a finite number, got " + shortest(req.height));
  req.layers = vm["layers"].as<int>();
  if (req.layers < 1 || req.layers > 1024) throw UsageError("--layers must be in 1..1024, got " + std::to_string(req.layers));
  if (vm.count("texture")) {
    const std::string t = vm["texture"].as<std::string>();
    shellmaps::TextureSpaceKind kind;  // its value is vtkShellGenerator's texture code
    if (t == "auto") req.texture = vtkShellGenerator::TEXTURE_AUTO;
    else if (shellmaps::parse_texture_space(t, kind)) req.texture = static_cast<int>(kind);
    else throw UsageError("unknown texture space '" + t + "' (auto, intrinsic, uv, lscm or atlas)");
  }
  req.prevent_intersections = vm.count("no-prevent-intersections") == 0;
  req.iterations = vm["iterations"].as<int>();
  req.tolerance = vm["tolerance"].as<double>();
  if (req.iterations < 1) throw UsageError("--iterations must be >= 1");
  if (!(req.tolerance >= 0.0 && req.tolerance < 1.0)) throw UsageError("--tolerance must be in [0, 1)");
  req.max_height_ratio = vm["max-height-ratio"].as<double>();
  if (!(req.max_height_ratio >= 1.0)) throw UsageError("--max-height-ratio must be >= 1");
  const std::string compression = vm["compression"].as<std::string>();
  XmlCompression compressor = XmlCompression::LZ4;
  if (compression == "zlib") compressor = XmlCompression::ZLib;
  else if (compression == "none") compressor = XmlCompression::None;
  else if (compression != "lz4") throw UsageError("unknown --compression '" + compression + "' (lz4, zlib or none)");
  const bool quiet = vm.count("quiet") > 0, json = vm.count("json") > 0;
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  const auto t_read = Clock::now();
  const std::string mesh_path = vm["mesh"].as<std::string>(), out = vm["output"].as<std::string>();

  // Every output is checked before the (possibly long) computation.
  OutputFiles files({mesh_path});
  files.add(out, OutputKind::Shell);
  const std::string surface_out = vm.count("offset-surface") ? vm["offset-surface"].as<std::string>() : "";
  if (!surface_out.empty()) files.add(surface_out, OutputKind::Surface);

  vtkSmartPointer<vtkPolyData> input;
  nlohmann::json repair;
  // The mesh as read, kept to add the --repair hint to a refusal (checked only when the generator
  // refuses, so a good mesh is not checked twice); empty with --repair or --height-array.
  shellmaps::TriMesh unrepaired;
  shellmaps::InputNumbering ids;  // the file's vertex and face ids, for messages and BaseVertexId
  if (!vm.count("height-array")) {
    shellmaps::TriMesh mesh;
    std::vector<std::string> warnings;
    shellmaps::ReadMeshOptions read;
    read.keep_repeated_corners = vm.count("repair") > 0;  // removed and counted by the repair
    const shellmaps::Status st = shellmaps::read_mesh(mesh_path, mesh, &warnings, read, &ids);
    if (!st.ok() && st.message.find("repeats vertex") != std::string::npos)
      throw InputError(st.message + "; --repair (or shellmap repair) removes such faces");
    if (!st.ok()) throw InputError(st.message);
    if (!quiet)
      for (const auto& w : warnings) std::cerr << "warning: " << w << "\n";
    if (vm.count("repair")) {
      // As `repair --self-intersections` (a base that crosses itself has no valid shell); where
      // CGAL cannot remove every crossing, the rest is repaired and generation names the crossing.
      shellmaps::MeshRepairOptions full;
      full.remove_self_intersections = true;
      shellmaps::TriMesh crossed = mesh;
      shellmaps::MeshRepairReport report = shellmaps::repair_mesh(crossed, full);
      if (report.status.ok()) {
        mesh = std::move(crossed);
      } else {
        const std::string crossing = report.status.message;
        report = shellmaps::repair_mesh(mesh);
        if (report.status.ok() && !quiet)
          std::cerr << "warning: " << shellmaps::in_input_numbering(crossing, ids) << "; repaired the rest\n";
      }
      if (!report.status.ok())
        throw InputError(mesh_path + ": " + shellmaps::in_input_numbering(report.status.message, ids));
      ids = shellmaps::InputNumbering();  // repair renumbers: later ids are the repaired mesh's
      repair = repair_json(report);
      if (!quiet && report.changes() > 0) std::cerr << "warning: repaired: " << shellmaps::describe(report) << "\n";
    }
    input = shellmaps::trimesh_to_polydata(mesh, &ids);
    if (!vm.count("repair")) unrepaired = std::move(mesh);
  } else {
    // A per-vertex height lives in a point array: read the polydata as it is, so the array
    // keeps its vertex order (read_mesh would drop unreferenced vertices and renumber).
    req.height_array = vm["height-array"].as<std::string>();
    input = read_polydata_with_arrays(mesh_path);
    scale_height_array(input, req, vm.count("height") + vm.count("height-fraction") > 0);
  }
  // Heights past the coordinate limit overflow the volumes and predicates: say so.
  const double diagonal = input->GetLength();
  const double h = req.height_array.empty() ? (req.height_is_fraction ? req.height * diagonal : req.height) : 0.0;
  if (!(h <= shellmaps::kMaxCoordinate))
    throw UsageError("the height " + shortest(h) + " overflows (heights and coordinates must stay below 1e100)");

  check_shell_memory(input->GetNumberOfPolys() + input->GetNumberOfStrips(), req.layers, req.method, mesh_path);
  const double read_s = since(t_read);
  const auto t_compute = Clock::now();
  vtkSmartPointer<vtkShellGenerator> gen;
  try {
    gen = run_shell_generator(input, req, mesh_path, quiet || json);
  } catch (const InputError&) {
    if (unrepaired.num_faces() > 0) refuse_repairable(unrepaired, mesh_path, ids);  // throws with the hint
    throw;
  }
  unrepaired = shellmaps::TriMesh();
  const double compute_s = since(t_compute);
  const auto t_summary = Clock::now();
  nlohmann::json summary;
  {
    shellmaps::Shell shell;  // read back once, for the summary and the check
    summary = shell_summary(gen, &shell);
    if (json) add_validity(summary, shell, gen->GetOutput());  // the exact check (spec §5): only when it is printed
  }
  const double summary_s = since(t_summary);
  const auto t_write = Clock::now();
  files.set_compression(compressor);
  files.write_dataset(out, gen->GetOutput());
  if (!surface_out.empty()) files.write_dataset(surface_out, gen->GetOffsetSurface());
  files.commit();
  // End to end: reading the mesh, the generator's run, the summary (with --json: its exact check), writing.
  summary["time_s"]["read"] = read_s;
  summary["time_s"]["compute"] = compute_s;
  summary["time_s"]["write"] = since(t_write);
  summary["time_s"]["summary"] = summary_s;
  summary["compression"] = compression;
  if (json) {
    if (!repair.is_null()) summary["repair"] = repair;
    summary["input"] = mesh_path;
    summary["output"] = out;
    print_json(summary);
  } else if (!quiet) {
    std::cerr << "wrote " << out << ": " << summary["vertices"] << " points, " << summary["tets"] << " tets ("
              << summary["method"].get<std::string>() << ", h = " << summary["height"] << ", "
              << summary["inverted_tets"] << " inverted)\n";
  }
  return 0;
}

}  // namespace

SHELLMAP_COMMAND("generate", "build the tet shell of a mesh (poisson, poisson-lsq, normal, distance-gradient, barrier)",
                 run_generate);

}  // namespace shellmap
