// libFuzzer target: builds a TriMesh from the bytes (positions, indices out of range,
// NaN/Inf coordinates, repeated vertices, per-corner UVs) and runs every mesh check
// (core/mesh/mesh_checks.h, core/mesh/uv_charts.h, core/mesh/mesh_cleanup.h, core/mesh/loop_subdivision.h).
// It must never crash; it also traps when two checks contradict each other.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "core/mesh/loop_subdivision.h"
#include "core/mesh/mesh_checks.h"
#include "core/mesh/mesh_cleanup.h"
#include "core/mesh/uv_charts.h"

namespace {

struct Bytes {
  const uint8_t* p;
  size_t n;
  uint8_t next() {
    if (n == 0) return 0;
    --n;
    return *p++;
  }
};

// A coordinate: mostly small integers and halves (so that coincidences, collinear and
// repeated points are common), sometimes NaN, +-Inf or a huge or tiny value.
double coordinate(Bytes& b) {
  const uint8_t c = b.next();
  switch (c) {
    case 250: return std::numeric_limits<double>::quiet_NaN();
    case 251: return std::numeric_limits<double>::infinity();
    case 252: return -std::numeric_limits<double>::infinity();
    case 253: return 1e300;
    case 254: return 1e-300;
    case 255: return std::numeric_limits<double>::denorm_min();
    default: return (static_cast<int>(c) - 125) * 0.5;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace shellmaps;
  Bytes b{data, size};
  const int nv = b.next() % 64;
  const int nf = b.next() % 96;
  const uint8_t flags = b.next();
  TriMesh m;
  m.V.resize(nv, 3);
  for (int v = 0; v < nv; ++v)
    for (int k = 0; k < 3; ++k) m.V(v, k) = coordinate(b);
  m.F.resize(nf, 3);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int raw = b.next();
      // Mostly in range; values past nv and negative ones reach out of range.
      m.F(f, k) = (flags & 1) ? raw - 8 : (nv > 0 ? raw % (nv + 2) : raw);
      if (raw == 255) m.F(f, k) = std::numeric_limits<int>::max();
      if (raw == 254) m.F(f, k) = std::numeric_limits<int>::min();
    }
  if (flags & 2) {
    m.UV.resize(nf, 6);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 6; ++k) m.UV(f, k) = coordinate(b);
  }

  const MeshReport r = check_mesh(m);
  const Status s = validate_for_shell(m);
  const UVCharts charts = compute_uv_charts(m);
  // Consistency between the checks.
  if (r.vertices != nv || r.faces != nf) __builtin_trap();
  if (r.referenced_vertices + static_cast<int>(r.unreferenced_vertices.size()) != nv) __builtin_trap();
  if (s.ok() && (!r.manifold() || !r.oriented || !r.degenerate_faces.empty() || !r.duplicate_faces.empty()))
    __builtin_trap();
  if (m.has_uv() && (charts.count != r.uv_charts || charts.face_chart.size() != nf)) __builtin_trap();
  for (int c : r.component_genus)
    if (c < -1) __builtin_trap();

  if (flags & 4) {
    Status ls;
    const TriMesh sub = loop_subdivide(m, 1, &ls);
    if (ls.ok() && sub.num_faces() != 4 * nf) __builtin_trap();
    if (ls.ok()) (void)check_mesh(sub);
  }

  TriMesh cleaned = m;
  const Eigen::VectorXi map = remove_unreferenced_vertices(cleaned);
  if (map.size() != nv) __builtin_trap();
  const MeshReport rc = check_mesh(cleaned);
  if (!rc.unreferenced_vertices.empty()) __builtin_trap();
  if (rc.vertices != r.referenced_vertices || rc.edges != r.edges || rc.genus != r.genus) __builtin_trap();
  return 0;
}
