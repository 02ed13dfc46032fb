#pragma once
// The offset methods of the shell (spec §3.4 and §4) and their names, written once for the
// library, the filters and the CLI.
#include <string>

namespace shellmaps {

enum class OffsetMethod {
  Poisson,           // spec §3.4 "energy": SPD system of kn unknowns, CHOLMOD
  PoissonLsq,        // spec §3.4 "paper-lsq": the literal least-squares system, SPQR
  Normal,            // spec §4, Cohen et al. 1996: angle-weighted vertex normals
  DistanceGradient,  // spec §4, Peng et al. 2004: flow along the distance gradient
  Barrier,           // inversion-free barrier descent from a valid start (core/offset/barrier/barrier_offset.h)
};

// "poisson", "poisson-lsq", "normal", "distance-gradient", "barrier".
const char* to_string(OffsetMethod m);
// False (m unchanged) when s names no method.
bool parse_offset_method(const std::string& s, OffsetMethod& m);

}  // namespace shellmaps
