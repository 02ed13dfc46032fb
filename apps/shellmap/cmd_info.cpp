// shellmap info MESH [--json]: the checks of core/mesh/mesh_checks.h on a mesh file, as
// text or as one JSON object (counts; the lists of offending elements are cut short).
#include <algorithm>
#include <nlohmann/json.hpp>

#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_options.h"
#include "command.h"
#include "core/mesh/mesh_checks.h"
#include "readers/read_mesh.h"

namespace shellmap {

namespace {

constexpr size_t kListed = 10;  // offending elements listed per check

template <typename T>
nlohmann::json first_few(const std::vector<T>& items) {
  nlohmann::json out = nlohmann::json::array();
  for (size_t i = 0; i < items.size() && i < kListed; ++i) out.push_back(items[i]);
  return out;
}

std::string edge_list(const std::vector<std::array<int, 2>>& edges) {
  std::ostringstream os;
  for (size_t i = 0; i < edges.size() && i < kListed; ++i)
    os << (i ? ", " : "") << "(" << edges[i][0] << ", " << edges[i][1] << ")";
  if (edges.size() > kListed) os << ", ...";
  return os.str();
}

std::string id_list(const std::vector<int>& ids) {
  std::ostringstream os;
  for (size_t i = 0; i < ids.size() && i < kListed; ++i) os << (i ? ", " : "") << ids[i];
  if (ids.size() > kListed) os << ", ...";
  return os.str();
}

// Triangle ids as the file's face ids (a split polygon listed once).
void to_input_faces(std::vector<int>& faces, const shellmaps::InputNumbering& ids) {
  for (int& f : faces) f = ids.input_face(f);
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
}

nlohmann::json to_json(const std::string& path, const shellmaps::MeshReport& r,
                       const std::vector<std::string>& warnings) {
  nlohmann::json j;
  j["file"] = path;
  j["vertices"] = r.vertices;
  j["referenced_vertices"] = r.referenced_vertices;
  j["unreferenced_vertices"] = r.unreferenced_vertices.size();
  j["faces"] = r.faces;
  j["edges"] = r.edges;
  j["boundary_edges"] = r.boundary_edges;
  j["boundary_loops"] = r.boundary_loops;
  j["closed"] = r.closed();
  j["components"] = r.components;
  j["euler_characteristic"] = r.euler_characteristic;
  j["component_genus"] = r.component_genus;
  j["genus"] = r.genus;
  j["manifold"] = r.manifold();
  j["non_manifold_edges"] = r.non_manifold_edges.size();
  j["non_manifold_vertices"] = r.non_manifold_vertices.size();
  j["oriented"] = r.oriented;
  j["orientable"] = r.orientable;
  j["inconsistent_edges"] = r.inconsistent_edges.size();
  j["degenerate_faces"] = r.degenerate_faces.size();
  j["duplicate_faces"] = r.duplicate_faces.size();
  j["out_of_range_faces"] = r.out_of_range_faces.size();
  j["signed_volume"] = r.signed_volume;
  j["has_uv"] = r.has_uv;
  j["uv_charts"] = r.uv_charts;
  j["mirrored_uv_faces"] = r.mirrored_uv_faces.size();
  j["degenerate_uv_faces"] = r.degenerate_uv_faces.size();
  nlohmann::json first;
  first["non_manifold_edges"] = first_few(r.non_manifold_edges);
  first["non_manifold_vertices"] = first_few(r.non_manifold_vertices);
  first["inconsistent_edges"] = first_few(r.inconsistent_edges);
  first["degenerate_faces"] = first_few(r.degenerate_faces);
  first["duplicate_faces"] = first_few(r.duplicate_faces);
  first["mirrored_uv_faces"] = first_few(r.mirrored_uv_faces);
  j["first"] = first;
  j["warnings"] = warnings;
  return j;
}

void print_text(std::ostream& os, const std::string& path, const shellmaps::MeshReport& r,
                const std::vector<std::string>& warnings) {
  os << path << "\n";
  os << "  vertices            " << r.vertices << " (" << r.referenced_vertices << " referenced)\n";
  os << "  faces               " << r.faces << "\n";
  os << "  edges               " << r.edges << "\n";
  os << "  components          " << r.components << "\n";
  os << "  boundary            ";
  if (r.closed()) os << "closed\n";
  else os << r.boundary_loops << " loop(s), " << r.boundary_edges << " edges\n";
  os << "  euler               " << id_list(r.euler_characteristic) << "\n";
  os << "  genus               ";
  if (r.genus < 0) os << (r.manifold() ? "undefined (not orientable)\n" : "undefined (not manifold)\n");
  else os << r.genus << "\n";
  os << "  manifold            " << (r.manifold() ? "yes" : "no") << "\n";
  if (!r.non_manifold_edges.empty())
    os << "    " << r.non_manifold_edges.size() << " non-manifold edges: " << edge_list(r.non_manifold_edges) << "\n";
  if (!r.non_manifold_vertices.empty())
    os << "    " << r.non_manifold_vertices.size() << " non-manifold vertices: " << id_list(r.non_manifold_vertices)
       << "\n";
  os << "  oriented            " << (r.oriented ? "yes" : "no") << (r.orientable ? "" : " (not orientable)") << "\n";
  if (!r.inconsistent_edges.empty())
    os << "    " << r.inconsistent_edges.size() << " inconsistent edges: " << edge_list(r.inconsistent_edges) << "\n";
  os << "  degenerate faces    " << r.degenerate_faces.size();
  if (!r.degenerate_faces.empty()) os << ": " << id_list(r.degenerate_faces);
  os << "\n  duplicate faces     " << r.duplicate_faces.size();
  if (!r.duplicate_faces.empty()) os << ": " << id_list(r.duplicate_faces);
  os << "\n";
  if (r.closed() && r.manifold()) os << "  signed volume       " << r.signed_volume << "\n";
  os << "  texture coordinates " << (r.has_uv ? "yes" : "no") << "\n";
  if (r.has_uv) {
    os << "    UV charts         " << r.uv_charts << "\n";
    os << "    mirrored faces    " << r.mirrored_uv_faces.size() << "\n";
    os << "    degenerate faces  " << r.degenerate_uv_faces.size() << "\n";
  }
  for (const auto& w : warnings) os << "  warning: " << w << "\n";
}

int run_info(const Args& args) {
  po::options_description opts("info options");
  opts.add_options()("json", "print one JSON object instead of text");
  po::options_description hidden;
  hidden.add_options()("mesh", po::value<std::string>(), "mesh file");
  po::positional_options_description pos;
  pos.add("mesh", 1);
  ParsedOptions p = parse_options(args, "info", "MESH [--json]\n\nChecks a mesh file (.off .obj .ply .stl .vtp .vtk): "
                                                "counts, boundary, genus, manifoldness, orientation, UV charts.",
                                  opts, pos, hidden);
  if (p.help) return 0;
  if (!p.vm.count("mesh")) throw UsageError("no mesh file given");
  const std::string path = p.vm["mesh"].as<std::string>();

  shellmaps::TriMesh mesh;
  std::vector<std::string> warnings;
  shellmaps::ReadMeshOptions read_opts;
  read_opts.drop_unreferenced_vertices = false;  // report the file as it is
  shellmaps::InputNumbering ids;  // faces listed by their number in the file
  const shellmaps::Status s = shellmaps::read_mesh(path, mesh, &warnings, read_opts, &ids);
  if (!s.ok()) throw InputError(s.message);
  shellmaps::MeshReport report = shellmaps::check_mesh(mesh);
  for (auto* faces : {&report.degenerate_faces, &report.duplicate_faces, &report.out_of_range_faces,
                      &report.mirrored_uv_faces, &report.degenerate_uv_faces})
    to_input_faces(*faces, ids);
  if (p.vm.count("json")) print_json(to_json(path, report, warnings));
  else print_text(std::cout, path, report, warnings);
  return 0;
}

}  // namespace

SHELLMAP_COMMAND("info", "check a mesh: counts, boundary, genus, manifold, orientation, UVs", run_info);

}  // namespace shellmap
