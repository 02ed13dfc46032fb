#include "core/mesh/input_numbering.h"

#include <cctype>

namespace shellmaps {

InputNumbering after_dropping_vertices(const InputNumbering& before, const Eigen::VectorXi& old_to_new) {
  InputNumbering out = before;
  int kept = 0;
  for (Eigen::Index v = 0; v < old_to_new.size(); ++v) kept += old_to_new[v] >= 0 ? 1 : 0;
  if (kept == old_to_new.size()) return out;  // nothing dropped: the numbering stays
  out.vertex.resize(kept);
  for (Eigen::Index v = 0; v < old_to_new.size(); ++v)
    if (old_to_new[v] >= 0) out.vertex[old_to_new[v]] = before.input_vertex(static_cast<int>(v));
  return out;
}

namespace {

bool word_before(const std::string& s, size_t at, const char* word) {
  const std::string w(word);
  return at >= w.size() && s.compare(at - w.size(), w.size(), w) == 0 &&
         (at == w.size() || !std::isalnum(static_cast<unsigned char>(s[at - w.size() - 1])));
}

// Reads the decimal number at `p` (advancing it); false when there is none.
bool read_number(const std::string& s, size_t& p, long long& value) {
  const size_t start = p;
  value = 0;
  while (p < s.size() && std::isdigit(static_cast<unsigned char>(s[p])) && p - start < 12) value = value * 10 + (s[p++] - '0');
  return p > start && (p == s.size() || !std::isalnum(static_cast<unsigned char>(s[p])));
}

}  // namespace

std::string in_input_numbering(const std::string& message, const InputNumbering& numbering) {
  if (numbering.identity()) return message;
  std::string out;
  size_t p = 0;
  int list = 0;            // 1 vertex, 2 face: the kind of the list the last mapped id began
  size_t list_end = 0;     // where that id ended
  while (p < message.size()) {
    const char c = message[p];
    if (!std::isdigit(static_cast<unsigned char>(c)) || (p > 0 && std::isalnum(static_cast<unsigned char>(message[p - 1])))) {
      out += c;
      ++p;
      continue;
    }
    // A number: which element does the text just before it name?
    // "faces 1, 2 and 3": ids after the first of a list keep its kind.
    const std::string gap = message.substr(list_end, p - list_end);
    const bool listed = list != 0 && (gap == ", " || gap == " and " || gap == ", and " || gap == " or ");
    const bool vertex = word_before(message, p, "vertex ") || word_before(message, p, "vertices ") || (listed && list == 1);
    const bool face = word_before(message, p, "face ") || word_before(message, p, "faces ") || (listed && list == 2);
    const bool other_mesh = (vertex && (word_before(message, p, "tile vertex ") || word_before(message, p, "shell vertex "))) ||
                            (face && word_before(message, p, "tile face "));
    const bool edge_first = word_before(message, p, "edge (");
    size_t q = p;
    long long v = 0;
    if (!read_number(message, q, v)) {
      out.append(message, p, q - p);
      p = q;
      continue;
    }
    // "vertex 3, 5 faces ...": a count after a listed id is no id.
    bool count = false;
    for (const char* w : {" face", " vert", " tet", " edge", " point", " triangle", " layer"})
      count = count || message.compare(q, std::string(w).size(), w) == 0;
    if ((vertex || face) && !other_mesh && !(listed && count)) {
      const int id = static_cast<int>(v);
      out += std::to_string(vertex ? numbering.input_vertex(id) : numbering.input_face(id));
      list = vertex ? 1 : 2;
      list_end = p = q;
      continue;
    }
    if (edge_first && message.compare(q, 2, ", ") == 0) {  // edge (A, B): both vertices
      size_t r = q + 2;
      long long b = 0;
      if (read_number(message, r, b) && r < message.size() && message[r] == ')') {
        out += std::to_string(numbering.input_vertex(static_cast<int>(v))) + ", " +
               std::to_string(numbering.input_vertex(static_cast<int>(b)));
        p = r;
        continue;
      }
    }
    out.append(message, p, q - p);
    list = 0;
    p = q;
  }
  return out;
}

Status in_input_numbering(Status status, const InputNumbering& numbering) {
  if (status.ok() || numbering.identity()) return status;
  status.message = in_input_numbering(status.message, numbering);
  if (status.face >= 0) status.face = numbering.input_face(status.face);
  if (status.vertex >= 0) status.vertex = numbering.input_vertex(status.vertex);
  if (status.edge[0] >= 0) status.edge = {numbering.input_vertex(status.edge[0]), numbering.input_vertex(status.edge[1])};
  return status;
}

}  // namespace shellmaps
