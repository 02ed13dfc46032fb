#pragma once
// The base face of a shell tet (spec §2): its prism_id when the shell has one per tet, else
// the layer-major rule of the split, tet 3 (l F + f) + j -> f = (t / 3) mod F.
#include "core/shell/shell.h"

namespace shellmaps {

inline int face_of_tet(const Shell& s, int t) {
  return s.prism_id.size() == s.T.rows() ? s.prism_id[t] : (t / 3) % s.base_faces;
}

}  // namespace shellmaps
