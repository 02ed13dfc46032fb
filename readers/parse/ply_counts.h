#pragma once
// The sanity check of a PLY file run before VTK's PLY reader sees it: that reader asserts
// (aborts) on a body shorter than its header says, reads out of bounds on a face index
// past the vertex count, and drops data past the counts without a word. VTK-free, over
// the file's bytes in memory; fuzzed by fuzz/fuzz_ply_counts.cpp.
#include <string>

#include "core/base/status.h"

namespace shellmaps {

// PLY (ascii, binary little / big endian): parses the header's elements and properties,
// then walks the whole body. Fails on a bad header (no "ply" / "end_header", an unknown
// format or type, a count larger than the file), a short body, bytes or tokens after the
// last element, a negative list length, a face index outside the vertex count (naming the
// face). Every count is bounded by the file's size, so no input allocates from a count.
// Messages name no file: callers add it.
Status check_ply_counts(const std::string& data);

}  // namespace shellmaps
