// Point location in tetrahedra (spec §8): a median-split bounding-box hierarchy over boxes of
// slabs of the tets, padded so that a point accepted with a coordinate >= -eps is never
// pruned; every tet with a box containing the point is tested.
#include "core/point_location.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <utility>
#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "core/parallel_for.h"

namespace shellmaps {
namespace {

constexpr int kLeafSize = 2;
constexpr long long kBlock = 4096;

struct Inverse {
  double inv[9];
  double origin[3];
};

// Inverse of [c1-c0, c2-c0, c3-c0]; false when the tet is flat.
bool make_inverse(const double* c, Inverse& d) {
  const double a[9] = {c[3] - c[0], c[6] - c[0], c[9] - c[0],    // row x of the edge matrix
                       c[4] - c[1], c[7] - c[1], c[10] - c[1],   // row y
                       c[5] - c[2], c[8] - c[2], c[11] - c[2]};  // row z
  const double det = a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) +
                     a[2] * (a[3] * a[7] - a[4] * a[6]);
  double lmax = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) {
      const double dx = c[3 * i] - c[3 * j], dy = c[3 * i + 1] - c[3 * j + 1], dz = c[3 * i + 2] - c[3 * j + 2];
      lmax = std::max(lmax, std::sqrt(dx * dx + dy * dy + dz * dz));
    }
  if (!(std::abs(det) > 1e-14 * lmax * lmax * lmax)) return false;
  const double id = 1.0 / det;
  d.inv[0] = (a[4] * a[8] - a[5] * a[7]) * id;
  d.inv[1] = (a[2] * a[7] - a[1] * a[8]) * id;
  d.inv[2] = (a[1] * a[5] - a[2] * a[4]) * id;
  d.inv[3] = (a[5] * a[6] - a[3] * a[8]) * id;
  d.inv[4] = (a[0] * a[8] - a[2] * a[6]) * id;
  d.inv[5] = (a[2] * a[3] - a[0] * a[5]) * id;
  d.inv[6] = (a[3] * a[7] - a[4] * a[6]) * id;
  d.inv[7] = (a[1] * a[6] - a[0] * a[7]) * id;
  d.inv[8] = (a[0] * a[4] - a[1] * a[3]) * id;
  d.origin[0] = c[0];
  d.origin[1] = c[1];
  d.origin[2] = c[2];
  return true;
}

// Barycentric coordinates of p; returns their minimum.
inline double eval(const double inv[9], const double origin[3], const double* p, double l[4]) {
  const double x = p[0] - origin[0], y = p[1] - origin[1], z = p[2] - origin[2];
  l[1] = inv[0] * x + inv[1] * y + inv[2] * z;
  l[2] = inv[3] * x + inv[4] * y + inv[5] * z;
  l[3] = inv[6] * x + inv[7] * y + inv[8] * z;
  l[0] = 1.0 - l[1] - l[2] - l[3];
  return std::min(std::min(l[0], l[1]), std::min(l[2], l[3]));
}

// The acceptance rule shared by the index and the brute force: candidate (m, id) beats the
// current best (best_m, best_id) when it has a larger minimum coordinate, ties to the lower id.
inline bool better(double m, int id, double best_m, int best_id) {
  return m > best_m || (m == best_m && (best_id < 0 || id < best_id));
}

double vol6(const double* a, const double* b, const double* c, const double* d) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
}

// Interleaves the low 21 bits of x, y, z into a 63-bit Morton code.
std::uint64_t spread(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}
std::uint64_t morton3(std::uint64_t x, std::uint64_t y, std::uint64_t z) {
  return spread(x) | spread(y) << 1 | spread(z) << 2;
}

// Single-precision bounds that contain the double ones.
float round_down(double x) {
  float f = static_cast<float>(x);
  return static_cast<double>(f) > x ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}
float round_up(double x) {
  float f = static_cast<float>(x);
  return static_cast<double>(f) < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

struct SlabBox {
  double lo[3], hi[3];
};

// Boxes covering the tet with corners c: one box per slab of the tet cut across the axis of its
// largest extent into s = ceil(extent / (2 * smallest height)) slabs (at most 16), each the box
// of the tet's part in the slab (corners inside it and edge crossings of its two planes), all
// padded so that a point with coordinates >= -eps is never missed.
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
  const double v6 = std::abs(vol6(c, c + 3, c + 6, c + 9));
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

}  // namespace

