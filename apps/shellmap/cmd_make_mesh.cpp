// shellmap make-mesh NAME -o FILE [--subdivide N]: writes one of the project's own
// procedural meshes (core/mesh/procedural_meshes.h) or tile meshes in the unit box
// (core/mesh/tile_meshes.h), optionally Loop-subdivided.
#include <iostream>
#include <string>

#include "cli_options.h"
#include "command.h"
#include "core/mesh/loop_subdivision.h"
#include "core/mesh/procedural_meshes.h"
#include "core/mesh/tile_meshes.h"
#include "output_files.h"
#include "readers/read_mesh.h"

namespace shellmap {

namespace {

int run_make_mesh(const Args& args) {
  std::string names;
  for (const auto& n : shellmaps::named_meshes()) names += (names.empty() ? "" : ", ") + n;
  for (const auto& n : shellmaps::tile_meshes()) names += ", " + n;
  po::options_description opts("make-mesh options");
  opts.add_options()("output,o", po::value<std::string>(), "output file (.obj .off .vtp .ply)")(
      "subdivide", po::value<int>()->default_value(0), "rounds of Loop subdivision (0-6)");
  po::options_description hidden;
  hidden.add_options()("name", po::value<std::string>(), "mesh name");
  po::positional_options_description pos;
  pos.add("name", 1);
  ParsedOptions p = parse_options(args, "make-mesh", "NAME -o FILE [--subdivide N]\n\nWrites a built-in mesh. NAME: " + names + ".",
                                  opts, pos, hidden);
  if (p.help) return 0;
  if (!p.vm.count("name")) throw UsageError("no mesh name given (one of: " + names + ")");
  if (!p.vm.count("output")) throw UsageError("no output file given (-o FILE)");
  const std::string name = p.vm["name"].as<std::string>();
  const std::string out = p.vm["output"].as<std::string>();
  const int levels = p.vm["subdivide"].as<int>();
  if (levels < 0 || levels > 6) throw UsageError("--subdivide must be between 0 and 6, got " + std::to_string(levels));

  OutputFiles files({});
  files.add(out, OutputKind::Mesh);
  shellmaps::Status s;
  const bool tile = name.rfind("tile-", 0) == 0;  // geometric textures in the unit box
  shellmaps::TriMesh mesh = tile ? shellmaps::make_tile_mesh(name, &s) : shellmaps::make_named_mesh(name, &s);
  if (!s.ok()) throw UsageError(s.message);
  if (levels > 0) {
    mesh = shellmaps::loop_subdivide(mesh, levels, &s);
    if (!s.ok()) throw InputError("cannot subdivide '" + name + "': " + s.message);
  }
  files.write_mesh(out, mesh);
  files.commit();
  std::cerr << "wrote " << out << ": " << mesh.num_vertices() << " vertices, " << mesh.num_faces() << " faces\n";
  return 0;
}

}  // namespace

SHELLMAP_COMMAND("make-mesh", "write a built-in mesh (icosphere, torus, bumpy-sphere, blob, ..., tile-weave)", run_make_mesh);

}  // namespace shellmap
