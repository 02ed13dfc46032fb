#include "core/mesh/mesh_check_messages.h"

#include <algorithm>

namespace shellmaps {

namespace {

std::string edge_name(long long a, long long b) {
  return "edge (" + std::to_string(std::min(a, b)) + ", " + std::to_string(std::max(a, b)) + ")";
}

Status invalid(const std::string& message) { return Status::Error(StatusCode::InvalidMesh, message); }

}  // namespace

Status non_finite_vertex_error(long long v) {
  return invalid("vertex " + std::to_string(v) + " has a non-finite coordinate (NaN or Inf)").at_vertex(static_cast<int>(v));
}

Status repeated_vertex_error(long long f, long long a, long long b, long long c) {
  return invalid("face " + std::to_string(f) + " (" + std::to_string(a) + ", " + std::to_string(b) + ", " +
                 std::to_string(c) + ") repeats a vertex")
      .at_face(static_cast<int>(f));
}

Status zero_area_error(long long f) {
  return invalid("face " + std::to_string(f) + " has zero area (degenerate)").at_face(static_cast<int>(f));
}

Status duplicate_face_error(long long f, long long first) {
  return invalid("face " + std::to_string(f) + " duplicates face " + std::to_string(first) + " (same vertices)")
      .at_face(static_cast<int>(f));
}

Status non_manifold_edge_error(long long a, long long b, long long faces) {
  return invalid(edge_name(a, b) + " is shared by " + std::to_string(faces) + " faces (non-manifold)")
      .at_edge(static_cast<int>(a), static_cast<int>(b));
}

Status non_manifold_vertex_error(long long v) {
  return invalid("vertex " + std::to_string(v) + " joins more than one fan of faces (non-manifold vertex)")
      .at_vertex(static_cast<int>(v));
}

Status inconsistent_edge_error(long long a, long long b, const std::string& faces, bool orientable) {
  return invalid(edge_name(a, b) + " is used in the same direction by faces " + faces +
                 (orientable ? " (inconsistent orientation)" : " (inconsistent orientation; the mesh is not orientable)"))
      .at_edge(static_cast<int>(a), static_cast<int>(b));
}

Status not_orientable_error(long long lo, long long hi, long long face, long long other) {
  return invalid("the mesh is not orientable (a Moebius-like band): no choice of face windings agrees along edge (" +
                 std::to_string(lo) + ", " + std::to_string(hi) + ") between faces " + std::to_string(face) + " and " +
                 std::to_string(other))
      .at_edge(static_cast<int>(lo), static_cast<int>(hi))
      .at_face(static_cast<int>(face));
}

}  // namespace shellmaps
