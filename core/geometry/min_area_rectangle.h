#pragma once
// The minimal-area bounding rectangle of a planar point set (Freeman & Shapira 1975: one of its
// sides lies along an edge of the convex hull), used to turn texture charts before packing
// (spec §1 texture space, core/texture/chart_packing.h).
#include <vector>

#include <Eigen/Core>

namespace shellmaps {

// Convex hull of p (Andrew's monotone chain), counter-clockwise, collinear points dropped;
// fewer than three points come back sorted by (x, y).
std::vector<Eigen::Vector2d> convex_hull_2d(std::vector<Eigen::Vector2d> p);

// The angle a (radians, of one hull edge direction) such that the box of the points rotated by
// -a has the least area; 0 for fewer than two distinct points.
double min_area_rectangle_angle(const std::vector<Eigen::Vector2d>& pts);

}  // namespace shellmaps
