#include "readers/parse/vtk_xml_arrays.h"

#include "readers/parse/header_counts.h"
#include "readers/parse/vtk_xml_binary.h"
#include "readers/parse/xml_attribute.h"

#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <initializer_list>
#include <set>
#include <string_view>
#include <vector>

namespace shellmaps {
namespace {

// A count attribute; absent or unreadable counts as 0 (check_vtk_xml_counts bounds them).
uint64_t count(std::string_view tag, std::string_view name) {
  const std::string value(xml_attribute(tag, name));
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
// Every array of the section, of every format, is decoded and counted: VTK crashes on a failed
// read of cell data and of field data. `tuples` 0 with `unit` "tuples" takes each array's own
// NumberOfTuples (field data).
Status check_section(std::string_view section, uint64_t section_tuples, const std::string& what, const char* unit,
                     const std::string& piece, const VtkXmlEncoding& encoding) {
  std::set<std::string_view> names;
  for (size_t p = section.find('<'); p != std::string_view::npos; p = section.find('<', p + 1)) {
    // <DataArray ...> or <Array ...> (field data's string arrays)
    const std::string_view element = section.substr(p + 1, 9) == "DataArray" ? "DataArray"
                                     : section.substr(p + 1, 5) == "Array"    ? "Array"
                                                                               : "";
    const size_t after = p + 1 + element.size();
    if (element.empty() || after >= section.size() ||
        (!std::isspace(static_cast<unsigned char>(section[after])) && section[after] != '>' && section[after] != '/'))
      continue;
    const size_t close = section.find('>', p);
    if (close == std::string_view::npos) return Status::Success();  // VTK's XML parser refuses it
    const std::string_view tag = section.substr(p, close - p);
    const bool ascii = xml_attribute(tag, "format") == "ascii";
    const uint64_t tuples = std::string_view(unit) == "tuples" ? count(tag, "NumberOfTuples") : section_tuples;
    const std::string_view array_name = xml_attribute(tag, "Name");
    // VTK makes one array per name, then reads the section's arrays by position: a second
    // array of a name reads into no array (SIGSEGV in ReadArrayForCells, found by the fuzzer).
    if (!array_name.empty() && !names.insert(array_name).second)
      return Status::Error(StatusCode::InvalidMesh, piece + what + " has two arrays named '" +
                                                        std::string(array_name.substr(0, 64)) + "'");
    std::string_view body;
    if (tag.back() != '/') {
      const size_t end = section.find(element == "Array" ? "</Array>" : "</DataArray>", close);
      body = section.substr(close + 1, end == std::string_view::npos ? std::string_view::npos : end - close - 1);
    }
    const std::string_view type = xml_attribute(tag, "type");
    const bool strings = type == "String";  // each value a string ended by a 0 byte
    // Not one value per cell (check_cell_offsets bounds the connectivity), or Bit: not counted,
    // but VTK reads their compressed headers as any other's, so those are checked.
    if (array_name == "connectivity" || array_name == "faces" || array_name == "faceoffsets" ||
        (vtk_xml_word_size(type) == 0 && !strings)) {
      if (ascii) continue;
      uint64_t bytes = 0;
      const Status s = decode_vtk_xml_binary(tag, body, encoding, bytes, [](const uint8_t*, size_t) { return false; });
      if (!s.ok())
        return Status::Error(StatusCode::InvalidMesh,
                             piece + what + " array '" + std::string(array_name.substr(0, 64)) + "': " + s.message);
      continue;
    }
    const bool floating = type.substr(0, 5) == "Float";
    const std::string comps_text(xml_attribute(tag, "NumberOfComponents"));
    const uint64_t comps = comps_text.empty() ? 1 : std::strtoull(comps_text.c_str(), nullptr, 10);
    const std::string name = piece + what + " array '" +
                             std::string(xml_attribute(tag, "Name")) + "'";
    uint64_t values = 0;
    const uint64_t needed = comps != 0 && tuples > UINT64_MAX / comps ? UINT64_MAX : tuples * comps;
    if (!ascii && strings) {
      uint64_t bytes = 0, stated = 0;
      const Status s = decode_vtk_xml_binary(tag, body, encoding, bytes, [&](const uint8_t* data, size_t n) {
        for (size_t i = 0; i < n; ++i) values += data[i] == 0;
        return true;  // every string: VTK writes each one it finds, past the array's end too
      }, &stated);
      if (!s.ok()) return Status::Error(StatusCode::InvalidMesh, name + ": " + s.message);
      // VTK reads a string array's stated bytes whole, and crashes where they are not there
      // (SIGSEGV in vtkXMLReader::ReadArrayValues).
      if (bytes < stated)
        return Status::Error(StatusCode::InvalidMesh, name + ": its header states " + std::to_string(stated) +
                                                          " bytes of strings, the data hold " + std::to_string(bytes));
    } else if (!ascii) {
      const uint64_t size = static_cast<uint64_t>(vtk_xml_word_size(type));
      uint64_t bytes = 0;
      const uint64_t want = needed > UINT64_MAX / size ? UINT64_MAX : needed * size;
      const Status s = decode_vtk_xml_binary(tag, body, encoding, bytes, [&](const uint8_t*, size_t) {
        return bytes < want;  // `bytes` counts what was decoded so far
      });
      if (!s.ok()) return Status::Error(StatusCode::InvalidMesh, name + ": " + s.message);
      values = bytes / size;
    }
    std::string_view token;
    for (size_t i = 0; ascii && (strings || values < needed) && next_vtk_xml_token(body, i, token);) {
      if (!is_value(token, floating))
        return Status::Error(StatusCode::InvalidMesh,
                             name + ": value " + std::to_string(values) + " ('" + std::string(token.substr(0, 32)) +
                                 "') is not a number of type " + std::string(type));
      values += !strings || token == "0";  // a string array's ASCII values are its bytes
    }
    if (strings && values != needed)
      return Status::Error(StatusCode::InvalidMesh, name + " holds " + std::to_string(values) + " strings where " +
                                                        std::to_string(needed) + " are stated");
    if (values < needed)
      return Status::Error(StatusCode::InvalidMesh,
                           name + " holds " + std::to_string(values) + " values where " + std::to_string(tuples) +
                               " " + unit + " x " + std::to_string(comps) + " components need " + std::to_string(needed));
  }
  return Status::Success();
}

// Every text between `<open` and `</close>` inside `piece`. A valid file has one of each; a
// malformed one may repeat a section or nest a piece inside one, and which of them VTK reads
// is VTK's business: all are checked.
std::vector<std::string_view> sections(std::string_view piece, std::string_view open, std::string_view close) {
  std::vector<std::string_view> all;
  for (size_t b = piece.find(open); b != std::string_view::npos; b = piece.find(open, b + 1)) {
    const size_t e = piece.find(close, b);
    all.push_back(piece.substr(b, e == std::string_view::npos ? std::string_view::npos : e - b));
  }
  return all;  // none: an absent section has no arrays to check
}

// Where the <Piece> opened at `open` ends: its matching </Piece>, nested pieces counted.
size_t piece_end(std::string_view text, size_t open) {
  int depth = 0;
  for (size_t at = open; at < text.size();) {
    const size_t next_open = text.find("<Piece", at), next_close = text.find("</Piece>", at);
    if (next_close == std::string_view::npos) return std::string_view::npos;
    if (next_open != std::string_view::npos && next_open < next_close) {
      const size_t after = next_open + 6;
      if (after < text.size() && (std::isspace(static_cast<unsigned char>(text[after])) || text[after] == '>')) ++depth;
      at = next_open + 1;
      continue;
    }
    if (--depth <= 0) return next_close;
    at = next_close + 1;
  }
  return std::string_view::npos;
}

bool one_of(std::string_view v, std::initializer_list<std::string_view> words) {
  for (std::string_view w : words)
    if (v == w) return true;
  return false;
}

// The word types (vtk_xml_word_size), String and Bit.
bool known_type(std::string_view type) { return vtk_xml_word_size(type) != 0 || type == "String" || type == "Bit"; }
constexpr const char* kTypeList = "Int8 to UInt64, Float32, Float64, String, Bit";

// VTK makes an array of every child of <FieldData>, <PointData>, <CellData> and <Points>, whatever
// its name, and does not check field data's (SIGSEGV in ReadXMLInformation on a child without a
// known type): every child needs one. Children of an array (<InformationKey>) are not arrays.
Status check_section_children(std::string_view text) {
  for (const char* kind : {"FieldData", "PointData", "CellData", "Points"}) {
    const std::string open = std::string("<") + kind, close = std::string("</") + kind + ">";
    for (size_t p = text.find(open); p != std::string_view::npos; p = text.find(open, p + 1)) {
      const size_t after = p + open.size();
      if (after >= text.size() || (!std::isspace(static_cast<unsigned char>(text[after])) && text[after] != '>'))
        continue;
      const size_t begin = text.find('>', p), end = text.find(close, p);
      if (begin == std::string_view::npos || end == std::string_view::npos || end < begin) continue;
      int depth = 0;
      for (size_t c = text.find('<', begin); c != std::string_view::npos && c < end; c = text.find('<', c + 1)) {
        if (c + 1 < end && text[c + 1] == '/') {
          --depth;
          continue;
        }
        if (c + 1 < end && (text[c + 1] == '!' || text[c + 1] == '?')) continue;
        const size_t gt = text.find('>', c);
        if (gt == std::string_view::npos || gt > end) break;  // VTK's XML parser refuses it
        const std::string_view tag = text.substr(c, gt - c);
        const bool empty_element = tag.back() == '/';
        if (depth == 0) {
          size_t n = 1;
          while (n < tag.size() && !std::isspace(static_cast<unsigned char>(tag[n])) && tag[n] != '/') ++n;
          const std::string_view element = tag.substr(1, n - 1);
          const std::string_view type = xml_attribute(tag, "type");
          if (element != "DataArray" && element != "Array" && !known_type(type))
            return Status::Error(StatusCode::InvalidMesh,
                                 std::string(kind) + " element '" + std::string(element.substr(0, 32)) +
                                     "': type '" + std::string(type.substr(0, 32)) + "' is not a VTK XML type (" +
                                     kTypeList + ")");
        }
        if (!empty_element) ++depth;
      }
    }
  }
  return Status::Success();
}

// The attributes VTK's reader acts on without checking: an unknown word type leaves it a null
// array (SIGSEGV in ReadXMLInformation), as would an unknown format, a component count that is
// not a positive integer, or an unknown header type or compressor.
Status check_attributes(std::string_view text) {
  const size_t root = text.find("<VTKFile");
  if (root != std::string_view::npos) {
    const std::string_view tag = text.substr(root, text.find('>', root) - root);
    const std::string_view header = xml_attribute(tag, "header_type"), order = xml_attribute(tag, "byte_order"),
                           compressor = xml_attribute(tag, "compressor");
    if (!header.empty() && !one_of(header, {"UInt32", "UInt64"}))
      return Status::Error(StatusCode::InvalidMesh, "header_type '" + std::string(header.substr(0, 32)) +
                                                        "' is neither UInt32 nor UInt64");
    if (!order.empty() && !one_of(order, {"LittleEndian", "BigEndian"}))
      return Status::Error(StatusCode::InvalidMesh, "byte_order '" + std::string(order.substr(0, 32)) +
                                                        "' is neither LittleEndian nor BigEndian");
    if (!compressor.empty() &&
        !one_of(compressor, {"vtkZLibDataCompressor", "vtkLZ4DataCompressor", "vtkLZMADataCompressor"}))
      return Status::Error(StatusCode::InvalidMesh,
                           "compressor '" + std::string(compressor.substr(0, 40)) + "' is not one VTK has");
  }
  if (Status s = check_section_children(text); !s.ok()) return s;
  for (const std::string_view open : {std::string_view("<DataArray"), std::string_view("<Array")}) {
    for (size_t p = text.find(open); p != std::string_view::npos; p = text.find(open, p + 1)) {
      const size_t after = p + open.size();
      if (after < text.size() && !std::isspace(static_cast<unsigned char>(text[after])) && text[after] != '>') continue;
      const size_t close = text.find('>', p);
      if (close == std::string_view::npos) break;  // VTK's XML parser refuses it
      const std::string_view tag = text.substr(p, close - p);
      const std::string name = "array '" + std::string(xml_attribute(tag, "Name").substr(0, 64)) + "'";
      const std::string_view type = xml_attribute(tag, "type");
      if (!known_type(type))
        return Status::Error(StatusCode::InvalidMesh,
                             name + ": type '" + std::string(type.substr(0, 32)) + "' is not a VTK XML type (" +
                                 kTypeList + ")");
      const std::string_view format = xml_attribute(tag, "format");
      if (!format.empty() && !one_of(format, {"ascii", "binary", "appended"}))
        return Status::Error(StatusCode::InvalidMesh, name + ": format '" + std::string(format.substr(0, 32)) +
                                                          "' is not ascii, binary or appended");
      const std::string_view comps = xml_attribute(tag, "NumberOfComponents");
      if (!comps.empty()) {
        const std::string c(comps);
        char* end = nullptr;
        const long long n = std::strtoll(c.c_str(), &end, 10);
        if (end == c.c_str() || *end != '\0' || n < 1)
          return Status::Error(StatusCode::InvalidMesh, name + ": NumberOfComponents '" + c.substr(0, 32) +
                                                            "' is not a positive integer");
      }
    }
  }
  return Status::Success();
}

// The start tag and inline text of the DataArray named `name` in `section`; false if none.
bool find_array(std::string_view section, std::string_view name, std::string_view& tag, std::string_view& body) {
  for (size_t p = section.find("<DataArray"); p != std::string_view::npos; p = section.find("<DataArray", p + 1)) {
    const size_t close = section.find('>', p);
    if (close == std::string_view::npos) return false;
    tag = section.substr(p, close - p);
    if (xml_attribute(tag, "Name") != name) continue;
    body = {};
    if (tag.back() != '/') {
      const size_t end = section.find("</DataArray>", close);
      body = section.substr(close + 1, end == std::string_view::npos ? std::string_view::npos : end - close - 1);
    }
    return true;
  }
  return false;
}

// The offsets of one cell section (<Cells>, <Polys>, ...): VTK 9.2 sizes the connectivity from
// the last offset and aborts when that allocation fails, so every offset must lie between the
// one before it and the number of connectivity values. The connectivity is decoded whole, not
// only counted from its header: a block that does not decompress is refused here, before VTK.
Status check_cell_offsets(std::string_view section, uint64_t cells, const VtkXmlEncoding& encoding, size_t piece,
                          const std::string& what) {
  std::string_view conn_tag, conn_body, off_tag, off_body;
  if (!find_array(section, "connectivity", conn_tag, conn_body) || !find_array(section, "offsets", off_tag, off_body))
    return Status::Success();  // VTK's reader says what is missing
  const std::string where = "piece " + std::to_string(piece) + ": " + what + " ";
  uint64_t values = 0;
  Status s = visit_vtk_xml_integers(conn_tag, conn_body, encoding, 0, values, [](uint64_t, int64_t) { return false; });
  if (!s.ok()) return Status::Error(StatusCode::InvalidMesh, where + "connectivity: " + s.message);
  uint64_t offsets = 0;
  int64_t previous = 0;
  std::string bad;
  s = visit_vtk_xml_integers(off_tag, off_body, encoding, cells, offsets, [&](uint64_t i, int64_t v) {
    if (v < previous || static_cast<uint64_t>(v) > values)
      bad = where + "offset " + std::to_string(i) + " is " + std::to_string(v) +
            (v < previous ? ", below the offset before it (" + std::to_string(previous) + ")"
                          : ", past the " + std::to_string(values) + " connectivity values");
    previous = v;
    return bad.empty();
  });
  if (!s.ok()) return Status::Error(StatusCode::InvalidMesh, where + "offsets: " + s.message);
  if (!bad.empty()) return Status::Error(StatusCode::InvalidMesh, bad);
  return Status::Success();
}

}  // namespace

Status check_vtk_xml_arrays(const std::string& data) {
  std::string_view text(data);
  text = text.substr(0, text.find("<AppendedData"));  // raw appended bytes may hold anything
  if (Status s = check_attributes(text); !s.ok()) return s;
  const VtkXmlEncoding encoding = vtk_xml_encoding(data);
  for (size_t f = text.find("<FieldData"); f != std::string_view::npos; f = text.find("<FieldData", f + 1)) {
    const size_t end = text.find("</FieldData>", f);
    const Status s = check_section(text.substr(f, end == std::string_view::npos ? std::string_view::npos : end - f), 0,
                                   "field data", "tuples", "", encoding);
    if (!s.ok()) return s;
  }
  size_t piece = 0;
  for (size_t p = text.find("<Piece"); p != std::string_view::npos; p = text.find("<Piece", p + 1), ++piece) {
    const size_t close = text.find('>', p);
    if (close == std::string_view::npos) break;
    const std::string_view tag = text.substr(p, close - p);
    const size_t end = piece_end(text, p);
    const std::string_view body = text.substr(close, end == std::string_view::npos ? std::string_view::npos : end - close);
    uint64_t points = count(tag, "NumberOfPoints");
    uint64_t cells = count(tag, "NumberOfCells") + count(tag, "NumberOfVerts") + count(tag, "NumberOfLines") +
                     count(tag, "NumberOfStrips") + count(tag, "NumberOfPolys");
    if (!xml_attribute(tag, "Extent").empty()) vtk_xml_extent_counts(xml_attribute(tag, "Extent"), points, cells);
    const std::string where = "piece " + std::to_string(piece) + ": ";
    for (const std::string_view sec : sections(body, "<PointData", "</PointData>"))
      if (Status s = check_section(sec, points, "point data", "points", where, encoding); !s.ok()) return s;
    for (const std::string_view sec : sections(body, "<Points", "</Points>"))
      if (Status s = check_section(sec, points, "points", "points", where, encoding); !s.ok()) return s;
    for (const std::string_view sec : sections(body, "<CellData", "</CellData>"))
      if (Status s = check_section(sec, cells, "cell data", "cells", where, encoding); !s.ok()) return s;
    for (const char* kind : {"Cells", "Verts", "Lines", "Strips", "Polys"}) {
      const std::string k = kind;
      const uint64_t n = count(tag, k == "Cells" ? "NumberOfCells" : "NumberOf" + k);
      for (const std::string_view cell_section : sections(body, "<" + k + ">", "</" + k + ">")) {
        Status s = check_section(cell_section, n, "<" + k + ">", "cells", where, encoding);
        if (s.ok()) s = check_cell_offsets(cell_section, n, encoding, piece, "<" + k + ">");
        if (!s.ok()) return s;
      }
    }
  }
  return Status::Success();
}

}  // namespace shellmaps
