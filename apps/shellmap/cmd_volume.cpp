// shellmap volume SHELL.vtu TEXTURE -o OUT.vti [--spacing S | --dims N] [--tile-size S] [--json]:
// a volume texture sampled in world space through the inverse shell map (spec §10) by
// vtkShellVolumeTexture. TEXTURE is a .vti over the unit tile or a procedural texture (checker,
// noise, rings). The output image volume-renders in ParaView as it is: points in no shell tet
// are blanked (vtkGhostType). --shell-output also writes the shell with the texture at its points.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "output_files.h"
#include "cli_options.h"
#include "command.h"
#include "core/mapping/volume_texture.h"
#include "filters/vtkShellVolumeTexture.h"
#include "readers/read_vtk_xml.h"
#include "progress_bar.h"
#include "shell_file.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLImageDataReader.h"

namespace shellmap {

namespace {

long long field_count(vtkDataObject* d, const char* name) {
  vtkDataArray* a = d->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() > 0 ? static_cast<long long>(a->GetTuple1(0)) : -1;
}

int run_volume(const Args& args) {
  po::options_description opts("volume options");
  opts.add_options()("output,o", po::value<std::string>(), "output image (.vti)")(
      "spacing", po::value<double>(), "grid spacing in world units")(
      "dims", po::value<int>()->default_value(64), "grid points along the longest side of the shell's bounds")(
      "tile-size", po::value<double>()->default_value(0.0), "UV side of one texture copy (0: once over the UV domain)")(
      "shell-output", po::value<std::string>(), "also write the shell with the texture at its points (.vtu)")(
      "json", "print one JSON object instead of text")("quiet,q", "no progress bar");
  po::options_description hidden;
  hidden.add_options()("shell", po::value<std::string>(), "shell grid")("texture", po::value<std::string>(), "texture");
  po::positional_options_description pos;
  pos.add("shell", 1).add("texture", 1);
  ParsedOptions p = parse_options(
      args, "volume",
      "SHELL.vtu TEXTURE -o OUT.vti [--spacing S | --dims N] [--tile-size S] [--json]\n\nA volume texture sampled "
      "in world space through the inverse shell map (spec §10). TEXTURE: a .vti over the unit tile (its extent "
      "stretched onto [0,1]^3, point scalars) or a procedural texture: checker, noise, rings. It repeats over "
      "texture space like a geometric tile (copies of side S in UV, w over the texture height). Points in no "
      "shell tet are blanked (vtkGhostType), so the image volume-renders in ParaView as it is.",
      opts, pos, hidden);
  if (p.help) return 0;
  if (!p.vm.count("shell")) throw UsageError("no shell file given");
  if (!p.vm.count("texture")) throw UsageError("no texture given (a .vti, or checker, noise or rings)");
  if (!p.vm.count("output")) throw UsageError("no output file given (-o OUT.vti)");
  const std::string shell_path = p.vm["shell"].as<std::string>(), texture = p.vm["texture"].as<std::string>(),
                    out_path = p.vm["output"].as<std::string>();
  OutputFiles files({shell_path, texture});  // every output checked before sampling
  files.add(out_path, OutputKind::Image);
  const std::string shell_out = p.vm.count("shell-output") ? p.vm["shell-output"].as<std::string>() : "";
  if (!shell_out.empty()) files.add(shell_out, OutputKind::Grid);
  const double tile = p.vm["tile-size"].as<double>();
  if (!(tile >= 0) || !std::isfinite(tile)) throw UsageError("--tile-size must be >= 0");
  const int dims = p.vm["dims"].as<int>();
  if (dims < 2 || dims > 4096) throw UsageError("--dims must be in 2..4096");
  double spacing = 0;
  if (p.vm.count("spacing")) {
    spacing = p.vm["spacing"].as<double>();
    if (!(spacing > 0) || !std::isfinite(spacing)) throw UsageError("--spacing must be > 0");
  }

  const auto t0 = std::chrono::steady_clock::now();
  const auto reader = read_shell_file(shell_path);
  vtkNew<vtkShellVolumeTexture> filter;
  filter->SetInputConnection(0, reader->GetOutputPort());
  shellmaps::VolumeTextureKind kind;
  vtkNew<vtkXMLImageDataReader> image;
  if (shellmaps::parse_procedural_texture(texture, kind)) {
    filter->SetProceduralTexture(static_cast<int>(kind));
  } else {
    if (!std::filesystem::is_regular_file(texture))
      throw InputError(texture + ": no such file (a texture is a .vti, or checker, noise or rings)");
    const shellmaps::Status st = shellmaps::read_vtk_xml(texture, image, "VTK XML image file (.vti)");
    if (!st.ok()) throw InputError(st.message);
    filter->SetInputConnection(1, image->GetOutputPort());
  }
  filter->SetTileSize(tile);
  // The grid spans the shell's bounds with (nearly) cubic voxels: --spacing, or --dims points
  // along the longest side.
  reader->Update();
  double b[6];
  reader->GetOutput()->GetBounds(b);
  const double longest = std::max({b[1] - b[0], b[3] - b[2], b[5] - b[4]});
  if (!(longest > 0) || !std::isfinite(longest)) throw InputError(shell_path + ": the shell's bounds are flat or not finite");
  const double step = spacing > 0 ? spacing : longest / (dims - 1);
  int n[3];
  double grid_points = 1;
  for (int a = 0; a < 3; ++a) {
    const double count = std::max(2.0, std::ceil((b[2 * a + 1] - b[2 * a]) / step - 1e-9) + 1);
    grid_points *= count;
    n[a] = static_cast<int>(std::min(count, 1e9));
  }
  if (grid_points > static_cast<double>(1LL << 28))
    throw UsageError("--spacing " + std::to_string(step) + " would need more than 2^28 grid points");
  filter->SetSamplingDimensions(n);
  {
    ProgressBar bar(filter, "volume", p.vm.count("quiet") > 0);
    filter->GlobalWarningDisplayOff();
    filter->Update();
    filter->GlobalWarningDisplayOn();
  }
  if (!filter->GetLastErrorMessage().empty()) {
    const std::string& e = filter->GetLastErrorMessage();
    if (e.rfind("input 0", 0) == 0) throw InputError(shell_path + ": " + e.substr(e.find(' ', 6) + 1));
    if (e.rfind("input 1", 0) == 0) throw InputError(texture + ": " + e.substr(e.find(' ', 6) + 1));
    throw InputError(e);
  }
  vtkDataObject* out = filter->GetOutputDataObject(0);
  if (field_count(out, "Voxels") < 0) throw InputError(shell_path + ": the volume could not be sampled");
  files.write_dataset(out_path, out);
  if (!shell_out.empty()) files.write_dataset(shell_out, filter->GetOutputDataObject(1));
  files.commit();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const long long voxels = field_count(out, "Voxels"), inside = field_count(out, "InsideVoxels");
  int d[3];
  vtkImageData::SafeDownCast(out)->GetDimensions(d);
  if (p.vm.count("json")) {
    nlohmann::json j;
    j["shell"] = shell_path;
    j["texture"] = texture;
    j["output"] = out_path;
    j["dims"] = {d[0], d[1], d[2]};
    j["voxels"] = voxels;
    j["inside"] = inside;
    j["time_s"] = seconds;
    std::cout << j.dump(2) << "\n";
  } else {
    char line[300];
    std::snprintf(line, sizeof line, "%s -> %s\n  grid          %d x %d x %d\n  voxels        %lld\n  inside        %lld\n  time          %.3f s\n",
                  texture.c_str(), out_path.c_str(), d[0], d[1], d[2], voxels, inside, seconds);
    std::cout << line;
  }
  return 0;
}

}  // namespace

SHELLMAP_COMMAND("volume", "sample a volume texture through the inverse shell map into a .vti", run_volume);

}  // namespace shellmap
