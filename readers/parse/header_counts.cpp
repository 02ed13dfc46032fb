#include "readers/parse/header_counts.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string_view>

#include "readers/parse/xml_attribute.h"

namespace shellmaps {

Status check_stl_counts(const std::string& data) {
  const size_t size = data.size();
  bool text = true;
  for (size_t i = 0; i < size && i < 512; ++i) {
    const unsigned char c = static_cast<unsigned char>(data[i]);
    if (c == 0 || c > 127) text = false;
  }
  if (size >= 84) {
    uint32_t n = 0;
    for (int k = 3; k >= 0; --k) n = (n << 8) | static_cast<unsigned char>(data[80 + static_cast<size_t>(k)]);
    if (84 + 50 * static_cast<uint64_t>(n) <= size) return Status::Success();  // a consistent binary STL
    if (!text)
      return Status::Error(StatusCode::InvalidMesh,
                        "binary STL header says " + std::to_string(n) + " triangles, more than the " +
                            std::to_string(size) + "-byte file holds (truncated or not an STL file)");
  }
  if (!text) return Status::Error(StatusCode::InvalidMesh, "not an STL file (binary data, too short for a header)");
  if (data.find("solid") == std::string::npos)
    return Status::Error(StatusCode::InvalidMesh, "not an STL file (no 'solid' keyword)");
  if (data.find("vertex") == std::string::npos)
    return Status::Error(StatusCode::InvalidMesh, "an ASCII STL file without any facet ('vertex' lines)");
  return Status::Success();
}

Status check_legacy_vtk_counts(const std::string& data) {
  if (data.compare(0, 22, "# vtk DataFile Version") != 0)
    return Status::Error(StatusCode::InvalidMesh, "not a legacy VTK file (no '# vtk DataFile Version' line)");
  size_t pos = 0;
  while (pos < data.size()) {
    size_t eol = data.find('\n', pos);
    if (eol == std::string::npos) eol = data.size();
    std::istringstream words(data.substr(pos, std::min<size_t>(eol - pos, 200)));
    std::string kw;
    if (words >> kw &&
        (kw == "POINTS" || kw == "POLYGONS" || kw == "CELLS" || kw == "TRIANGLE_STRIPS" || kw == "VERTICES" ||
         kw == "LINES" || kw == "CELL_TYPES" || kw == "POINT_DATA" || kw == "CELL_DATA")) {
      long long count = -1;
      words >> count;
      if (count < 0 || static_cast<unsigned long long>(count) > data.size())
        return Status::Error(StatusCode::InvalidMesh,
                          kw + " " + std::to_string(count) + " is more than the " + std::to_string(data.size()) +
                              "-byte file holds");
    }
    pos = eol + 1;
  }
  return Status::Success();
}

// Points and cells of a structured piece (image, rectilinear, structured grid) from its
// Extent "x0 x1 y0 y1 z0 z1"; a flat axis (x0 == x1) has one layer of cells. A malformed or
// inverted extent gives 0 (VTK's reader refuses it); sizes saturate at UINT64_MAX.
void vtk_xml_extent_counts(std::string_view extent, uint64_t& points, uint64_t& cells) {
  const std::string text(extent);
  const char* c = text.c_str();
  points = cells = 1;
  constexpr long long limit = 1ll << 40;  // beyond any file: counts as saturated
  for (int axis = 0; axis < 3; ++axis) {
    char* e1 = nullptr;
    char* e2 = nullptr;
    const long long lo = std::strtoll(c, &e1, 10);
    const long long hi = std::strtoll(e1, &e2, 10);
    if (e1 == c || e2 == e1 || hi < lo) {
      points = cells = 0;
      return;
    }
    if (lo < -limit || hi > limit) {
      points = cells = UINT64_MAX;
      return;
    }
    const uint64_t n = static_cast<uint64_t>(hi - lo);
    points = points > UINT64_MAX / (n + 1) ? UINT64_MAX : points * (n + 1);
    cells = n == 0 ? cells : (cells > UINT64_MAX / n ? UINT64_MAX : cells * n);
    c = e2;
  }
}

// VTK XML: the Number* attributes of pieces and arrays, and the extents of structured pieces, read
// from every start tag before the appended data (whose raw bytes are no markup) as XML reads them:
// with any spacing around '=' and either quote. Compressed data may be far smaller than what it
// holds (zlib stays under ~1:1032, and every item is at least 1 byte), hence the generous factor.
Status check_vtk_xml_counts(const std::string& data) {
  const unsigned long long cap = 2048ull * data.size() + 4096;
  std::string_view text(data);
  text = text.substr(0, text.find("<AppendedData"));
  for (size_t p = text.find('<'); p != std::string_view::npos; p = text.find('<', p + 1)) {
    const size_t close = text.find('>', p);
    if (close == std::string_view::npos) break;  // VTK's XML parser refuses it
    const std::string_view tag = text.substr(p, close - p);
    for (const char* key : {"NumberOfPoints", "NumberOfPolys", "NumberOfStrips", "NumberOfVerts", "NumberOfLines",
                            "NumberOfCells", "NumberOfTuples", "NumberOfComponents"}) {
      const std::string value(xml_attribute(tag, key));
      char* e = nullptr;
      const unsigned long long n = std::strtoull(value.c_str(), &e, 10);
      if (e != value.c_str() && n > cap)
        return Status::Error(StatusCode::InvalidMesh, std::string(key) + " " + std::to_string(n) +
                                                          " is more than the " + std::to_string(data.size()) +
                                                          "-byte file can hold");
    }
    // Structured pieces (.vti and the like) state their size as extents.
    for (const char* key : {"WholeExtent", "Extent"}) {
      const std::string_view extent = xml_attribute(tag, key);
      if (extent.empty()) continue;
      uint64_t points = 0, cells = 0;
      vtk_xml_extent_counts(extent, points, cells);
      if (points > cap)
        return Status::Error(StatusCode::InvalidMesh,
                             std::string(key) + " \"" + std::string(extent.substr(0, 80)) + "\" spans " +
                                 (points == UINT64_MAX ? std::string("more than 2^64") : std::to_string(points)) +
                                 " points, more than the " + std::to_string(data.size()) + "-byte file can hold");
    }
    p = close;
  }
  return Status::Success();
}

}  // namespace shellmaps
