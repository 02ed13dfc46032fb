// Point location in tetrahedra (spec §8): a median-split bounding-box hierarchy over the
// tets' boxes, padded by eps times the box size so that a point accepted with a coordinate
// >= -eps is never pruned; every tet whose box contains the point is tested.
#include "core/point_location.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "core/parallel_for.h"

namespace shellmaps {
namespace {

constexpr int kLeafSize = 4;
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
  std::vector<int> ids;
  ids.reserve(t);
  std::vector<double> centroid(3 * static_cast<size_t>(t)), box(6 * static_cast<size_t>(t));
  std::vector<Inverse> inv(t);
  for (int i = 0; i < t; ++i) {
    const double* c = &corners(i, 0);
    for (int k = 0; k < 12; ++k)
      if (!std::isfinite(c[k])) {
        *this = TetLocator();
        return Status::Error(StatusCode::InvalidArgument,
                             "tet " + std::to_string(i) + " has a non-finite corner coordinate")
            .at_face(i);
      }
    if (!make_inverse(c, inv[i])) {
      ++flat_tets_;
      continue;
    }
    ids.push_back(i);
    double* b = &box[6 * static_cast<size_t>(i)];
    double size = 0;
    for (int k = 0; k < 3; ++k) {
      b[k] = std::min(std::min(c[k], c[3 + k]), std::min(c[6 + k], c[9 + k]));
      b[3 + k] = std::max(std::max(c[k], c[3 + k]), std::max(c[6 + k], c[9 + k]));
      centroid[3 * static_cast<size_t>(i) + k] = 0.5 * (b[k] + b[3 + k]);
      size = std::max(size, b[3 + k] - b[k]);
    }
    const double pad = std::max(eps, 1e-12) * size * 1.01;  // a point with lambda >= -eps is inside
    for (int k = 0; k < 3; ++k) {
      b[k] -= pad;
      b[3 + k] += pad;
    }
  }
  if (!ids.empty()) {
    nodes_.reserve(2 * ids.size() / kLeafSize + 2);
    build_node(ids, 0, static_cast<int>(ids.size()), centroid, box);
  }
  id_ = ids;
  data_.resize(ids.size());
  for (size_t i = 0; i < ids.size(); ++i) {
    std::copy(inv[ids[i]].inv, inv[ids[i]].inv + 9, data_[i].inv);
    std::copy(inv[ids[i]].origin, inv[ids[i]].origin + 3, data_[i].origin);
  }
  return Status::Success();
}

int TetLocator::build_node(std::vector<int>& ids, int begin, int end, const std::vector<double>& centroid,
                           const std::vector<double>& box) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Node n;
  double clo[3], chi[3];
  for (int k = 0; k < 3; ++k) {
    n.lo[k] = clo[k] = std::numeric_limits<double>::infinity();
    n.hi[k] = chi[k] = -std::numeric_limits<double>::infinity();
  }
  for (int i = begin; i < end; ++i) {
    const double* b = &box[6 * static_cast<size_t>(ids[i])];
    const double* c = &centroid[3 * static_cast<size_t>(ids[i])];
    for (int k = 0; k < 3; ++k) {
      n.lo[k] = std::min(n.lo[k], b[k]);
      n.hi[k] = std::max(n.hi[k], b[3 + k]);
      clo[k] = std::min(clo[k], c[k]);
      chi[k] = std::max(chi[k], c[k]);
    }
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
        const TetData& d = data_[i];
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
  parallel_for_blocks(np, kBlock, threads, [&](long long, long long begin, long long end) {
    if (stop.load(std::memory_order_relaxed)) return;
    for (long long i = begin; i < end; ++i) r.tet[i] = locate(&P(i, 0), &r.lambda(i, 0));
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
