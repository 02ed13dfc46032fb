// Exact predicates (spec §5) on CGAL's Epick kernel: its predicates are filtered
// (interval arithmetic first, exact arithmetic when the sign is uncertain), so every
// answer here is the exact answer for the double coordinates given.
#include "core/geometry/exact_predicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

namespace shellmaps {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;

P3 to_cgal(const Eigen::Vector3d& p) { return P3(p.x(), p.y(), p.z()); }

// A closed triangle as what it really is: a triangle, a segment or a point.
struct Simplex {
  int dim = 2;  // 2 triangle, 1 segment, 0 point
  P3 p[3];
};

Simplex make_simplex(const P3& a, const P3& b, const P3& c) {
  Simplex s;
  s.p[0] = a;
  s.p[1] = b;
  s.p[2] = c;
  if (!CGAL::collinear(a, b, c)) return s;
  if (a == b && b == c) {
    s.dim = 0;
    return s;
  }
  // Collinear, not all equal: the segment between the two extreme points.
  s.dim = 1;
  if (CGAL::collinear_are_ordered_along_line(a, c, b) && a != b) {
    s.p[0] = a, s.p[1] = b;
  } else if (CGAL::collinear_are_ordered_along_line(a, b, c) && a != c) {
    s.p[0] = a, s.p[1] = c;
  } else {
    s.p[0] = b, s.p[1] = c;
  }
  return s;
}

bool simplices_intersect(const Simplex& A, const Simplex& B) {
  if (A.dim < B.dim) return simplices_intersect(B, A);
  if (A.dim == 2) {
    const K::Triangle_3 ta(A.p[0], A.p[1], A.p[2]);
    if (B.dim == 2) return CGAL::do_intersect(ta, K::Triangle_3(B.p[0], B.p[1], B.p[2]));
    if (B.dim == 1) return CGAL::do_intersect(K::Segment_3(B.p[0], B.p[1]), ta);
    return ta.has_on(B.p[0]);
  }
  if (A.dim == 1) {
    const K::Segment_3 sa(A.p[0], A.p[1]);
    if (B.dim == 1) return CGAL::do_intersect(sa, K::Segment_3(B.p[0], B.p[1]));
    return sa.has_on(B.p[0]);
  }
  return A.p[0] == B.p[0];
}

// Does the closed segment pq meet the closed non-degenerate triangle (a, b, c)?
bool segment_meets_triangle(const P3& p, const P3& q, const P3& a, const P3& b, const P3& c) {
  const K::Triangle_3 t(a, b, c);
  if (p == q) return t.has_on(p);
  return CGAL::do_intersect(K::Segment_3(p, q), t);
}

}  // namespace

int orient3d(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
             const Eigen::Vector3d& d) {
  // CGAL::orientation(p, q, r, s) is the sign of det[q - p, r - p, s - p].
  return static_cast<int>(CGAL::orientation(to_cgal(a), to_cgal(b), to_cgal(c), to_cgal(d)));
}

bool collinear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return CGAL::collinear(to_cgal(a), to_cgal(b), to_cgal(c));
}

bool triangles_intersect(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const Eigen::Vector3d& a2,
                         const Eigen::Vector3d& b0, const Eigen::Vector3d& b1, const Eigen::Vector3d& b2) {
  return simplices_intersect(make_simplex(to_cgal(a0), to_cgal(a1), to_cgal(a2)),
                             make_simplex(to_cgal(b0), to_cgal(b1), to_cgal(b2)));
}

TriangleSharing triangle_sharing(const std::array<int, 3>& ia, const std::array<int, 3>& ib) {
  int common = 0;
  for (int i : ia)
    for (int j : ib)
      if (i == j) ++common;
  if (common == 0) return TriangleSharing::None;
  if (common == 1) return TriangleSharing::Vertex;
  if (common == 2) return TriangleSharing::Edge;
  return TriangleSharing::Same;
}

bool triangles_intersect_improperly(const std::array<Eigen::Vector3d, 3>& pa, const std::array<int, 3>& ia,
                                    const std::array<Eigen::Vector3d, 3>& pb, const std::array<int, 3>& ib) {
  const TriangleSharing sharing = triangle_sharing(ia, ib);
  if (sharing == TriangleSharing::None) return triangles_intersect(pa[0], pa[1], pa[2], pb[0], pb[1], pb[2]);
  if (sharing == TriangleSharing::Same) return true;

  const P3 A[3] = {to_cgal(pa[0]), to_cgal(pa[1]), to_cgal(pa[2])};
  const P3 B[3] = {to_cgal(pb[0]), to_cgal(pb[1]), to_cgal(pb[2])};
  if (CGAL::collinear(A[0], A[1], A[2]) || CGAL::collinear(B[0], B[1], B[2])) return false;

  if (sharing == TriangleSharing::Vertex) {
    // Corner index of the shared id in each triangle.
    int sa = 0, sb = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (ia[i] == ib[j]) sa = i, sb = j;
    // A ∩ B is convex and contains s; any further point p gives the segment sp inside
    // both, and the ray from s through p leaves each triangle through the edge opposite
    // s. So A ∩ B != {s} iff an opposite edge meets the other triangle.
    if (segment_meets_triangle(A[(sa + 1) % 3], A[(sa + 2) % 3], B[0], B[1], B[2])) return true;
    return segment_meets_triangle(B[(sb + 1) % 3], B[(sb + 2) % 3], A[0], A[1], A[2]);
  }

  // Shared edge: the corners not shared.
  int oa = 0, ob = 0;
  for (int i = 0; i < 3; ++i) {
    bool shared_a = false, shared_b = false;
    for (int j = 0; j < 3; ++j) {
      shared_a = shared_a || ia[i] == ib[j];
      shared_b = shared_b || ib[i] == ia[j];
    }
    if (!shared_a) oa = i;
    if (!shared_b) ob = i;
  }
  const P3& s = A[(oa + 1) % 3];
  const P3& t = A[(oa + 2) % 3];
  // Not coplanar: the planes meet in the line st, and each triangle meets it in st.
  if (CGAL::orientation(s, t, A[oa], B[ob]) != CGAL::COPLANAR) return false;
  // Coplanar: they overlap iff the third corners are on the same side of st.
  return CGAL::coplanar_orientation(s, t, A[oa], B[ob]) == CGAL::POSITIVE;
}

}  // namespace shellmaps
