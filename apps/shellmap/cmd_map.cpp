// shellmap map SHELL.vtu TEXTURE -o OUT [--tile-size S] [--fit box|uniform|none] [--edge-tolerance T]
// [--no-subdivide] [--no-cross-seams] [--inverse] [--json]: the shell map at work (spec §8, §10)
// through vtkShellMapper. Forward: TEXTURE is a tile (a mesh file: .vtp .vtu .vtk .obj .off .ply
// .stl) fitted into [0,1]^2 x [0,1], laid out over the UV domain (once, or in copies of side S),
// its long edges split, and mapped into the shell, triangles carried whole across chart seams.
// --inverse: TEXTURE lies in shell space and is mapped to texture space. Exit 0 on success
// (points outside the shell are counted, not an error), 2 on bad input or when no point lands
// in the shell (the message says why), nothing written then. OUT: .vtp/.vtk with every array,
// .vtu for a grid tile, or .obj .ply .glb (the tile's own UVs), .off .stl (no UVs) for graphics tools
// (readers/surface_writers.h: the triangles wholly in the shell).
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "output_files.h"
#include "cli_options.h"
#include "command.h"
#include "core/mapping/tile_fit.h"
#include "filters/vtkShellMapper.h"
#include "progress_bar.h"
#include "shell_file.h"
#include "readers/read_mesh.h"
#include "readers/read_vtk_xml.h"
#include "readers/trimesh_polydata.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLUnstructuredGridReader.h"

namespace shellmap {

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// The geometry of TEXTURE: .vtp / .vtu with their arrays through VTK's XML readers, other mesh
// formats through read_mesh (positions and triangles).
vtkSmartPointer<vtkPointSet> read_geometry(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": no such file");
  const std::string ext = lower_extension(path);
  if (ext == ".vtp" || ext == ".vtu") {
    vtkSmartPointer<vtkXMLReader> r;
    if (ext == ".vtp") r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    else r = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
    const shellmaps::Status st = shellmaps::read_vtk_xml(
        path, r, ext == ".vtp" ? "VTK XML polydata file (.vtp)" : "VTK XML unstructured grid (.vtu)");
    if (!st.ok()) throw InputError(st.message);
    vtkSmartPointer<vtkPointSet> out = vtkPointSet::SafeDownCast(r->GetOutputDataObject(0));
    if (!out) throw InputError(path + ": no points");
    if (out->GetNumberOfPoints() == 0) throw InputError(path + ": no points");
    return out;
  }
  shellmaps::TriMesh mesh;
  const shellmaps::Status st = shellmaps::read_mesh(path, mesh);
  if (!st.ok()) throw InputError(st.message);
  return shellmaps::trimesh_to_polydata(mesh);
}

long long field_count(vtkDataObject* d, const char* name) {
  vtkDataArray* a = d->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() > 0 ? static_cast<long long>(a->GetTuple1(0)) : -1;
}

double field_value(vtkDataObject* d, const char* name) {
  vtkDataArray* a = d->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() > 0 ? a->GetTuple1(0) : 0.0;
}

