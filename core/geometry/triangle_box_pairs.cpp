#include "core/geometry/triangle_box_pairs.h"

#include <algorithm>

#include <CGAL/Bbox_3.h>
#include <CGAL/box_intersection_d.h>

namespace shellmaps {
namespace {

using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, int, CGAL::Box_intersection_d::ID_EXPLICIT>;

std::vector<Box> make_boxes(const MatrixX3d& X, const MatrixX3i& triangles, double grow) {
  std::vector<Box> boxes;
  boxes.reserve(static_cast<size_t>(triangles.rows()));
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    double lo[3], hi[3];
    for (int d = 0; d < 3; ++d) {
      lo[d] = hi[d] = X(triangles(t, 0), d);
      for (int c = 1; c < 3; ++c) {
        lo[d] = std::min(lo[d], X(triangles(t, c), d));
        hi[d] = std::max(hi[d], X(triangles(t, c), d));
      }
      lo[d] -= grow;
      hi[d] += grow;
    }
    boxes.emplace_back(lo, hi, static_cast<int>(t));
  }
  return boxes;
}

}  // namespace

std::vector<std::pair<int, int>> overlapping_box_pairs(const MatrixX3d& X, const MatrixX3i& triangles, double grow) {
  std::vector<Box> boxes = make_boxes(X, triangles, grow);
  std::vector<std::pair<int, int>> pairs;
  auto report = [&pairs](const Box& a, const Box& b) {
    pairs.emplace_back(std::min(a.info(), b.info()), std::max(a.info(), b.info()));
  };
  // CLOSED topology: boxes that only touch are reported (touching triangles intersect).
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), report, std::ptrdiff_t(10),
                                CGAL::Box_intersection_d::CLOSED);
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

std::vector<std::pair<int, int>> overlapping_box_pairs(const MatrixX3d& X, const MatrixX3i& a,
                                                       const MatrixX3i& b, double grow) {
  std::vector<Box> boxes_a = make_boxes(X, a, grow);
  std::vector<Box> boxes_b = make_boxes(X, b, grow);
  std::vector<std::pair<int, int>> pairs;
  auto report = [&pairs](const Box& x, const Box& y) { pairs.emplace_back(x.info(), y.info()); };
  CGAL::box_intersection_d(boxes_a.begin(), boxes_a.end(), boxes_b.begin(), boxes_b.end(), report,
                           std::ptrdiff_t(10), CGAL::Box_intersection_d::CLOSED,
                           CGAL::Box_intersection_d::BIPARTITE);
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace shellmaps
