// Slab boxes of a tet: the corners inside each slab and the crossings of its edges with the
// slab's two planes, padded for the eps tolerance of point location.
#include "core/geometry/tet_slab_boxes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/geometry/tet_volume.h"

namespace shellmaps {

std::vector<SlabBox> slab_boxes(const double* c, double eps) {
  SlabBox whole;
  for (int k = 0; k < 3; ++k) {
    whole.lo[k] = std::min(std::min(c[k], c[3 + k]), std::min(c[6 + k], c[9 + k]));
    whole.hi[k] = std::max(std::max(c[k], c[3 + k]), std::max(c[6 + k], c[9 + k]));
  }
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (whole.hi[k] - whole.lo[k] > whole.hi[axis] - whole.lo[axis]) axis = k;
  const double extent = whole.hi[axis] - whole.lo[axis];
  // A point with coordinates >= -eps is within 4 eps diameter < 8 eps extent of the tet.
  const double pad = 8.0 * std::max(eps, 1e-12) * extent;
  // Smallest height 3 V / A_max of the tet.
  const double v6 = std::abs(tet_volume6(c, c + 3, c + 6, c + 9));
  double amax = 0;
  static const int faces[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  for (const auto& f : faces) {
    const double* a = c + 3 * f[0];
    const double* b = c + 3 * f[1];
    const double* d = c + 3 * f[2];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    const double x = u[1] * w[2] - u[2] * w[1], y = u[2] * w[0] - u[0] * w[2], z = u[0] * w[1] - u[1] * w[0];
    amax = std::max(amax, std::sqrt(x * x + y * y + z * z));  // twice the area
  }
  const double height = amax > 0 ? v6 / amax : extent;  // (6V) / (2A) = 3V / A
  const int slabs = static_cast<int>(std::min(16.0, std::max(1.0, std::ceil(extent / (2.0 * height)))));
  std::vector<SlabBox> out;
  out.reserve(slabs);
  static const int edges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  for (int s = 0; s < slabs; ++s) {
    const double a = s == 0 ? whole.lo[axis] : whole.lo[axis] + extent * s / slabs;
    const double b = s == slabs - 1 ? whole.hi[axis] : whole.lo[axis] + extent * (s + 1) / slabs;
    SlabBox box;
    for (int k = 0; k < 3; ++k) {
      box.lo[k] = std::numeric_limits<double>::infinity();
      box.hi[k] = -std::numeric_limits<double>::infinity();
    }
    auto add = [&box](const double* p) {
      for (int k = 0; k < 3; ++k) {
        box.lo[k] = std::min(box.lo[k], p[k]);
        box.hi[k] = std::max(box.hi[k], p[k]);
      }
    };
    for (int j = 0; j < 4; ++j)
      if (c[3 * j + axis] >= a && c[3 * j + axis] <= b) add(c + 3 * j);
    for (const auto& e : edges) {
      const double* p = c + 3 * e[0];
      const double* q = c + 3 * e[1];
      for (double plane : {a, b}) {
        const double dp = p[axis] - plane, dq = q[axis] - plane;
        if ((dp < 0 && dq > 0) || (dp > 0 && dq < 0)) {
          const double t = dp / (dp - dq);
          double x[3];
          for (int k = 0; k < 3; ++k) x[k] = p[k] + t * (q[k] - p[k]);
          x[axis] = plane;
          add(x);
        }
      }
    }
    if (!(box.lo[0] <= box.hi[0])) continue;  // the slab misses the tet (cannot happen for a proper cut)
    for (int k = 0; k < 3; ++k) {
      box.lo[k] = std::max(box.lo[k] - pad, whole.lo[k] - pad);
      box.hi[k] = std::min(box.hi[k] + pad, whole.hi[k] + pad);
    }
    out.push_back(box);
  }
  return out;
}

}  // namespace shellmaps
