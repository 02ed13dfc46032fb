// Packing charts (core/texture/chart_packing.h), checked from the placed boxes alone: every
// chart inside the unit square with the gutter at the border, no two boxes closer than the
// gutter, the common texel density (packed area / surface area the same for every chart), and
// a gutter too wide for the number of charts reported as no fit.
#include "core/texture/chart_packing.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

using namespace shellmaps;

namespace {

// A flat chart that is a w x h rectangle of 4 vertices (uv in LSCM units), with surface area s.
FlatChart rectangle_chart(double w, double h, double s) {
  FlatChart c;
  c.uv.resize(4, 2);
  c.uv << 0, 0, w, 0, w, h, 0, h;
  c.area_2d = w * h;
  c.area_3d = s;
  c.valid = true;
  return c;
}

struct Box {
  double x0, y0, x1, y1;
};

Box packed_box(const ChartPacking& p, const FlatChart& c, int i) {
  Box b{INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (int v = 0; v < c.uv.rows(); ++v) {
    const Eigen::Vector2d q = packed_uv(p.placements[i], p.side, c.uv.row(v).transpose());
    b.x0 = std::min(b.x0, q[0]);
    b.y0 = std::min(b.y0, q[1]);
    b.x1 = std::max(b.x1, q[0]);
    b.y1 = std::max(b.y1, q[1]);
  }
  return b;
}

}  // namespace

TEST(ChartPacking, BoxesAreInsideApartByTheGutterAndAtOneDensity) {
  std::vector<FlatChart> charts;
  for (int i = 0; i < 12; ++i) charts.push_back(rectangle_chart(1.0 + 0.3 * (i % 4), 0.5 + 0.2 * (i % 3), 0.4 + 0.1 * i));
  const double gutter = 1.0 / 64;
  for (bool rotate : {false, true}) {
    const ChartPacking p = pack_charts(charts, rotate, gutter);
    ASSERT_TRUE(std::isfinite(p.side));
    std::vector<Box> boxes;
    double area = 0, surface = 0;
    for (int i = 0; i < static_cast<int>(charts.size()); ++i) {
      const Box b = packed_box(p, charts[i], i);
      EXPECT_GE(b.x0, gutter * (1 - 1e-9));
      EXPECT_GE(b.y0, gutter * (1 - 1e-9));
      EXPECT_LE(b.x1, 1 - gutter * (1 - 1e-9));
      EXPECT_LE(b.y1, 1 - gutter * (1 - 1e-9));
      // One texel density: the packed rectangle's area over the chart's surface area.
      const double a = (b.x1 - b.x0) * (b.y1 - b.y0);
      EXPECT_NEAR(a / charts[i].area_3d, 1.0 / (p.side * p.side), 1e-9 / (p.side * p.side)) << i;
      area += a;
      surface += charts[i].area_3d;
      boxes.push_back(b);
    }
    EXPECT_NEAR(p.uv_area, surface, 1e-12 * surface);  // scaled UV area = surface area
    EXPECT_NEAR(area, surface / (p.side * p.side), 1e-9);
    for (size_t i = 0; i < boxes.size(); ++i)
      for (size_t j = i + 1; j < boxes.size(); ++j) {
        const Box &a = boxes[i], &b = boxes[j];
        const double gap = std::max({b.x0 - a.x1, a.x0 - b.x1, b.y0 - a.y1, a.y0 - b.y1});
        EXPECT_GE(gap, gutter * (1 - 1e-9)) << i << " " << j;
      }
  }
}

TEST(ChartPacking, AGutterTooWideForTheChartsIsNoFit) {
  // A gutter of half the side leaves no room for a box of any size, at any scale.
  const std::vector<FlatChart> charts(2, rectangle_chart(1, 1, 1));
  EXPECT_FALSE(std::isfinite(pack_charts(charts, false, 0.5).side));
  EXPECT_TRUE(std::isfinite(pack_charts(charts, false, 0.05).side));
}