bool tet_barycentric(const double c[12], const double p[3], double lambda[4]) {
  const double* q[4] = {c, c + 3, c + 6, c + 9};
  const double v = vol6(q[0], q[1], q[2], q[3]);
  if (v == 0.0 || !std::isfinite(v)) return false;
  for (int j = 0; j < 4; ++j) {
    const double* r[4] = {q[0], q[1], q[2], q[3]};
    r[j] = p;
    lambda[j] = vol6(r[0], r[1], r[2], r[3]) / v;
  }
  return true;
}

MatrixX12d tet_corners(const MatrixX3d& X, const MatrixX4i& T) {
  MatrixX12d c(T.rows(), 12);
  for (Eigen::Index t = 0; t < T.rows(); ++t)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 3; ++k) c(t, 3 * j + k) = X(T(t, j), k);
  return c;
}

int locate_brute_force(const MatrixX12d& corners, const double p[3], double eps, double lambda[4]) {
  int best = -1;
  double best_m = -std::numeric_limits<double>::infinity(), l[4];
  for (Eigen::Index t = 0; t < corners.rows(); ++t) {
    Inverse d;
    if (!make_inverse(&corners(t, 0), d)) continue;
    const double m = eval(d.inv, d.origin, p, l);
    if (m >= -eps && better(m, static_cast<int>(t), best_m, best)) {
      best = static_cast<int>(t);
      best_m = m;
      std::copy(l, l + 4, lambda);
    }
  }
  if (best < 0) std::fill(lambda, lambda + 4, 0.0);
  return best;
}

Status TetLocator::build(const MatrixX3d& X, const MatrixX4i& T, double eps) {
  for (Eigen::Index t = 0; t < T.rows(); ++t)
    for (int j = 0; j < 4; ++j)
      if (T(t, j) < 0 || T(t, j) >= X.rows()) {
        *this = TetLocator();
        return Status::Error(StatusCode::InvalidArgument,
                             "tet " + std::to_string(t) + " has point index " + std::to_string(T(t, j)) +
                                 " out of range [0, " + std::to_string(X.rows()) + ")")
            .at_face(static_cast<int>(t));
      }
  return build(tet_corners(X, T), eps);
}

Status TetLocator::build(const MatrixX12d& corners, double eps) {
  *this = TetLocator();
  eps_ = eps;
  const int t = static_cast<int>(corners.rows());
  num_tets_ = t;
  data_.resize(t);
  std::vector<double> centroid, box;  // per box: 3 and 6 doubles
  std::vector<int> box_tet;
  for (int i = 0; i < t; ++i) {
    const double* c = &corners(i, 0);
    for (int k = 0; k < 12; ++k)
      if (!std::isfinite(c[k])) {
        *this = TetLocator();
        return Status::Error(StatusCode::InvalidArgument,
                             "tet " + std::to_string(i) + " has a non-finite corner coordinate")
            .at_face(i);
      }
    Inverse inv;
    if (!make_inverse(c, inv)) {
      ++flat_tets_;
      continue;
    }
    std::copy(inv.inv, inv.inv + 9, data_[i].inv);
    std::copy(inv.origin, inv.origin + 3, data_[i].origin);
    for (const SlabBox& b : slab_boxes(c, eps)) {
      box_tet.push_back(i);
      for (int k = 0; k < 3; ++k) centroid.push_back(0.5 * (b.lo[k] + b.hi[k]));
      for (int k = 0; k < 3; ++k) box.push_back(b.lo[k]);
      for (int k = 0; k < 3; ++k) box.push_back(b.hi[k]);
    }
  }
  std::vector<int> ids(box_tet.size());
  for (size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int>(i);
  if (!ids.empty()) {
    nodes_.reserve(2 * ids.size() / kLeafSize + 2);
    build_node(ids, 0, static_cast<int>(ids.size()), centroid, box);
  }
  id_.resize(ids.size());
  for (size_t i = 0; i < ids.size(); ++i) id_[i] = box_tet[ids[i]];
  return Status::Success();
}

int TetLocator::build_node(std::vector<int>& ids, int begin, int end, const std::vector<double>& centroid,
                           const std::vector<double>& box) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Node n;
  double blo[3], bhi[3], clo[3], chi[3];
  for (int k = 0; k < 3; ++k) {
    blo[k] = clo[k] = std::numeric_limits<double>::infinity();
    bhi[k] = chi[k] = -std::numeric_limits<double>::infinity();
  }
  for (int i = begin; i < end; ++i) {
    const double* b = &box[6 * static_cast<size_t>(ids[i])];
    const double* c = &centroid[3 * static_cast<size_t>(ids[i])];
    for (int k = 0; k < 3; ++k) {
      blo[k] = std::min(blo[k], b[k]);
      bhi[k] = std::max(bhi[k], b[3 + k]);
      clo[k] = std::min(clo[k], c[k]);
      chi[k] = std::max(chi[k], c[k]);
    }
  }
  for (int k = 0; k < 3; ++k) {
    n.lo[k] = round_down(blo[k]);
    n.hi[k] = round_up(bhi[k]);
  }
  if (end - begin <= kLeafSize) {
    n.first = begin;
    n.count = end - begin;
    nodes_[index] = n;
    return index;
  }
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (chi[k] - clo[k] > chi[axis] - clo[axis]) axis = k;
  const int mid = begin + (end - begin) / 2;
  std::nth_element(ids.begin() + begin, ids.begin() + mid, ids.begin() + end, [&](int a, int b) {
    const double ca = centroid[3 * static_cast<size_t>(a) + axis], cb = centroid[3 * static_cast<size_t>(b) + axis];
    return ca < cb || (ca == cb && a < b);
  });
  build_node(ids, begin, mid, centroid, box);
  n.right = build_node(ids, mid, end, centroid, box);
  n.count = 0;
  nodes_[index] = n;
  return index;
}

