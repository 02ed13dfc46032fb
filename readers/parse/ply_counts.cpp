#include "readers/parse/ply_counts.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string_view>
#include <vector>

namespace shellmaps {

namespace {

// Size in bytes of a PLY scalar type, 0 when unknown.
int ply_type_size(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

}  // namespace

// VTK's PLY reader asserts (aborts) on a body shorter than its header says, so the
// whole body is walked here first: every element, scalar and list entry must be there.
Status check_ply_counts(const std::string& data) {
  const size_t end = data.find("end_header");
  if (data.compare(0, 3, "ply") != 0 || end == std::string::npos)
    return Status::Error(StatusCode::InvalidMesh, "not a PLY file (bad or missing header)");
  struct Prop {
    int size = 0, count_size = 0;  // count_size > 0: a list
    bool is_signed = true;         // of the (list's) items
    bool face_indices = false;     // face.vertex_indices: checked against the vertex count
  };
  struct Element {
    std::string name;
    unsigned long long count = 0;
    std::vector<Prop> props;
  };
  std::vector<Element> elements;
  std::string format;
  std::istringstream header(data.substr(0, end));
  std::string line;
  while (std::getline(header, line)) {
    std::istringstream words(line);
    std::string kw;
    if (!(words >> kw)) continue;
    if (kw == "format") {
      words >> format;
    } else if (kw == "element") {
      Element e;
      long long count = -1;
      words >> e.name >> count;
      if (count < 0 || static_cast<unsigned long long>(count) > data.size())
        return Status::Error(StatusCode::InvalidMesh,
                          "PLY header says " + std::to_string(count) + " " + e.name + " elements, more than the " +
                              std::to_string(data.size()) + "-byte file holds");
      e.count = static_cast<unsigned long long>(count);
      elements.push_back(e);
    } else if (kw == "property") {
      if (elements.empty()) return Status::Error(StatusCode::InvalidMesh, "PLY property before any element");
      std::string t;
      words >> t;
      Prop pr;
      if (t == "list") {
        std::string ct, it;
        words >> ct >> it;
        pr.count_size = ply_type_size(ct);
        pr.size = ply_type_size(it);
        pr.is_signed = it[0] != 'u';
        std::string name;
        words >> name;
        pr.face_indices = elements.back().name == "face" && (name == "vertex_indices" || name == "vertex_index");
        if (!pr.count_size || !pr.size)
          return Status::Error(StatusCode::InvalidMesh, "PLY list property of unknown type '" + ct + " " + it + "'");
      } else {
        pr.size = ply_type_size(t);
        if (!pr.size) return Status::Error(StatusCode::InvalidMesh, "PLY property of unknown type '" + t + "'");
      }
      elements.back().props.push_back(pr);
    }
  }
  size_t pos = data.find('\n', end);
  pos = pos == std::string::npos ? data.size() : pos + 1;
  const std::string short_body = "the PLY body is shorter than its header says (truncated file?)";
  unsigned long long vertices = 0, faces = 0;
  for (const Element& e : elements) {
    if (e.name == "vertex") vertices = e.count;
    if (e.name == "face") faces = e.count;
  }
  const std::string counts =
      " (the header says " + std::to_string(vertices) + " vertices and " + std::to_string(faces) + " faces)";
  auto bad_index = [&](unsigned long long face, long long index) {
    return (Status::Error(StatusCode::InvalidMesh, "face " + std::to_string(face) + ": index " +
                                                                       std::to_string(index) + " out of range" + counts)
                                .at_face(static_cast<int>(std::min<unsigned long long>(face, 1u << 30))));
  };
  if (format == "ascii") {
    // Tokens, in order; every element on its own line is not required.
    auto next_token = [&](std::string_view& tok) {
      while (pos < data.size() && std::isspace(static_cast<unsigned char>(data[pos]))) ++pos;
      if (pos >= data.size()) return false;
      const size_t b = pos;
      while (pos < data.size() && !std::isspace(static_cast<unsigned char>(data[pos]))) ++pos;
      tok = std::string_view(data).substr(b, pos - b);
      return true;
    };
    std::string_view tok;
    for (const Element& e : elements)
      for (unsigned long long i = 0; i < e.count; ++i)
        for (const Prop& pr : e.props) {
          if (!next_token(tok)) return Status::Error(StatusCode::InvalidMesh, short_body);
          if (pr.count_size) {
            const std::string t(tok);
            char* stop = nullptr;
            const long long n = std::strtoll(t.c_str(), &stop, 10);
            if (stop == t.c_str() || n < 0 || static_cast<unsigned long long>(n) > data.size())
              return Status::Error(StatusCode::InvalidMesh, "PLY list with bad length '" + t + "' in " + e.name);
            for (long long k = 0; k < n; ++k) {
              if (!next_token(tok)) return Status::Error(StatusCode::InvalidMesh, short_body);
              if (pr.face_indices) {
                const std::string v(tok);
                const long long index = std::strtoll(v.c_str(), nullptr, 10);
                if (index < 0 || static_cast<unsigned long long>(index) >= vertices) return bad_index(i, index);
              }
            }
          }
        }
    if (next_token(tok))
      return Status::Error(StatusCode::InvalidMesh, "data after the last element" + counts + ": a wrong count?");
    return Status::Success();
  }
  const bool little = format == "binary_little_endian";
  if (!little && format != "binary_big_endian")
    return Status::Error(StatusCode::InvalidMesh, "unknown PLY format '" + format + "'");
  for (const Element& e : elements)
    for (unsigned long long i = 0; i < e.count; ++i)
      for (const Prop& pr : e.props) {
        if (!pr.count_size) {
          if (data.size() - pos < static_cast<size_t>(pr.size))
            return Status::Error(StatusCode::InvalidMesh, short_body);
          pos += static_cast<size_t>(pr.size);
          continue;
        }
        if (data.size() - pos < static_cast<size_t>(pr.count_size))
          return Status::Error(StatusCode::InvalidMesh, short_body);
        unsigned long long n = 0;
        for (int k = 0; k < pr.count_size; ++k) {
          const unsigned char byte = static_cast<unsigned char>(data[pos + static_cast<size_t>(little ? pr.count_size - 1 - k : k)]);
          n = (n << 8) | byte;
        }
        if (pr.count_size > 1 && (n >> (8 * pr.count_size - 1)) & 1)  // a negative signed count
          return Status::Error(StatusCode::InvalidMesh, "PLY list with a negative length in " + e.name);
        pos += static_cast<size_t>(pr.count_size);
        if (n > data.size() || (data.size() - pos) / static_cast<size_t>(pr.size) < n)
          return Status::Error(StatusCode::InvalidMesh, short_body);
        for (unsigned long long k = 0; k < n && pr.face_indices; ++k) {
          unsigned long long raw = 0;
          for (int b = 0; b < pr.size; ++b) {
            const size_t at = pos + static_cast<size_t>(k) * static_cast<size_t>(pr.size) +
                              static_cast<size_t>(little ? pr.size - 1 - b : b);
            raw = (raw << 8) | static_cast<unsigned char>(data[at]);
          }
          long long index = static_cast<long long>(raw);
          if (pr.is_signed && pr.size < 8 && (raw >> (8 * pr.size - 1)) & 1) index -= 1ll << (8 * pr.size);
          if (index < 0 || static_cast<unsigned long long>(index) >= vertices) return bad_index(i, index);
        }
        pos += static_cast<size_t>(n) * static_cast<size_t>(pr.size);
      }
  if (pos < data.size())
    return Status::Error(StatusCode::InvalidMesh,
                      std::to_string(data.size() - pos) + " bytes after the last element" + counts + ": a wrong count?");
  return Status::Success();
}

}  // namespace shellmaps
