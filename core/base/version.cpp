#include "core/base/version.h"

#ifndef SHELLMAPS_VERSION
#define SHELLMAPS_VERSION "unknown"
#endif

namespace shellmaps {
const char* version() { return SHELLMAPS_VERSION; }
}  // namespace shellmaps
