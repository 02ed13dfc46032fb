// shellmap atlas MESH -o OUT.obj [--max-stretch S] [--max-charts N] [--json]: a texture
// atlas for any mesh (spec §1 texture space, core/texture/texture_atlas.h): disk charts flattened by LSCM,
// split until their normalized 2D L2 stretch meets S, packed into [0, 1]^2 with a gutter;
// the mesh is written with per-corner UVs (seams kept), atomically.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cli_options.h"
#include "command.h"
#include "core/base/stopwatch.h"
#include "core/texture/seamless_atlas.h"
#include "core/texture/texture_atlas.h"
#include "output_files.h"
#include "readers/read_mesh.h"

namespace shellmap {

namespace {

int run_atlas(const Args& args) {
  const shellmaps::TextureAtlasOptions defaults;
  po::options_description opts("atlas options");
  opts.add_options()("output,o", po::value<std::string>(), "output mesh with per-corner UVs (.obj, or .vtp with CornerUV)")(
      "max-stretch", po::value<double>()->default_value(defaults.max_stretch),
      "split charts whose normalized 2D L2 stretch (Sander 2001) exceeds this (>= 1)")(
      "max-charts", po::value<int>()->default_value(defaults.max_charts), "stop splitting at this many charts (0: no limit)")(
      "max-normal-deviation", po::value<double>()->default_value(defaults.max_normal_deviation_deg),
      "degrees: initial charts grow while a face's normal is this close to the chart's mean normal")(
      "gutter", po::value<double>()->default_value(defaults.gutter), "gap between charts, fraction of the square's side")(
      "no-rotate", "do not rotate charts to their minimal bounding box")(
      "seamless", po::value<double>(),
      "TILE_SIZE: re-solve the UVs so every seam transition is a symmetry of the tiling by tiles of this side "
      "(quarter turns, whole tiles; map with the same --tile-size), after moving each chart rigidly; where the re-solve "
      "would flip UV triangles the rigid layout is kept with a warning; JSON seam_residual")(
      "cone-spacing", po::value<double>()->default_value(shellmaps::SeamlessOptions{}.cone_spacing),
      "with --seamless: tiles; the cones follow a cross field of the surface as it is or smoothed at this many tiles "
      "(and twice and half as many), the flip-free re-solve with the fewest cones kept")(
      "seamless-rigid", "with --seamless: rigid chart moves only (no re-solve; undistorted, seamless only on isometric seams)")(
      "json", "print one JSON object instead of text")("quiet,q", "no warnings on stderr");
  po::options_description hidden;
  hidden.add_options()("mesh", po::value<std::string>(), "input mesh");
  po::positional_options_description pos;
  pos.add("mesh", 1);
  ParsedOptions p = parse_options(
      args, "atlas",
      "MESH -o OUT.obj [--max-stretch S] [--max-charts N] [--seamless TILE_SIZE] [--json]\n\nA texture atlas for any manifold, oriented "
      "mesh: charts by region growing on normals cut into disks, each flattened by LSCM and split while its "
      "normalized 2D L2 stretch exceeds S, then scaled to one texel density and packed into [0,1]^2. Existing UVs "
      "are replaced.",
      opts, pos, hidden);
  if (p.help) return 0;
  if (!p.vm.count("mesh")) throw UsageError("no mesh file given");
  if (!p.vm.count("output")) throw UsageError("no output file given (-o OUT.obj)");
  const std::string path = p.vm["mesh"].as<std::string>();
  const std::string out = p.vm["output"].as<std::string>();
  shellmaps::TextureAtlasOptions o;
  o.max_stretch = p.vm["max-stretch"].as<double>();
  o.max_charts = p.vm["max-charts"].as<int>();
  o.max_normal_deviation_deg = p.vm["max-normal-deviation"].as<double>();
  o.gutter = p.vm["gutter"].as<double>();
  o.rotate_charts = p.vm.count("no-rotate") == 0;
  if (!(o.max_stretch >= 1.0)) throw UsageError("--max-stretch must be >= 1, got " + std::to_string(o.max_stretch));
  if (o.max_charts < 0) throw UsageError("--max-charts must be >= 0, got " + std::to_string(o.max_charts));
  if (!(o.max_normal_deviation_deg > 0 && o.max_normal_deviation_deg <= 180))
    throw UsageError("--max-normal-deviation must be in (0, 180] degrees");
  if (!(o.gutter >= 0 && o.gutter < 0.1)) throw UsageError("--gutter must be in [0, 0.1)");
  const double seamless = p.vm.count("seamless") ? p.vm["seamless"].as<double>() : 0.0;
  if (p.vm.count("seamless") && !(seamless > 0 && std::isfinite(seamless)))
    throw UsageError("--seamless needs a tile size > 0");
  const double cone_spacing = p.vm["cone-spacing"].as<double>();
  if (!(cone_spacing >= 0 && std::isfinite(cone_spacing))) throw UsageError("--cone-spacing must be >= 0");
  OutputFiles files({path});
  files.add(out, OutputKind::UVMesh);  // formats that keep per-corner UVs

  shellmaps::TriMesh mesh;
  std::vector<std::string> warnings;
  shellmaps::InputNumbering ids;  // messages name the file's vertices and faces
  shellmaps::Status st = shellmaps::read_mesh(path, mesh, &warnings, {}, &ids);
  if (!st.ok()) throw InputError(st.message);
  const shellmaps::TextureAtlas a = shellmaps::compute_texture_atlas(mesh, o);
  if (!a.status.ok()) throw InputError(path + ": " + shellmaps::in_input_numbering(a.status.message, ids));
  mesh.UV = a.uv;
  shellmaps::SeamlessAtlas sa;
  double seamless_seconds = 0;
  if (seamless > 0) {  // spec §10: seam transitions near symmetries of the tiling
    shellmaps::SeamlessOptions so;
    so.solve = p.vm.count("seamless-rigid") == 0;
    so.cone_spacing = cone_spacing;
    const auto t0 = shellmaps::SteadyClock::now();
    sa = shellmaps::seamless_atlas(mesh, seamless, so);
    seamless_seconds = shellmaps::seconds_since(t0);
    if (!sa.status.ok()) throw InputError(path + ": " + sa.status.message);
    mesh.UV = sa.uv;
    if (!sa.warning.empty() && !p.vm.count("quiet")) std::cerr << "warning: " << path << ": " << sa.warning << "\n";
  }
  files.write_mesh(out, mesh);
  files.commit();

  if (p.vm.count("json")) {
    nlohmann::json j;
    j["file"] = path;
    j["output"] = out;
    j["faces"] = mesh.num_faces();
    j["charts"] = a.charts;
    j["L2_stretch_2d"] = a.l2_stretch_2d;
    j["Linf_stretch_2d"] = a.linf_stretch_2d;
    j["max_chart_L2_stretch_2d"] = a.max_chart_l2;
    j["packing_efficiency"] = a.packing_efficiency;
    j["stretch_splits"] = a.stretch_splits;
    j["validity_splits"] = a.validity_splits;
    j["time_s"] = a.time_s;
    if (seamless > 0) {
      auto residual = [](const shellmaps::SeamResidual& r) {
        return nlohmann::json{{"max", r.max}, {"mean", r.mean}, {"seam_edges", r.seam_edges}};
      };
      const shellmaps::SeamlessSolve& rs = sa.solve;
      j["seamless"] = {{"tile_size", seamless},
                       {"scale", sa.scale},
                       {"solved", sa.solved},
                       {"turns", sa.field_turns ? "cross field" : "rigid layout"},
                       {"field_singularities", sa.field_singularities},
                       {"cut_vertices", sa.cut_vertices},
                       {"cone_attempts", sa.cone_attempts},
                       {"cones", rs.cones},
                       {"seam_curves", rs.seam_curves},
                       {"translations", rs.translations},
                       {"solves", rs.solves},
                       {"flipped_faces", rs.flipped_faces},
                       {"flipped_before_untangling", rs.flipped_before_untangling},
                       {"untangling_rounds", rs.untangling_rounds},
                       {"untangling_steps", rs.untangling_steps},
                       {"arap_rounds", rs.arap_rounds},
                       {"stiffening_rounds", rs.stiffening_rounds},
                       {"rounding_max", rs.rounding_max},
                       {"L2_stretch_2d_before", sa.l2_stretch_before},
                       {"L2_stretch_2d_after", sa.l2_stretch_after},
                       {"time_s", seamless_seconds}};  // the atlas's own time_s is before this
      if (!sa.warning.empty()) j["seamless"]["warning"] = sa.warning;
      j["seam_residual"] = residual(sa.after);  // in tile units (core/texture/seam_residual.h)
      j["seam_residual_before"] = residual(sa.before);
    }
    print_json(j);
  } else {
    char line[160];
    std::cout << path << " -> " << out << "\n";
    std::snprintf(line, sizeof line, "  charts              %d\n  L2 stretch 2D       %.6f\n  Linf stretch 2D     %.6f\n",
                  a.charts, a.l2_stretch_2d, a.linf_stretch_2d);
    std::cout << line;
    std::snprintf(line, sizeof line, "  packing efficiency  %.4f\n  time                %.3f s\n", a.packing_efficiency,
                  a.time_s);
    std::cout << line;
    if (seamless > 0) {
      std::snprintf(line, sizeof line, "  seam residual       max %.4f mean %.4f tiles (before: %.4f, %.4f)\n", sa.after.max,
                    sa.after.mean, sa.before.max, sa.before.mean);
      std::cout << line;
      std::snprintf(line, sizeof line, "  seamless            %s, %d cones, %d flipped, L2 stretch 2D %.4f -> %.4f, %.3f s\n",
                    sa.solved ? "re-solved" : "rigid", sa.solve.cones, sa.solve.flipped_faces, sa.l2_stretch_before,
                    sa.l2_stretch_after, seamless_seconds);
      std::cout << line;
    }
  }
  return 0;
}

}  // namespace

SHELLMAP_COMMAND("atlas", "texture atlas of any mesh: charts, LSCM, stretch-driven splits, packing (.obj with UVs)",
                 run_atlas);

}  // namespace shellmap
