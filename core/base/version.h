#pragma once
// The library's version, "major.minor.patch".
namespace shellmaps {
const char* version();
}  // namespace shellmaps