int TetLocator::locate(const double p[3], double lambda[4]) const {
  int best = -1;
  double best_m = -std::numeric_limits<double>::infinity();
  std::fill(lambda, lambda + 4, 0.0);
  if (nodes_.empty() || !std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) return -1;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  double l[4];
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (p[0] < n.lo[0] || p[0] > n.hi[0] || p[1] < n.lo[1] || p[1] > n.hi[1] || p[2] < n.lo[2] || p[2] > n.hi[2])
      continue;
    if (n.count > 0) {
      for (int i = n.first; i < n.first + n.count; ++i) {
        const TetData& d = data_[id_[i]];
        const double m = eval(d.inv, d.origin, p, l);
        if (m >= -eps_ && better(m, id_[i], best_m, best)) {
          best = id_[i];
          best_m = m;
          std::copy(l, l + 4, lambda);
        }
      }
    } else {
      stack[top++] = n.right;
      stack[top++] = static_cast<int>(&n - nodes_.data()) + 1;
    }
  }
  return best;
}

PointLocations TetLocator::locate(const MatrixX3d& P, const Progress& progress, int threads) const {
  PointLocations r;
  const long long np = P.rows();
  r.tet.resize(np);
  r.lambda.resize(np, 4);
  std::atomic<bool> stop{false};
  std::atomic<long long> done{0};
  const std::thread::id caller = std::this_thread::get_id();
  progress(0.0, "point location");
  // Queries in Morton order of their position in the root box, so that consecutive queries
  // walk the same part of the hierarchy (cache-friendly); each answer is independent of order.
  std::vector<std::pair<std::uint64_t, long long>> order(np);
  const Node* root = nodes_.empty() ? nullptr : &nodes_[0];
  parallel_for_blocks(np, kBlock, threads, [&](long long, long long begin, long long end) {
    for (long long i = begin; i < end; ++i) {
      std::uint64_t code = ~std::uint64_t(0);
      if (root && P.row(i).allFinite()) {
        std::uint64_t q[3];
        for (int k = 0; k < 3; ++k) {
          const double ext = static_cast<double>(root->hi[k]) - root->lo[k];
          const double f = ext > 0 ? (P(i, k) - root->lo[k]) / ext : 0.0;
          q[k] = static_cast<std::uint64_t>(std::min(std::max(f, 0.0), 1.0) * 2097151.0);
        }
        code = morton3(q[0], q[1], q[2]);
      }
      order[i] = {code, i};
    }
  });
  std::sort(order.begin(), order.end());
  parallel_for_blocks(np, kBlock, threads, [&](long long, long long begin, long long end) {
    if (stop.load(std::memory_order_relaxed)) return;
    for (long long j = begin; j < end; ++j) {
      const long long i = order[j].second;
      r.tet[i] = locate(&P(i, 0), &r.lambda(i, 0));
    }
    const long long d = done.fetch_add(end - begin, std::memory_order_relaxed) + (end - begin);
    if (std::this_thread::get_id() == caller) {  // progress and abort from one thread only
      if (progress.should_abort()) stop.store(true);
      progress(static_cast<double>(d) / static_cast<double>(np), "point location");
    }
  });
  r.aborted = stop.load();
  for (long long i = 0; i < np; ++i) r.outside += r.tet[i] < 0;
  if (!r.aborted) progress(1.0, "point location");
  return r;
}

}  // namespace shellmaps
