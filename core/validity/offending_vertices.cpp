#include "core/validity/offending_vertices.h"

namespace shellmaps {

std::vector<char> offending_vertices(const TriMesh& mesh, const ShellIntersections& found, int ring) {
  const int n = mesh.num_vertices();
  std::vector<char> mark(static_cast<size_t>(n), 0);
  for (size_t l = 1; l < found.offending_faces.size(); ++l)
    for (int f : found.offending_faces[l])
      for (int j = 0; j < 3; ++j) mark[mesh.F(f, j)] = 1;
  for (int r = 0; r < ring; ++r) grow_by_face_ring(mesh, mark);
  return mark;
}

void grow_by_face_ring(const TriMesh& mesh, std::vector<char>& mark) {
  std::vector<char> next = mark;
  for (int f = 0; f < mesh.num_faces(); ++f)
    if (mark[mesh.F(f, 0)] || mark[mesh.F(f, 1)] || mark[mesh.F(f, 2)])
      for (int j = 0; j < 3; ++j) next[mesh.F(f, j)] = 1;
  mark.swap(next);
}

}  // namespace shellmaps
