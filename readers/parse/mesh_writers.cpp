#include "readers/parse/mesh_writers.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <utility>
#include <vector>

namespace shellmaps {

namespace {

void append_number(std::string& out, double x) {
  char buf[40];
  const int n = std::snprintf(buf, sizeof buf, "%.17g", x);
  out.append(buf, static_cast<size_t>(n));
}

void append_vertices(std::string& out, const TriMesh& mesh, const char* prefix) {
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) {
    out += prefix;
    for (int c = 0; c < 3; ++c) {
      if (c) out += ' ';
      append_number(out, mesh.V(i, c));
    }
    out += '\n';
  }
}

// Bit patterns of a (u, v) pair: exact equality, with +0 and -0 kept apart as written.
std::pair<uint64_t, uint64_t> bits(double u, double v) {
  uint64_t a, b;
  std::memcpy(&a, &u, sizeof a);
  std::memcpy(&b, &v, sizeof b);
  return {a, b};
}

}  // namespace

std::string write_obj(const TriMesh& mesh) {
  std::string out = "# written by shellmaps\n";
  out.reserve(static_cast<size_t>(60 * mesh.V.rows() + 40 * mesh.F.rows()));
  append_vertices(out, mesh, "v ");
  const bool uv = mesh.has_uv();
  std::vector<int> corner_vt;
  if (uv) {
    std::map<std::pair<uint64_t, uint64_t>, int> index;
    corner_vt.resize(static_cast<size_t>(3 * mesh.F.rows()));
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
      for (int c = 0; c < 3; ++c) {
        const double u = mesh.UV(f, 2 * c), v = mesh.UV(f, 2 * c + 1);
        auto it = index.emplace(bits(u, v), static_cast<int>(index.size())).first;
        corner_vt[static_cast<size_t>(3 * f + c)] = it->second;
      }
    // vt lines in index order
    std::vector<std::pair<double, double>> vts(index.size());
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
      for (int c = 0; c < 3; ++c)
        vts[static_cast<size_t>(corner_vt[static_cast<size_t>(3 * f + c)])] = {mesh.UV(f, 2 * c), mesh.UV(f, 2 * c + 1)};
    for (const auto& t : vts) {
      out += "vt ";
      append_number(out, t.first);
      out += ' ';
      append_number(out, t.second);
      out += '\n';
    }
  }
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    out += 'f';
    for (int c = 0; c < 3; ++c) {
      out += ' ';
      out += std::to_string(mesh.F(f, c) + 1);
      if (uv) {
        out += '/';
        out += std::to_string(corner_vt[static_cast<size_t>(3 * f + c)] + 1);
      }
    }
    out += '\n';
  }
  return out;
}

std::string write_off(const TriMesh& mesh) {
  std::string out = "OFF\n";
  out.reserve(static_cast<size_t>(60 * mesh.V.rows() + 30 * mesh.F.rows()));
  out += std::to_string(mesh.V.rows()) + " " + std::to_string(mesh.F.rows()) + " 0\n";
  append_vertices(out, mesh, "");
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    out += "3 " + std::to_string(mesh.F(f, 0)) + " " + std::to_string(mesh.F(f, 1)) + " " +
           std::to_string(mesh.F(f, 2)) + "\n";
  return out;
}

}  // namespace shellmaps
