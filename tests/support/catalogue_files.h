#pragma once
// Files the bad-input catalogue makes: edits of good files, a one-tet shell (optionally
// with a NaN point or texture corner, which VTK's ASCII parser cannot hold, hence inline
// base64), a Möbius strip.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace shellmaps::test::catalogue {

// `s` with the first `from` replaced by `to`; a test failure when `from` is absent.
inline std::string replace_once(std::string s, const std::string& from, const std::string& to) {
  const size_t p = s.find(from);
  if (p == std::string::npos) {
    ADD_FAILURE() << "catalogue: '" << from << "' not found in the good file";
    return s;
  }
  return s.replace(p, from.size(), to);
}

// VTK XML inline binary: base64 of a UInt32 byte count followed by the bytes.
inline std::string vtk_base64(const void* data, uint32_t bytes) {
  std::string raw(4 + bytes, '\0');
  std::memcpy(&raw[0], &bytes, 4);
  std::memcpy(&raw[4], data, bytes);
  static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < raw.size(); i += 3) {
    uint32_t v = static_cast<unsigned char>(raw[i]) << 16;
    if (i + 1 < raw.size()) v |= static_cast<unsigned char>(raw[i + 1]) << 8;
    if (i + 2 < raw.size()) v |= static_cast<unsigned char>(raw[i + 2]);
    out += abc[(v >> 18) & 63];
    out += abc[(v >> 12) & 63];
    out += i + 1 < raw.size() ? abc[(v >> 6) & 63] : '=';
    out += i + 2 < raw.size() ? abc[v & 63] : '=';
  }
  return out;
}

// A shell of one unit tet whose texture corners are its points; point 2 or texture
// corner component 5 NaN on request.
inline std::string one_tet_vtu(bool nan_point, bool nan_corner) {
  std::vector<double> X = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::vector<double> C = X;
  if (nan_point) X[7] = std::numeric_limits<double>::quiet_NaN();
  if (nan_corner) C[5] = std::numeric_limits<double>::quiet_NaN();
  const int64_t conn[4] = {0, 1, 2, 3}, offsets[1] = {4};
  const uint8_t types[1] = {10};
  auto array = [](const char* type, const char* name, int comps, const std::string& b64) {
    return std::string("<DataArray type=\"") + type + "\"" + (name ? std::string(" Name=\"") + name + "\"" : "") +
           " NumberOfComponents=\"" + std::to_string(comps) + "\" format=\"binary\">" + b64 + "</DataArray>\n";
  };
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt32\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"4\" NumberOfCells=\"1\">\n<Points>\n" +
         array("Float64", nullptr, 3, vtk_base64(X.data(), 96)) + "</Points>\n<Cells>\n" +
         array("Int64", "connectivity", 1, vtk_base64(conn, 32)) + array("Int64", "offsets", 1, vtk_base64(offsets, 8)) +
         array("UInt8", "types", 1, vtk_base64(types, 1)) + "</Cells>\n<CellData>\n" +
         array("Float64", "TextureCorners", 12, vtk_base64(C.data(), 96)) +
         "</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

// A Möbius strip of 8 quads (16 triangles): a manifold that is not orientable.
inline std::string mobius_obj() {
  const int n = 8;
  std::string s;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n, phi = t / 2;
    for (int side : {1, -1}) {
      const double r = 2 + 0.5 * side * std::cos(phi);
      s += "v " + std::to_string(r * std::cos(t)) + " " + std::to_string(r * std::sin(t)) + " " +
           std::to_string(0.5 * side * std::sin(phi)) + "\n";
    }
  }
  auto top = [](int i) { return 2 * i + 1; };
  auto bottom = [](int i) { return 2 * i + 2; };
  for (int i = 0; i + 1 < n; ++i) {
    s += "f " + std::to_string(top(i)) + " " + std::to_string(bottom(i)) + " " + std::to_string(bottom(i + 1)) + "\n";
    s += "f " + std::to_string(top(i)) + " " + std::to_string(bottom(i + 1)) + " " + std::to_string(top(i + 1)) + "\n";
  }
  // The twist: the last segment joins top to bottom.
  s += "f " + std::to_string(top(n - 1)) + " " + std::to_string(bottom(n - 1)) + " " + std::to_string(top(0)) + "\n";
  s += "f " + std::to_string(top(n - 1)) + " " + std::to_string(top(0)) + " " + std::to_string(bottom(0)) + "\n";
  return s;
}

}  // namespace shellmaps::test::catalogue
