#include "core/geometry/triangle_box_pairs.h"

#include <algorithm>
#include <thread>

#include <CGAL/Bbox_3.h>
#include <CGAL/box_intersection_d.h>

#include "core/geometry/box_grid_pairs.h"

namespace shellmaps {
namespace {

using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, int, CGAL::Box_intersection_d::ID_EXPLICIT>;
using Pairs = std::vector<std::pair<int, int>>;

// Below this many boxes the sweep runs on one thread (the split does not pay).
constexpr size_t kSplitBoxes = 20000;

// CGAL's boxes of rows [begin, end) of flat boxes (append_flat_boxes), ids from 0.
std::vector<Box> make_boxes(const std::vector<double>& flat, size_t begin, size_t end) {
  std::vector<Box> boxes;
  boxes.reserve(end - begin);
  for (size_t t = begin; t < end; ++t) {
    double lo[3] = {flat[6 * t], flat[6 * t + 1], flat[6 * t + 2]}, hi[3] = {flat[6 * t + 3], flat[6 * t + 4], flat[6 * t + 5]};
    boxes.emplace_back(lo, hi, static_cast<int>(t - begin));
  }
  return boxes;
}

// The boxes of `triangles` appended to `flat` (6 values each: lo xyz, hi xyz), grown as above.
void append_flat_boxes(const MatrixX3d& X, const MatrixX3i& triangles, double grow, std::vector<double>& flat) {
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    double lo[3], hi[3];
    for (int d = 0; d < 3; ++d) {
      lo[d] = hi[d] = X(triangles(t, 0), d);
      for (int c = 1; c < 3; ++c) {
        lo[d] = std::min(lo[d], X(triangles(t, c), d));
        hi[d] = std::max(hi[d], X(triangles(t, c), d));
      }
    }
    for (int d = 0; d < 3; ++d) flat.push_back(lo[d] - grow);
    for (int d = 0; d < 3; ++d) flat.push_back(hi[d] + grow);
  }
}

// Sorts pairs (first in [0, rows)) lexicographically: a counting sort by first, then each
// (short) run by second.
void sort_pairs(Pairs& pairs, Eigen::Index rows) {
  std::vector<size_t> start(static_cast<size_t>(rows) + 1, 0);
  for (const auto& p : pairs) ++start[static_cast<size_t>(p.first) + 1];
  for (size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
  Pairs sorted(pairs.size());
  std::vector<size_t> next(start.begin(), start.end() - 1);
  for (const auto& p : pairs) sorted[next[static_cast<size_t>(p.first)]++] = p;
  for (size_t i = 0; i + 1 < start.size(); ++i)
    std::sort(sorted.begin() + static_cast<std::ptrdiff_t>(start[i]), sorted.begin() + static_cast<std::ptrdiff_t>(start[i + 1]));
  pairs.swap(sorted);
}

// The x value splitting the boxes' lower x in halves.
double median_lo_x(const std::vector<Box>& a, const std::vector<Box>& b) {
  std::vector<double> lo;
  lo.reserve(a.size() + b.size());
  for (const auto* v : {&a, &b})
    for (const Box& x : *v) lo.push_back(x.min_coord(0));
  auto mid = lo.begin() + static_cast<std::ptrdiff_t>(lo.size() / 2);
  std::nth_element(lo.begin(), mid, lo.end());
  return *mid;
}

// Every overlapping pair has its overlap's lower x, max(lo_a, lo_b), either below m (then both
// boxes start below m) or at least m (then both end at m or beyond): the two halves are swept
// apart, the second keeping only its pairs of the second kind, so each pair is found once.
// False when a box is in neither half (a NaN coordinate): then the caller sweeps all at once.
bool split_at(const std::vector<Box>& boxes, double m, std::vector<Box>& left, std::vector<Box>& right) {
  for (const Box& x : boxes) {
    const bool l = x.min_coord(0) < m, r = x.max_coord(0) >= m;
    if (!l && !r) return false;
    if (l) left.push_back(x);
    if (r) right.push_back(x);
  }
  return true;
}

// Runs sweep(boxes_a, boxes_b, keep, out) on the two halves at once (two threads), or on all
// the boxes when they do not split.
template <typename Sweep>
Pairs two_halves(std::vector<Box>& a, std::vector<Box>& b, const Sweep& sweep) {
  const double m = median_lo_x(a, b);
  std::vector<Box> la, ra, lb, rb;
  Pairs left, right;
  if (!split_at(a, m, la, ra) || !split_at(b, m, lb, rb)) {
    sweep(a, b, [](double) { return true; }, left);
    return left;
  }
  std::thread worker([&] { sweep(la, lb, [](double) { return true; }, left); });
  sweep(ra, rb, [m](double overlap_lo) { return overlap_lo >= m; }, right);
  worker.join();
  left.insert(left.end(), right.begin(), right.end());
  return left;
}

// The self pairs of `boxes` (a) as (smaller id, larger id), where keep(max lower x) holds.
template <typename Keep>
void self_sweep(std::vector<Box>& boxes, const Keep& keep, Pairs& out) {
  auto report = [&out, &keep](const Box& a, const Box& b) {
    if (keep(std::max(a.min_coord(0), b.min_coord(0))))
      out.emplace_back(std::min(a.info(), b.info()), std::max(a.info(), b.info()));
  };
  // CLOSED topology: boxes that only touch are reported (touching triangles intersect).
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), report, std::ptrdiff_t(10),
                                CGAL::Box_intersection_d::CLOSED);
}

