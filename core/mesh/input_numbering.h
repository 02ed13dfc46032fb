#pragma once
// The numbering of the file a mesh came from, kept across the clean-ups that renumber it
// (unreferenced vertices dropped, polygons triangulated): for each vertex and face of the
// cleaned mesh, its id in the input. Messages and per-vertex arrays (BaseVertexId) name
// input ids, so a user can find the vertex in the file.
// Spec §1 (objects: vertex and face ids).
#include <string>

#include "core/base/eigen_types.h"
#include "core/base/status.h"

namespace shellmaps {

struct InputNumbering {
  Eigen::VectorXi vertex;  // cleaned vertex -> input vertex; empty: the same numbering
  Eigen::VectorXi face;    // cleaned face (triangle) -> input face (polygon); empty: the same

  bool identity() const { return vertex.size() == 0 && face.size() == 0; }
  // The input id of cleaned vertex / face `i` (`i` itself when out of the map's range).
  int input_vertex(int i) const { return i >= 0 && i < vertex.size() ? vertex[i] : i; }
  int input_face(int i) const { return i >= 0 && i < face.size() ? face[i] : i; }
};

// The input numbering after dropping vertices: `old_to_new` as remove_unreferenced_vertices
// returns it (-1: dropped), composed with `before` (the numbering of the mesh before).
InputNumbering after_dropping_vertices(const InputNumbering& before, const Eigen::VectorXi& old_to_new);

// `message` with every "vertex N", "vertices N", "face N", "faces N" and "edge (A, B)" naming
// cleaned ids rewritten to input ids ("tile ..." and "shell vertex (l, i)" stay: other meshes).
std::string in_input_numbering(const std::string& message, const InputNumbering& numbering);

// The same for a status: its message and its face, vertex and edge fields.
Status in_input_numbering(Status status, const InputNumbering& numbering);

}  // namespace shellmaps
