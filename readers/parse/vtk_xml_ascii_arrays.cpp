#include "readers/parse/vtk_xml_ascii_arrays.h"

#include "readers/parse/header_counts.h"

#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <string_view>

namespace shellmaps {
namespace {

// The value of attribute `name` in the tag text, or empty when it is absent.
std::string_view attribute(std::string_view tag, std::string_view name) {
  for (size_t p = tag.find(name); p != std::string_view::npos; p = tag.find(name, p + 1)) {
    const bool starts = p > 0 && std::isspace(static_cast<unsigned char>(tag[p - 1]));
    const size_t q = p + name.size();
    if (!starts || tag.substr(q, 2) != "=\"") continue;
    const size_t end = tag.find('"', q + 2);
    if (end == std::string_view::npos) return {};
    return tag.substr(q + 2, end - q - 2);
  }
  return {};
}

// A count attribute; absent or unreadable counts as 0 (check_vtk_xml_counts bounds them).
uint64_t count(std::string_view tag, std::string_view name) {
  const std::string value(attribute(tag, name));
  return value.empty() ? 0 : std::strtoull(value.c_str(), nullptr, 10);
}

// Would VTK's ASCII parse (an istream >> of the array's type) take the whole token?
bool is_value(std::string_view token, bool floating) {
  if (token.size() > 64) return false;
  const std::string t(token);
  char* end = nullptr;
  if (floating) {
    for (char c : t)
      if (!std::isdigit(static_cast<unsigned char>(c)) && c != '+' && c != '-' && c != '.' && c != 'e' && c != 'E')
        return false;  // no "nan" / "inf": the stream refuses them
    std::strtod(t.c_str(), &end);
  } else {
    std::strtoll(t.c_str(), &end, 10);
  }
  return end != t.c_str() && *end == '\0';
}

// The ASCII DataArrays of one <PointData> or <CellData> section, each against `tuples`.
Status check_section(std::string_view section, uint64_t tuples, const std::string& what, const char* unit,
                     size_t piece) {
  for (size_t p = section.find("<DataArray"); p != std::string_view::npos; p = section.find("<DataArray", p + 1)) {
    const size_t close = section.find('>', p);
    if (close == std::string_view::npos) return Status::Success();  // VTK's XML parser refuses it
    const std::string_view tag = section.substr(p, close - p);
    if (attribute(tag, "format") != "ascii") continue;
    const std::string_view type = attribute(tag, "type");
    if (type.empty() || type == "String" || type == "Bit") continue;
    const bool floating = type.substr(0, 5) == "Float";
    const std::string comps_text(attribute(tag, "NumberOfComponents"));
    const uint64_t comps = comps_text.empty() ? 1 : std::strtoull(comps_text.c_str(), nullptr, 10);
    const std::string name = "piece " + std::to_string(piece) + ": " + what + " array '" +
                             std::string(attribute(tag, "Name")) + "'";
    std::string_view body;
    if (tag.back() != '/') {
      const size_t end = section.find("</DataArray>", close);
      body = section.substr(close + 1, end == std::string_view::npos ? std::string_view::npos : end - close - 1);
    }
    uint64_t values = 0;
    const uint64_t needed = comps != 0 && tuples > UINT64_MAX / comps ? UINT64_MAX : tuples * comps;
    for (size_t i = 0; i < body.size() && values < needed;) {
      while (i < body.size() && std::isspace(static_cast<unsigned char>(body[i]))) ++i;
      size_t j = i;
      while (j < body.size() && !std::isspace(static_cast<unsigned char>(body[j]))) ++j;
      if (j == i) break;
      const std::string_view token = body.substr(i, j - i);
      if (!is_value(token, floating))
        return Status::Error(StatusCode::InvalidMesh,
                             name + ": value " + std::to_string(values) + " ('" + std::string(token.substr(0, 32)) +
                                 "') is not a number of type " + std::string(type));
      ++values;
      i = j;
    }
    if (values < needed)
      return Status::Error(StatusCode::InvalidMesh,
                           name + " holds " + std::to_string(values) + " values where " + std::to_string(tuples) +
                               " " + unit + " x " + std::to_string(comps) + " components need " + std::to_string(needed));
  }
  return Status::Success();
}

// The text between `<open` and `</close>` inside `piece`, or empty.
std::string_view section(std::string_view piece, std::string_view open, std::string_view close) {
  const size_t b = piece.find(open);
  if (b == std::string_view::npos) return {};
  const size_t e = piece.find(close, b);
  return piece.substr(b, e == std::string_view::npos ? std::string_view::npos : e - b);
}

}  // namespace

Status check_vtk_xml_ascii_arrays(const std::string& data) {
  std::string_view text(data);
  text = text.substr(0, text.find("<AppendedData"));  // raw appended bytes may hold anything
  size_t piece = 0;
  for (size_t p = text.find("<Piece"); p != std::string_view::npos; p = text.find("<Piece", p + 1), ++piece) {
    const size_t close = text.find('>', p);
    if (close == std::string_view::npos) break;
    const std::string_view tag = text.substr(p, close - p);
    const size_t end = text.find("</Piece>", close);
    const std::string_view body = text.substr(close, end == std::string_view::npos ? std::string_view::npos : end - close);
    uint64_t points = count(tag, "NumberOfPoints");
    uint64_t cells = count(tag, "NumberOfCells") + count(tag, "NumberOfVerts") + count(tag, "NumberOfLines") +
                     count(tag, "NumberOfStrips") + count(tag, "NumberOfPolys");
    if (!attribute(tag, "Extent").empty()) vtk_xml_extent_counts(attribute(tag, "Extent"), points, cells);
    Status s = check_section(section(body, "<PointData", "</PointData>"), points, "point data", "points", piece);
    if (!s.ok()) return s;
    s = check_section(section(body, "<CellData", "</CellData>"), cells, "cell data", "cells", piece);
    if (!s.ok()) return s;
  }
  return Status::Success();
}

}  // namespace shellmaps
