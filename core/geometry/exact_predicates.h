#pragma once
// Exact geometric predicates on double coordinates (spec §5): the sign of orient3d
// and closed-triangle intersection, decided exactly (CGAL's filtered
// Exact_predicates_inexact_constructions_kernel behind this header; no epsilon).
// Combinatorial sharing (the same vertex id in two triangles) is handled by
// triangles_intersect_improperly, which ignores the contact a mesh is meant to have.
#include <array>

#include <Eigen/Core>

namespace shellmaps {

// Sign of det[b - a, c - a, d - a] (six times the signed volume of tet abcd):
// +1 when d lies on the side of plane abc its right-hand-rule normal points away
// from (abcd positively oriented), -1 on the other side, 0 exactly coplanar.
int orient3d(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
             const Eigen::Vector3d& d);

// True when the three points are exactly collinear (a zero-area triangle, including
// coincident points).
bool collinear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);

// True when the closed triangles (a0, a1, a2) and (b0, b1, b2) have a common point:
// crossing, touching at a vertex or an edge, and coplanar overlap all count. Zero-area
// (collinear) triangles are treated as the segment or point they are.
bool triangles_intersect(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const Eigen::Vector3d& a2,
                         const Eigen::Vector3d& b0, const Eigen::Vector3d& b1, const Eigen::Vector3d& b2);

// How two triangles of one mesh relate through their vertex ids.
enum class TriangleSharing { None, Vertex, Edge, Same };

// Sharing of vertex-id triples ia, ib (number of common ids: 0, 1, 2, 3).
TriangleSharing triangle_sharing(const std::array<int, 3>& ia, const std::array<int, 3>& ib);

// True when two triangles of one mesh (corner positions pa, pb, vertex ids ia, ib)
// meet anywhere other than the vertices/edge they share by id:
//  - no shared id: any common point (triangles_intersect);
//  - one shared id s: they meet at a point other than s, which holds exactly when the
//    edge opposite s in one triangle meets the other triangle;
//  - a shared edge st: they are coplanar and their third corners lie on the same side
//    of st (overlap); non-coplanar triangles meet in st only;
//  - the same three ids: always true (a duplicated face).
// A zero-area triangle that shares an id returns false here: callers report it as a
// degenerate face on its own (its contact with its neighbours is not decidable this way).
bool triangles_intersect_improperly(const std::array<Eigen::Vector3d, 3>& pa, const std::array<int, 3>& ia,
                                    const std::array<Eigen::Vector3d, 3>& pb, const std::array<int, 3>& ib);

}  // namespace shellmaps
