// Names of the barrier energies (core/offset/barrier/barrier_options.h).
#include "core/offset/barrier/barrier_options.h"

#include "core/base/enum_names.h"

namespace shellmaps {

namespace {

const EnumName<BarrierEnergy> kEnergyNames[] = {{BarrierEnergy::ArapInverse, "arap"},
                                                {BarrierEnergy::SymmetricDirichlet, "symmetric-dirichlet"},
                                                {BarrierEnergy::Conformal, "conformal"},
                                                {BarrierEnergy::Stretch, "stretch"}};

}  // namespace

const char* to_string(BarrierEnergy e) { return enum_name(kEnergyNames, e); }
bool parse_barrier_energy(const std::string& s, BarrierEnergy& e) { return parse_enum_name(kEnergyNames, s, e); }

}  // namespace shellmaps
