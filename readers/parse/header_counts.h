#pragma once
// Checks of a mesh file's counts against its bytes, run before VTK's readers see the
// file: counts a file cannot hold make them try giant allocations (and abort), face
// indices past the vertex count make them read out of bounds (SIGSEGV), and data past
// the counts would be dropped without a word. Every check allows at least one byte per
// counted item, so no valid file is refused. Messages name no file: callers add it.
// PLY, whose whole body is walked, has its own check: readers/parse/ply_counts.h.
#include <cstdint>
#include <string>
#include <string_view>

#include "core/base/status.h"

namespace shellmaps {

// ASCII or binary STL: a binary header's triangle count against the file size.
Status check_stl_counts(const std::string& data);

// Legacy VTK: POINTS, POLYGONS, CELLS, ... counts against the file size.
Status check_legacy_vtk_counts(const std::string& data);

// VTK XML (.vtp, .vtu, .vti): the Number* attributes and extents of pieces and arrays against the file
// size (zlib-compressed data may hold ~1000 times its size, hence a generous cap).
Status check_vtk_xml_counts(const std::string& data);

// Points and cells of a VTK XML structured piece from its Extent "x0 x1 y0 y1 z0 z1".
void vtk_xml_extent_counts(std::string_view extent, uint64_t& points, uint64_t& cells);

}  // namespace shellmaps
