#pragma once
// Errors as values: what went wrong, and where (face, vertex, edge), so that a
// filter can say it with vtkErrorMacro and the CLI in one line with exit code 2.
// Spec: none of its own; the errors name the objects of spec §1 (face, vertex, edge).
#include <array>
#include <string>

namespace shellmaps {

enum class StatusCode {
  Ok = 0,
  InvalidArgument,   // a parameter out of range (height <= 0, layers < 1, ...)
  InvalidMesh,       // the mesh breaks a precondition (non-manifold, degenerate, ...)
  NumericalFailure,  // a factorization or solve failed
  Aborted,           // the caller asked to stop
  Unsupported        // a valid request this build cannot serve
};

struct Status {
  StatusCode code = StatusCode::Ok;
  std::string message;            // one line, names the offending element
  int face = -1;                  // offending face, or -1
  int vertex = -1;                // offending vertex, or -1
  std::array<int, 2> edge{-1, -1};  // offending edge (vertex ids), or {-1, -1}

  bool ok() const { return code == StatusCode::Ok; }
  static Status Success() { return {}; }
  static Status Error(StatusCode c, std::string msg) {
    Status s;
    s.code = c;
    s.message = std::move(msg);
    return s;
  }
  Status& at_face(int f) { face = f; return *this; }
  Status& at_vertex(int v) { vertex = v; return *this; }
  Status& at_edge(int a, int b) { edge = {a, b}; return *this; }
};

}  // namespace shellmaps
