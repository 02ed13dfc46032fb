#pragma once
// Packing the flattened charts of a texture atlas into one square (spec §1 texture space):
// every chart scaled to a common texel density (its UV area = its surface area), turned to its
// minimal-area box (core/geometry/min_area_rectangle.h), and the boxes placed by skyline packing
// (bottom-left, best fit, upright or a quarter turn) with a gutter around and between them, in
// the smallest square found by bisection over three box orders. Used by core/texture/texture_atlas.h.
#include <vector>

#include <Eigen/Core>

#include "core/texture/flat_chart.h"

namespace shellmaps {

// Where one chart goes: its rotation, scale and box corner in the packed square.
struct ChartPlacement {
  double angle = 0;     // rotation before packing
  bool turn = false;    // a further quarter turn, chosen by the packer (orientation kept)
  double scale = 1;     // to the common texel density
  Eigen::Vector2d min_of[2];  // box corner after rotation, without / with the quarter turn
  double w = 0, h = 0;  // box size without the quarter turn (with it: h x w)
  Eigen::Vector2d offset{0, 0};  // box corner in the packed square (before dividing by its side)
  double width() const { return turn ? h : w; }
  double height() const { return turn ? w : h; }
};

struct ChartPacking {
  std::vector<ChartPlacement> placements;  // per chart
  double side = INFINITY;  // side L of the packed square, in scaled chart units (+inf: no fit)
  double uv_area = 0;      // sum of the scaled charts' UV areas
};

// Packs the charts (their uv, area_3d, area_2d) with a gutter of `gutter` times the square's
// side; rotate_charts turns each chart to its minimal-area box first. side is +inf when the
// boxes fit in no square (a gutter too wide for their number).
ChartPacking pack_charts(const std::vector<FlatChart>& charts, bool rotate_charts, double gutter);

// A chart vertex's local (u, v) in the unit square of the packing (clamped to [0, 1]^2).
Eigen::Vector2d packed_uv(const ChartPlacement& p, double side, const Eigen::Vector2d& uv);

}  // namespace shellmaps
