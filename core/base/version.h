#pragma once
// The library's version, "major.minor.patch".
// Spec: none (the library version).
namespace shellmaps {
const char* version();
}  // namespace shellmaps
