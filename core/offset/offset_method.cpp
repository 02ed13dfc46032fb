#include "core/offset/offset_method.h"

#include "core/base/enum_names.h"

namespace shellmaps {
namespace {

const EnumName<OffsetMethod> kNames[] = {{OffsetMethod::Poisson, "poisson"},
                                         {OffsetMethod::PoissonLsq, "poisson-lsq"},
                                         {OffsetMethod::Normal, "normal"},
                                         {OffsetMethod::DistanceGradient, "distance-gradient"},
                                         {OffsetMethod::Barrier, "barrier"}};

}  // namespace

const char* to_string(OffsetMethod m) { return enum_name(kNames, m); }
bool parse_offset_method(const std::string& s, OffsetMethod& m) { return parse_enum_name(kNames, s, m); }

}  // namespace shellmaps
