#include "core/geometry/closest_point.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <thread>

namespace shellmaps {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using TriangleIterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using Traits = CGAL::AABB_traits<Kernel, Primitive>;
using Tree = CGAL::AABB_tree<Traits>;
}  // namespace

struct ClosestPointQuery::Impl {
  std::vector<Triangle> triangles;
  std::vector<int> face_of;  // triangle index -> face of F
  Tree tree;
};

ClosestPointQuery::ClosestPointQuery(const MatrixX3d& V, const MatrixX3i& F) : impl_(std::make_unique<Impl>()) {
  const int n = static_cast<int>(V.rows());
  impl_->triangles.reserve(F.rows());
  impl_->face_of.reserve(F.rows());
  for (int f = 0; f < F.rows(); ++f) {
    const int a = F(f, 0), b = F(f, 1), c = F(f, 2);
    if (a < 0 || b < 0 || c < 0 || a >= n || b >= n || c >= n) continue;
    const Eigen::Vector3d pa = V.row(a).transpose(), pb = V.row(b).transpose(), pc = V.row(c).transpose();
    if ((pb - pa).cross(pc - pa).squaredNorm() == 0.0) continue;  // zero area
    impl_->triangles.emplace_back(Point(pa.x(), pa.y(), pa.z()), Point(pb.x(), pb.y(), pb.z()),
                                  Point(pc.x(), pc.y(), pc.z()));
    impl_->face_of.push_back(f);
  }
  if (!impl_->triangles.empty()) {
    impl_->tree.insert(impl_->triangles.cbegin(), impl_->triangles.cend());
    impl_->tree.build();
    // Builds the search-tree hint now, so that later const queries have no lazy state.
    impl_->tree.accelerate_distance_queries();
  }
}

ClosestPointQuery::~ClosestPointQuery() = default;
ClosestPointQuery::ClosestPointQuery(ClosestPointQuery&&) noexcept = default;
ClosestPointQuery& ClosestPointQuery::operator=(ClosestPointQuery&&) noexcept = default;

int ClosestPointQuery::num_faces() const { return static_cast<int>(impl_->triangles.size()); }

ClosestPointQuery::Hit ClosestPointQuery::closest(const Eigen::Vector3d& p) const {
  Hit hit;
  if (impl_->triangles.empty()) {
    hit.squared_distance = std::numeric_limits<double>::infinity();
    return hit;
  }
  const auto pp = impl_->tree.closest_point_and_primitive(Point(p.x(), p.y(), p.z()));
  hit.point = Eigen::Vector3d(pp.first.x(), pp.first.y(), pp.first.z());
  hit.face = impl_->face_of[static_cast<size_t>(pp.second - impl_->triangles.cbegin())];
  hit.squared_distance = (p - hit.point).squaredNorm();
  return hit;
}

std::vector<ClosestPointQuery::Hit> ClosestPointQuery::closest_all(const MatrixX3d& P, int threads) const {
  const Eigen::Index rows = P.rows();
  std::vector<Hit> hits(static_cast<size_t>(rows));
  int nt = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  nt = static_cast<int>(std::min<Eigen::Index>(nt, std::max<Eigen::Index>(1, rows / 256)));
  auto work = [&](int t) {
    for (Eigen::Index r = t; r < rows; r += nt) hits[static_cast<size_t>(r)] = closest(P.row(r).transpose());
  };
  if (nt <= 1) {
    work(0);
    return hits;
  }
  std::vector<std::thread> pool;
  for (int t = 0; t < nt; ++t) pool.emplace_back(work, t);
  for (auto& th : pool) th.join();
  return hits;
}

}  // namespace shellmaps
