#pragma once
// Closest-point queries on a triangle mesh (spec §4 distance-gradient offset, spec §9
// average distance): an AABB tree over the faces (CGAL, Epick kernel, behind a pimpl so no
// CGAL header reaches core headers). Built once; const queries are thread-safe.
#include <memory>
#include <vector>

#include "core/base/eigen_types.h"

namespace shellmaps {

class ClosestPointQuery {
 public:
  struct Hit {
    Eigen::Vector3d point = Eigen::Vector3d::Zero();  // closest point on the mesh
    int face = -1;                                    // face it lies on (-1: mesh has no face)
    double squared_distance = 0.0;                    // |p - point|^2, units of V squared
  };

  // Builds the tree over the triangles F (m x 3) of positions V (n x 3). Faces of zero area
  // (or with an index out of range) are left out: their points lie on their edges, which
  // their neighbours cover on a valid mesh. Build cost O(m log m).
  ClosestPointQuery(const MatrixX3d& V, const MatrixX3i& F);
  ~ClosestPointQuery();
  ClosestPointQuery(ClosestPointQuery&&) noexcept;
  ClosestPointQuery& operator=(ClosestPointQuery&&) noexcept;
  ClosestPointQuery(const ClosestPointQuery&) = delete;
  ClosestPointQuery& operator=(const ClosestPointQuery&) = delete;

  // The closest point of the mesh to p; face -1 and squared_distance +inf when the tree holds
  // no face. Thread-safe (const, no lazy state).
  Hit closest(const Eigen::Vector3d& p) const;

  // closest() for every row of P, over `threads` std::threads (0: hardware concurrency).
  std::vector<Hit> closest_all(const MatrixX3d& P, int threads = 0) const;

  // Faces held by the tree (non-degenerate faces of F).
  int num_faces() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shellmaps