template <typename Keep>
void cross_sweep(std::vector<Box>& a, std::vector<Box>& b, const Keep& keep, Pairs& out) {
  auto report = [&out, &keep](const Box& x, const Box& y) {
    if (keep(std::max(x.min_coord(0), y.min_coord(0)))) out.emplace_back(x.info(), y.info());
  };
  CGAL::box_intersection_d(a.begin(), a.end(), b.begin(), b.end(), report, std::ptrdiff_t(10),
                           CGAL::Box_intersection_d::CLOSED, CGAL::Box_intersection_d::BIPARTITE);
}

}  // namespace

std::vector<std::pair<int, int>> overlapping_box_pairs(const MatrixX3d& X, const MatrixX3i& triangles, double grow) {
  Pairs pairs;
  std::vector<double> flat;
  flat.reserve(6 * static_cast<size_t>(triangles.rows()));
  append_flat_boxes(X, triangles, grow, flat);
  if (box_grid_pairs(flat, flat.size() / 6, 2, pairs)) {
    std::vector<double>().swap(flat);  // before the sort's copy of the pairs
    sort_pairs(pairs, triangles.rows());
    return pairs;
  }
  std::vector<Box> boxes = make_boxes(flat, 0, flat.size() / 6);
  std::vector<double>().swap(flat);
  const auto all = [](double) { return true; };
  if (boxes.size() < kSplitBoxes) {
    self_sweep(boxes, all, pairs);
  } else {
    std::vector<Box> none;
    pairs = two_halves(boxes, none, [](std::vector<Box>& a, std::vector<Box>&, const auto& keep, Pairs& out) {
      self_sweep(a, keep, out);
    });
  }
  sort_pairs(pairs, triangles.rows());
  return pairs;
}

std::vector<std::pair<int, int>> overlapping_box_pairs(const MatrixX3d& X, const MatrixX3i& a,
                                                       const MatrixX3i& b, double grow) {
  Pairs pairs;
  if (a.rows() == 0 || b.rows() == 0) return pairs;
  std::vector<double> flat;
  flat.reserve(6 * static_cast<size_t>(a.rows() + b.rows()));
  append_flat_boxes(X, a, grow, flat);
  append_flat_boxes(X, b, grow, flat);
  const size_t na = static_cast<size_t>(a.rows());
  if (box_grid_pairs(flat, na, 2, pairs)) {
    std::vector<double>().swap(flat);
    sort_pairs(pairs, a.rows());
    return pairs;
  }
  std::vector<Box> boxes_a = make_boxes(flat, 0, na);
  std::vector<Box> boxes_b = make_boxes(flat, na, flat.size() / 6);
  std::vector<double>().swap(flat);
  if (boxes_a.size() + boxes_b.size() < kSplitBoxes) {
    cross_sweep(boxes_a, boxes_b, [](double) { return true; }, pairs);
  } else {
    pairs = two_halves(boxes_a, boxes_b, [](std::vector<Box>& x, std::vector<Box>& y, const auto& keep, Pairs& out) {
      cross_sweep(x, y, keep, out);
    });
  }
  sort_pairs(pairs, a.rows());
  return pairs;
}

}  // namespace shellmaps
