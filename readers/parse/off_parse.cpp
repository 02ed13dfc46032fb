#include "readers/parse/off_parse.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include "core/geometry/polygon_triangulation.h"
#include "readers/parse/text_cursor.h"

namespace shellmaps {

using namespace parse_detail;

namespace {

Status fail(int line, const std::string& what) {
  return Status::Error(StatusCode::InvalidMesh, at_line(line) + what);
}

// Reads the next non-empty line; false at the end of the buffer.
bool next_content(LineReader& in, std::string_view& line) {
  while (in.next(line)) {
    Tokens t(line);
    if (!t.empty_rest()) return true;
  }
  return false;
}

}  // namespace

Status parse_off(std::string_view text, TriMesh& mesh, std::vector<std::string>* warnings,
                 InputNumbering* numbering) {
  return parse_off(text, mesh, warnings, numbering, false);
}

Status parse_off(std::string_view text, TriMesh& mesh, std::vector<std::string>* warnings,
                 InputNumbering* numbering, bool keep_repeated_corners) {
  mesh = TriMesh();
  if (numbering) *numbering = InputNumbering();
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // a UTF-8 byte-order mark
  const size_t nul = text.find('\0');
  if (nul != std::string_view::npos) {
    int line = 1;
    for (size_t i = 0; i < nul; ++i) line += text[i] == '\n';
    return fail(line, "binary data (a NUL byte) in an OFF text file");
  }
  LineReader in(text);
  std::string_view line, tok;
  if (!next_content(in, line)) return Status::Error(StatusCode::InvalidMesh, "empty file: no OFF header");

  // Header keyword: [ST][C][N][4][n]OFF, possibly followed by the counts.
  Tokens head(line);
  head.next(tok);
  const int header_line = in.number();
  if (tok.size() < 3 || tok.substr(tok.size() - 3) != "OFF")
    return fail(header_line, "expected an OFF header, found " + quote(tok));
  const std::string_view prefix = tok.substr(0, tok.size() - 3);
  for (char c : prefix) {
    if (c == '4' || c == 'n')
      return Status::Error(StatusCode::Unsupported,
                           at_line(header_line) + "only 3-dimensional OFF is supported, found " + quote(tok));
    if (c != 'S' && c != 'T' && c != 'C' && c != 'N')
      return fail(header_line, "unknown OFF header " + quote(tok));
  }
  std::string_view count_toks[3];
  int ncount = 0;
  int count_line = header_line;
  Tokens rest = head;
  while (ncount < 3 && rest.next(tok)) {
    if (tok == "BINARY")
      return Status::Error(StatusCode::Unsupported, at_line(header_line) + "binary OFF is not supported");
    count_toks[ncount++] = tok;
  }
  if (ncount == 0) {
    if (!next_content(in, line)) return fail(header_line, "file ends before the vertex and face counts");
    count_line = in.number();
    Tokens t(line);
    while (ncount < 3 && t.next(tok)) count_toks[ncount++] = tok;
  }
  if (ncount < 2) return fail(count_line, "expected the vertex and face counts");
  int64_t nv = 0, nf = 0;
  if (!to_int64(count_toks[0], nv) || nv < 0)
    return fail(count_line, "bad vertex count " + quote(count_toks[0]));
  if (!to_int64(count_toks[1], nf) || nf < 0)
    return fail(count_line, "bad face count " + quote(count_toks[1]));
  // Every vertex line needs at least 6 bytes ("0 0 0\n"), every face at least 8.
  const int64_t bytes = static_cast<int64_t>(text.size());
  if (nv > bytes / 6 || nv > std::numeric_limits<int>::max())
    return fail(count_line, "header says " + std::to_string(nv) + " vertices, more than a " +
                                std::to_string(bytes) + "-byte file can hold (truncated file?)");
  if (nf > bytes / 8)
    return fail(count_line, "header says " + std::to_string(nf) + " faces, more than a " +
                                std::to_string(bytes) + "-byte file can hold (truncated file?)");
  if (nf == 0) return fail(count_line, "the file has no faces");

  mesh.V.resize(nv, 3);
  for (int64_t i = 0; i < nv; ++i) {
    if (!next_content(in, line)) {
      mesh = TriMesh();
      return fail(in.number(), "file ends after " + std::to_string(i) + " of " + std::to_string(nv) +
                                   " vertices (truncated file?)");
    }
    Tokens t(line);
    for (int c = 0; c < 3; ++c) {
      double x = 0;
      if (!t.next(tok)) {
        mesh = TriMesh();
        return fail(in.number(), "vertex " + std::to_string(i) + " has fewer than 3 coordinates");
      }
      if (!to_double(tok, x)) {
        mesh = TriMesh();
        return fail(in.number(), "vertex " + std::to_string(i) + ": cannot read " + quote(tok) + " as a number");
      }
      if (!std::isfinite(x)) {
        mesh = TriMesh();
        return fail(in.number(), "vertex " + std::to_string(i) + " has a non-finite coordinate " + quote(tok))
            .at_vertex(static_cast<int>(i));
      }
      mesh.V(i, c) = x;
    }
  }

  std::vector<int> tris;
  std::vector<int> tri_polygon;  // 1 per triangle: its face in the file
  tris.reserve(static_cast<size_t>(3 * nf));
  std::vector<int> ids, corners;
  for (int64_t f = 0; f < nf; ++f) {
    if (!next_content(in, line)) {
      mesh = TriMesh();
      return fail(in.number(), "file ends after " + std::to_string(f) + " of " + std::to_string(nf) +
                                   " faces (truncated file?)");
    }
    const int ln = in.number();
    Tokens t(line);
    t.next(tok);
    int64_t n = 0;
    if (!to_int64(tok, n)) {
      mesh = TriMesh();
      return fail(ln, "face " + std::to_string(f) + ": cannot read " + quote(tok) + " as a corner count");
    }
    if (n < 3 || n > static_cast<int64_t>(line.size())) {
      mesh = TriMesh();
      return fail(ln, "face " + std::to_string(f) + " has " + std::to_string(n) +
                          (n < 3 ? " corners (at least 3 needed)" : " corners, more than the line holds"));
    }
    ids.assign(static_cast<size_t>(n), 0);
    for (int64_t c = 0; c < n; ++c) {
      int64_t id = 0;
      if (!t.next(tok)) {
        mesh = TriMesh();
        return fail(ln, "face " + std::to_string(f) + " lists " + std::to_string(c) + " of its " +
                            std::to_string(n) + " corners");
      }
      if (!to_int64(tok, id)) {
        mesh = TriMesh();
        return fail(ln, "face " + std::to_string(f) + ": cannot read " + quote(tok) + " as a vertex index");
      }
      if (id < 0 || id >= nv) {
        mesh = TriMesh();
        return fail(ln, "face index " + std::to_string(id) + " out of range (" + std::to_string(nv) + " vertices)")
            .at_face(static_cast<int>(tris.size() / 3));
      }
      ids[static_cast<size_t>(c)] = static_cast<int>(id);
    }
    const int rep = repeated_corner(ids.data(), static_cast<int>(n));
    if (rep >= 0 && !keep_repeated_corners) {
      mesh = TriMesh();
      return fail(ln, "face " + std::to_string(f) + " repeats vertex " + std::to_string(ids[static_cast<size_t>(rep)]))
          .at_face(static_cast<int>(tris.size() / 3))
          .at_vertex(ids[static_cast<size_t>(rep)]);
    }
    if (tris.size() / 3 + static_cast<size_t>(n - 2) > static_cast<size_t>(std::numeric_limits<int>::max())) {
      mesh = TriMesh();
      return fail(ln, "too many triangles");
    }
    corners.clear();
    const Status tri = rep >= 0 ? Status::Success()  // kept as written: a fan of (partly) collapsed triangles
                                : triangulate_polygon(mesh.V.data(), ids.data(), static_cast<int>(n), corners);
    if (rep >= 0)
      for (int c = 1; c + 1 < static_cast<int>(n); ++c) corners.insert(corners.end(), {0, c, c + 1});
    if (!tri.ok()) {
      mesh = TriMesh();
      return fail(ln, "face " + std::to_string(f) + ": " + tri.message).at_face(static_cast<int>(f));
    }
    for (int c : corners) tris.push_back(ids[static_cast<size_t>(c)]);
    tri_polygon.resize(tris.size() / 3, static_cast<int>(f));
  }
  // Lines past the declared faces are a wrong header count (the shell would get a hole),
  // unless the header announces edges.
  int64_t ne = 0;
  if (ncount < 3 || !to_int64(count_toks[2], ne)) ne = 0;
  if (ne == 0 && next_content(in, line)) {
    mesh = TriMesh();
    return fail(in.number(), "data after the " + std::to_string(nf) + " faces the header declares (a wrong face count?)");
  }
  mesh.F.resize(static_cast<Eigen::Index>(tris.size() / 3), 3);
  for (size_t k = 0; k < tris.size(); ++k) mesh.F(static_cast<Eigen::Index>(k / 3), static_cast<Eigen::Index>(k % 3)) = tris[k];
  if (numbering && static_cast<int64_t>(tris.size() / 3) != nf)
    numbering->face = Eigen::Map<const Eigen::VectorXi>(tri_polygon.data(), static_cast<Eigen::Index>(tri_polygon.size()));
  if (warnings && static_cast<int64_t>(tris.size() / 3) != nf)
    warnings->push_back(std::to_string(nf) + " polygons triangulated into " + std::to_string(tris.size() / 3) +
                        " triangles");
  return Status::Success();
}

}  // namespace shellmaps
