#include "readers/parse/obj_parse.h"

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

// Resolves a 1-based or negative (relative) OBJ index against `count` entries to a
// 0-based index; -1 when it is 0 or out of range.
int64_t resolve(int64_t idx, int64_t count) {
  if (idx > 0) return idx <= count ? idx - 1 : -1;
  if (idx < 0) return -idx <= count ? count + idx : -1;
  return -1;
}

}  // namespace

Status parse_obj(std::string_view text, TriMesh& mesh, std::vector<std::string>* warnings,
                 InputNumbering* numbering) {
  return parse_obj(text, mesh, warnings, numbering, false);
}

Status parse_obj(std::string_view text, TriMesh& mesh, std::vector<std::string>* warnings,
                 InputNumbering* numbering, bool keep_repeated_corners) {
  mesh = TriMesh();
  if (numbering) *numbering = InputNumbering();
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // a UTF-8 byte-order mark
  std::vector<double> pos;     // 3 per v
  std::vector<double> tex;     // 2 per vt
  std::vector<int> tris;       // 3 per triangle
  std::vector<int> tri_tex;    // 3 per triangle: vt index or -1
  int faces_without_vt = 0, faces_with_vt = 0, first_without_vt_line = 0;
  int64_t polygons = 0;
  std::vector<int> ids, tids, corners;
  std::vector<int> tri_polygon;  // 1 per triangle: its face in the file

  LineReader in(text);
  std::string_view line, tok;
  while (in.next(line)) {
    const int ln = in.number();
    if (line.find('\0') != std::string_view::npos) {
      mesh = TriMesh();
      return fail(ln, "binary data (a NUL byte) in an OBJ text file");
    }
    Tokens t(line);
    if (!t.next(tok)) continue;
    if (tok == "v") {
      const int64_t vi = static_cast<int64_t>(pos.size() / 3);
      if (vi >= std::numeric_limits<int>::max()) return fail(ln, "too many vertices");
      for (int c = 0; c < 3; ++c) {
        double x = 0;
        if (!t.next(tok)) return fail(ln, "vertex " + std::to_string(vi) + " has fewer than 3 coordinates");
        if (!to_double(tok, x))
          return fail(ln, "vertex " + std::to_string(vi) + ": cannot read " + quote(tok) + " as a number");
        if (!std::isfinite(x))
          return fail(ln, "vertex " + std::to_string(vi) + " has a non-finite coordinate " + quote(tok))
              .at_vertex(static_cast<int>(vi));
        pos.push_back(x);
      }
    } else if (tok == "vt") {
      const int64_t ti = static_cast<int64_t>(tex.size() / 2);
      double uv[2] = {0.0, 0.0};
      for (int c = 0; c < 2; ++c) {
        if (!t.next(tok)) {
          if (c == 0) return fail(ln, "texture coordinate " + std::to_string(ti) + " has no value");
          break;  // "vt u": v defaults to 0
        }
        if (!to_double(tok, uv[c]))
          return fail(ln, "texture coordinate " + std::to_string(ti) + ": cannot read " + quote(tok) + " as a number");
        if (!std::isfinite(uv[c]))
          return fail(ln, "texture coordinate " + std::to_string(ti) + " is not finite " + quote(tok));
      }
      tex.push_back(uv[0]);
      tex.push_back(uv[1]);
    } else if (tok == "f") {
      const int64_t nv = static_cast<int64_t>(pos.size() / 3), nt = static_cast<int64_t>(tex.size() / 2);
      ids.clear();
      tids.clear();
      while (t.next(tok)) {
        // v, v/vt, v/vt/vn or v//vn
        const size_t s1 = tok.find('/');
        const std::string_view vs = tok.substr(0, s1);
        std::string_view ts;
        if (s1 != std::string_view::npos) {
          const size_t s2 = tok.find('/', s1 + 1);
          ts = tok.substr(s1 + 1, s2 == std::string_view::npos ? std::string_view::npos : s2 - s1 - 1);
        }
        int64_t v = 0;
        if (!to_int64(vs, v)) return fail(ln, "cannot read " + quote(tok) + " as a face corner");
        const int64_t rv = resolve(v, nv);
        if (rv < 0)
          return fail(ln, "face index " + std::to_string(v) + " out of range (" + std::to_string(nv) + " vertices)")
              .at_face(static_cast<int>(tris.size() / 3));
        ids.push_back(static_cast<int>(rv));
        if (ts.empty()) {
          tids.push_back(-1);
        } else {
          int64_t vt = 0;
          if (!to_int64(ts, vt)) return fail(ln, "cannot read " + quote(tok) + " as a face corner");
          const int64_t rt = resolve(vt, nt);
          if (rt < 0)
            return fail(ln, "texture index " + std::to_string(vt) + " out of range (" + std::to_string(nt) +
                                " texture coordinates)")
                .at_face(static_cast<int>(tris.size() / 3));
          tids.push_back(static_cast<int>(rt));
        }
      }
      const int n = static_cast<int>(ids.size());
      if (n < 3) return fail(ln, "face with " + std::to_string(n) + " corners (at least 3 needed)");
      const int rep = repeated_corner(ids.data(), n);
      if (rep >= 0 && !keep_repeated_corners)
        return fail(ln, "face " + std::to_string(polygons) + " repeats vertex " + std::to_string(ids[rep] + 1))
            .at_face(static_cast<int>(tris.size() / 3))
            .at_vertex(ids[rep]);
      int with = 0;
      for (int c = 0; c < n; ++c) with += tids[c] >= 0;
      if (with != 0 && with != n) return fail(ln, "face mixes corners with and without texture coordinates");
      if (with == 0) {
        if (faces_without_vt++ == 0) first_without_vt_line = ln;
      } else {
        ++faces_with_vt;
      }
      if (tris.size() / 3 + static_cast<size_t>(n - 2) > static_cast<size_t>(std::numeric_limits<int>::max()))
        return fail(ln, "too many triangles");
      corners.clear();
      if (rep >= 0) {  // kept as written: a fan of (partly) collapsed triangles
        for (int c = 1; c + 1 < n; ++c) corners.insert(corners.end(), {0, c, c + 1});
      } else {
        const Status tri = triangulate_polygon(pos.data(), ids.data(), n, corners);
        if (!tri.ok()) return fail(ln, "face " + std::to_string(polygons) + ": " + tri.message);
      }
      for (int c : corners) {
        tris.push_back(ids[static_cast<size_t>(c)]);
        tri_tex.push_back(tids[static_cast<size_t>(c)]);
      }
      tri_polygon.resize(tris.size() / 3, static_cast<int>(polygons));
      ++polygons;
    }
    // vn, vp, o, g, s, usemtl, mtllib, l, p, ...: ignored
  }
  if (tris.empty()) {
    if (pos.empty()) return Status::Error(StatusCode::InvalidMesh, "no vertices and no faces: not an OBJ mesh");
    return Status::Error(StatusCode::InvalidMesh, "the file has " + std::to_string(pos.size() / 3) +
                                                      " vertices but no faces");
  }

  const Eigen::Index nv = static_cast<Eigen::Index>(pos.size() / 3);
  const Eigen::Index nf = static_cast<Eigen::Index>(tris.size() / 3);
  mesh.V.resize(nv, 3);
  std::copy(pos.begin(), pos.end(), mesh.V.data());
  mesh.F.resize(nf, 3);
  std::copy(tris.begin(), tris.end(), mesh.F.data());
  if (faces_with_vt > 0 && faces_without_vt > 0) {
    if (warnings)
      warnings->push_back(std::to_string(faces_without_vt) + " of " + std::to_string(polygons) +
                          " faces have no texture coordinates (first on line " + std::to_string(first_without_vt_line) +
                          "): texture coordinates dropped");
  } else if (faces_with_vt > 0) {
    mesh.UV.resize(nf, 6);
    for (Eigen::Index k = 0; k < 3 * nf; ++k) {
      const int ti = tri_tex[static_cast<size_t>(k)];
      mesh.UV(k / 3, 2 * (k % 3)) = tex[2 * static_cast<size_t>(ti)];
      mesh.UV(k / 3, 2 * (k % 3) + 1) = tex[2 * static_cast<size_t>(ti) + 1];
    }
  }
  if (numbering && nf != polygons) numbering->face = Eigen::Map<const Eigen::VectorXi>(tri_polygon.data(), nf);
  if (warnings && nf != polygons)
    warnings->push_back(std::to_string(polygons) + " polygons triangulated into " + std::to_string(nf) + " triangles");
  return Status::Success();
}

}  // namespace shellmaps
