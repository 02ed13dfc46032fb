#include "core/offset/offset_method.h"

namespace shellmaps {

const char* to_string(OffsetMethod m) {
  switch (m) {
    case OffsetMethod::Poisson: return "poisson";
    case OffsetMethod::PoissonLsq: return "poisson-lsq";
    case OffsetMethod::Normal: return "normal";
    case OffsetMethod::DistanceGradient: return "distance-gradient";
    case OffsetMethod::Barrier: return "barrier";
  }
  return "unknown";
}

bool parse_offset_method(const std::string& s, OffsetMethod& m) {
  for (OffsetMethod c : {OffsetMethod::Poisson, OffsetMethod::PoissonLsq, OffsetMethod::Normal,
                         OffsetMethod::DistanceGradient, OffsetMethod::Barrier})
    if (s == to_string(c)) {
      m = c;
      return true;
    }
  return false;
}

}  // namespace shellmaps
