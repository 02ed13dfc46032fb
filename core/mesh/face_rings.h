#pragma once
// Face-ring distances on a triangle mesh: faces sharing a vertex are one ring apart. A
// breadth-first search from one face, with per-search stamps so that nothing is cleared between
// searches (one object answers many nearby queries). Faces are given by their vertex ids; a
// negative id (a malformed face) joins nothing.
#include <array>
#include <vector>

namespace shellmaps {

class FaceRings {
 public:
  explicit FaceRings(std::vector<std::array<int, 3>> faces);
  // Whether face b lies within `rings` rings of face a (a == b: 0 rings); false for a face out
  // of range.
  bool within(int a, int b, int rings);

 private:
  std::vector<std::array<int, 3>> faces_;
  std::vector<unsigned> seen_;
  std::vector<int> start_, incident_;  // vertex -> incident faces (compressed rows)
  std::vector<int> frontier_, next_;
  unsigned stamp_ = 0;
};

}  // namespace shellmaps
