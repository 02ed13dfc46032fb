#pragma once
// The counts of a mesh repair (core/mesh/mesh_repair.h) as JSON, for `repair --json` and
// `generate --repair --json`.
#include <nlohmann/json.hpp>

#include "core/mesh/mesh_repair.h"

namespace shellmap {

inline nlohmann::json repair_json(const shellmaps::MeshRepairReport& r) {
  return {{"merged_vertices", r.merged_vertices},
          {"collapsed_faces", r.collapsed_faces},
          {"duplicate_faces", r.duplicate_faces},
          {"non_manifold_edges", r.non_manifold_edges},
          {"non_manifold_vertices", r.non_manifold_vertices},
          {"split_vertices", r.split_vertices},
          {"reoriented_faces", r.reoriented_faces},
          {"zero_area_faces", r.zero_area_faces},
          {"self_intersecting_faces", r.crossing.intersecting_faces},
          {"united_parts", r.crossing.united_parts},
          {"cut_faces", r.crossing.cut_faces},
          {"fill_faces", r.crossing.fill_faces},
          {"open_holes", r.crossing.open_holes},
          {"cut_rounds", r.crossing.rounds},
          {"unreferenced_vertices", r.unreferenced_vertices},
          {"dropped_uv", r.dropped_uv}};
}

}  // namespace shellmap