int run_map(const Args& args) {
  po::options_description opts("map options");
  opts.add_options()("output,o", po::value<std::string>(), "output file: a surface to .vtp/.vtk (every array) or .obj, .ply, .glb (with the tile's own UVs), .off, "
      ".stl (no UVs: the format has none) (triangles wholly in the shell); a grid to .vtu/.vtk")(
      "tile-size", po::value<double>()->default_value(0.0), "UV side of one tile copy (0: place the tile once)")(
      "fit", po::value<std::string>()->default_value("box"),
      "fit the tile into the unit tile: box (each axis onto [0,1]) | uniform (proportions kept) | none")(
      "no-cross-seams", "tear triangles at chart seams instead of carrying them across (spec §10)")(
      "edge-tolerance", po::value<double>()->default_value(0.0),
      "longest texture-space edge after subdivision (0: the median shortest texture-tet edge)")(
      "no-subdivide", "do not split long edges")("inverse", "map shell space -> texture space")(
      "json", "print one JSON object instead of text")("threads", po::value<int>()->default_value(0),
                                                        "threads (0: all cores)")("quiet,q", "no progress bar");
  po::options_description hidden;
  hidden.add_options()("shell", po::value<std::string>(), "shell grid")("texture", po::value<std::string>(),
                                                                        "geometry");
  po::positional_options_description pos;
  pos.add("shell", 1).add("texture", 1);
  ParsedOptions p = parse_options(
      args, "map",
      "SHELL.vtu TEXTURE -o OUT.vtp [--tile-size S] [--fit box|uniform|none] [--inverse] [--json]\n\nThe shell "
      "map (spec §8). Forward: TEXTURE is a tile in its own units, fitted into [0,1]^2 x [0,1] (--fit), laid out over the UV domain (once, or in copies "
      "of side S), w scaled to the texture height, long edges split, mapped into the shell; triangles crossing a chart seam are carried whole into the neighbouring chart "
      "by the seam's transition (spec §10). --inverse: TEXTURE lies in shell space and is mapped to texture space.\nPoints in no tet are flagged (point array Outside) "
      "and counted.",
      opts, pos, hidden);
  if (p.help) return 0;
  if (!p.vm.count("shell")) throw UsageError("no shell file given");
  if (!p.vm.count("texture")) throw UsageError("no texture geometry given");
  if (!p.vm.count("output")) throw UsageError("no output file given (-o OUT.vtp)");
  const std::string shell_path = p.vm["shell"].as<std::string>(), texture_path = p.vm["texture"].as<std::string>(),
                    out_path = p.vm["output"].as<std::string>();
  const double tile = p.vm["tile-size"].as<double>(), tol = p.vm["edge-tolerance"].as<double>();
  if (!(tile >= 0) || !std::isfinite(tile)) throw UsageError("--tile-size must be >= 0");
  if (!(tol >= 0) || !std::isfinite(tol)) throw UsageError("--edge-tolerance must be >= 0");
  if (p.vm["threads"].as<int>() < 0) throw UsageError("--threads must be >= 0");
  shellmaps::TileFit fit = shellmaps::TileFit::Box;
  if (!shellmaps::parse_tile_fit(p.vm["fit"].as<std::string>(), fit))
    throw UsageError("unknown --fit '" + p.vm["fit"].as<std::string>() + "' (box, uniform or none)");

  const auto t0 = std::chrono::steady_clock::now();
  OutputFiles files({shell_path, texture_path});
  files.add(out_path, OutputKind::MappedTexture);
  const auto reader = read_shell_file(shell_path);
  vtkSmartPointer<vtkPointSet> geometry = read_geometry(texture_path);
  const bool grid_out = vtkUnstructuredGrid::SafeDownCast(geometry) != nullptr;
  const std::string out_ext = lower_extension(out_path);
  if (grid_out && out_ext != ".vtu" && out_ext != ".vtk")
    throw UsageError("the geometry is an unstructured grid: write it to .vtu or .vtk, not '" + out_path + "'");
  if (!grid_out && out_ext == ".vtu")
    throw UsageError("the geometry is a surface: write it to " + extension_list(OutputKind::Surface) + ", not '" +
                     out_path + "'");

  vtkNew<vtkShellMapper> mapper;
  mapper->SetInputConnection(0, reader->GetOutputPort());
  mapper->SetInputData(1, geometry);
  mapper->SetTileSize(tile);
  mapper->SetEdgeTolerance(tol);
  mapper->SetSubdivideEdges(p.vm.count("no-subdivide") == 0);
  mapper->SetInverse(p.vm.count("inverse") > 0);
  mapper->SetFit(static_cast<int>(fit));
  mapper->SetCrossSeams(p.vm.count("no-cross-seams") == 0);
  mapper->SetNumberOfThreads(p.vm["threads"].as<int>());
  {
    ProgressBar bar(mapper, "map", p.vm.count("quiet") > 0);
    mapper->GlobalWarningDisplayOff();
    mapper->Update();
    mapper->GlobalWarningDisplayOn();
  }
  if (!mapper->GetLastErrorMessage().empty()) {
    // Name the file the filter's "input 0" (the shell) or "input 1" (the geometry) stands for.
    const std::string& e = mapper->GetLastErrorMessage();
    if (e.rfind("input 0", 0) == 0) throw InputError(shell_path + ": " + e.substr(e.find(' ', 6) + 1));
    if (e.rfind("input 1", 0) == 0) throw InputError(texture_path + ": " + e.substr(e.find(' ', 6) + 1));
    throw InputError(e);
  }
  vtkDataObject* out = mapper->GetOutputDataObject(0);
  auto* ps = vtkPointSet::SafeDownCast(out);
  if (!ps || field_count(out, "MappedPoints") < 0) throw InputError(shell_path + ": the map failed");
  files.write_dataset(out_path, out);
  files.commit();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const long long points = ps->GetNumberOfPoints(), mapped = field_count(out, "MappedPoints"),
                  outside = field_count(out, "OutsidePoints"), copies = field_count(out, "TileCopies");
  if (p.vm.count("json")) {
    nlohmann::json j;
    j["shell"] = shell_path;
    j["texture"] = texture_path;
    j["output"] = out_path;
    j["mode"] = p.vm.count("inverse") ? "inverse" : "forward";
    j["points"] = points;
    j["cells"] = static_cast<long long>(ps->GetNumberOfCells());
    j["mapped"] = mapped;
    j["outside"] = outside;
    j["tile_copies"] = copies;
    if (!p.vm.count("inverse")) {
      j["fit"] = shellmaps::to_string(fit);
      // Area share of the base faces whose prisms receive mapped geometry (core/mapping/covered_share.h).
      j["covered_share"] = field_value(out, "CoveredShare");
      // Seams against the tiling's symmetries, in tiles (core/texture/seam_residual.h; 0 = seamless).
      if (tile > 0 && out->GetFieldData()->GetArray("SeamResidualMax"))
        j["seam_residual"] = {{"max", field_value(out, "SeamResidualMax")}, {"mean", field_value(out, "SeamResidualMean")}};
    }
    if (field_count(out, "TornTriangles") >= 0) {
      j["torn_triangles"] = field_count(out, "TornTriangles");
      j["torn_triangles_without_seams"] = field_count(out, "TornTrianglesBefore");
      j["seam_crossings"] = field_count(out, "SeamCrossings");
      j["outside_triangles"] = field_count(out, "OutsideTriangles");
      // Of the torn and outside ones: carried over seams whole, but with corners far apart.
      j["far_apart_triangles"] = field_count(out, "FarApartTriangles");
    }
    j["time_s"] = seconds;
    print_json(j);
  } else {
    char line[400];
    std::snprintf(line, sizeof line,
                  "%s -> %s\n  points        %lld\n  mapped        %lld\n  outside       %lld\n  tile copies   %lld\n",
                  texture_path.c_str(), out_path.c_str(), points, mapped, outside, copies);
    std::cout << line;
    if (field_count(out, "TornTriangles") >= 0) {
      std::snprintf(line, sizeof line,
                    "  torn          %lld (%lld without seam transitions; %lld carried across, %lld not: "
                    "their corners far apart)\n",
                    field_count(out, "TornTriangles"), field_count(out, "TornTrianglesBefore"),
                    field_count(out, "SeamCrossings"), field_count(out, "FarApartTriangles"));
      std::cout << line;
    }
    if (!p.vm.count("inverse")) {
      std::snprintf(line, sizeof line, "  covered       %.1f%% of the surface area\n", 100 * field_value(out, "CoveredShare"));
      std::cout << line;
    }
    std::snprintf(line, sizeof line, "  time          %.3f s\n", seconds);
    std::cout << line;
  }
  return 0;
}

}  // namespace

SHELLMAP_COMMAND("map", "map a geometric texture into a shell (.vtu), or shell points back (--inverse)", run_map);

}  // namespace shellmap
