#include "core/texture/chart_packing.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/min_area_rectangle.h"

namespace shellmaps {

namespace {

Eigen::Vector2d place(const ChartPlacement& p, const Eigen::Vector2d& uv) {
  const double c = std::cos(p.angle), s = std::sin(p.angle);
  Eigen::Vector2d q(p.scale * (c * uv[0] + s * uv[1]), p.scale * (-s * uv[0] + c * uv[1]));  // rotate by -angle
  if (p.turn) q = Eigen::Vector2d(q[1], -q[0]);  // a quarter turn, clockwise (orientation kept)
  return q;
}

// Skyline packing (bottom-left, best fit) of the boxes, in `order`, in a square of side L
// with gutter g around and between boxes; each box goes where its top is lowest, upright or
// turned a quarter. Returns false when a box does not fit.
bool skyline_pack(std::vector<ChartPlacement>& pl, const std::vector<int>& order, double L, double g) {
  struct Segment {
    double x, y, w;
  };
  std::vector<Segment> sky{{g, g, L - g}};  // boxes are inflated by g on their right and top
  for (int i : order) {
    ChartPlacement& p = pl[i];
    double best_top = INFINITY, best_x = 0;
    size_t best_seg = 0;
    bool best_turn = false;
    for (int t = 0; t < 2; ++t) {
      const double W = (t ? p.h : p.w) + g, H = (t ? p.w : p.h) + g;
      for (size_t s = 0; s < sky.size(); ++s) {
        const double x = sky[s].x;
        if (x + W > L + 1e-12 * L) break;
        double y = 0;
        for (size_t k = s; k < sky.size() && sky[k].x < x + W; ++k) y = std::max(y, sky[k].y);
        if (y + H > L + 1e-12 * L) continue;
        if (y + H < best_top || (y + H == best_top && x < best_x)) {
          best_top = y + H;
          best_x = x;
          best_seg = s;
          best_turn = t == 1;
        }
      }
    }
    if (!std::isfinite(best_top)) return false;
    p.turn = best_turn;
    const double W = p.width() + g, H = p.height() + g;
    const double y = best_top - H;
    p.offset = Eigen::Vector2d(best_x, y);
    // Replace the skyline over [x, x + W) by one segment at y + H.
    std::vector<Segment> next;
    next.reserve(sky.size() + 2);
    for (size_t k = 0; k < sky.size(); ++k) {
      const double a = sky[k].x, b = sky[k].x + sky[k].w;
      if (b <= best_x || a >= best_x + W) {
        next.push_back(sky[k]);
        continue;
      }
      if (a < best_x) next.push_back({a, sky[k].y, best_x - a});
      if (k == best_seg || (a <= best_x && b > best_x)) next.push_back({best_x, best_top, W});
      if (b > best_x + W) next.push_back({best_x + W, sky[k].y, b - (best_x + W)});
    }
    // Merge neighbours at the same height.
    sky.clear();
    for (const auto& sg : next)
      if (!sky.empty() && sky.back().y == sg.y && sky.back().x + sky.back().w == sg.x) sky.back().w += sg.w;
      else sky.push_back(sg);
  }
  return true;
}

// Scale, rotation and both boxes (upright and quarter-turned) of one chart.
ChartPlacement chart_box(const FlatChart& c, bool rotate_charts) {
  ChartPlacement p;
  p.scale = std::sqrt(c.area_3d / c.area_2d);
  std::vector<Eigen::Vector2d> pts(static_cast<size_t>(c.uv.rows()));
  for (int v = 0; v < c.uv.rows(); ++v) pts[v] = c.uv.row(v).transpose();
  p.angle = rotate_charts ? min_area_rectangle_angle(pts) : 0.0;
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const auto& q0 : pts) {
    const Eigen::Vector2d q = place(p, q0);
    x0 = std::min(x0, q[0]);
    x1 = std::max(x1, q[0]);
    y0 = std::min(y0, q[1]);
    y1 = std::max(y1, q[1]);
  }
  p.min_of[0] = Eigen::Vector2d(x0, y0);
  p.w = x1 - x0;
  p.h = y1 - y0;
  p.turn = true;  // the quarter-turned box, from the same transform as the output
  x0 = y0 = INFINITY;
  for (const auto& q0 : pts) {
    const Eigen::Vector2d q = place(p, q0);
    x0 = std::min(x0, q[0]);
    y0 = std::min(y0, q[1]);
  }
  p.min_of[1] = Eigen::Vector2d(x0, y0);
  p.turn = false;
  return p;
}

}  // namespace

ChartPacking pack_charts(const std::vector<FlatChart>& charts, bool rotate_charts, double gutter) {
  const int C = static_cast<int>(charts.size());
  ChartPacking out;
  std::vector<ChartPlacement>& pl = out.placements;
  pl.resize(static_cast<size_t>(C));
  double box_area = 0;
  for (int i = 0; i < C; ++i) {
    pl[i] = chart_box(charts[i], rotate_charts);
    box_area += pl[i].w * pl[i].h;
    out.uv_area += pl[i].scale * pl[i].scale * charts[i].area_2d;
  }
  // Three orders (longest side, area, shortest side; all decreasing); for each, the smallest
  // square side L that holds the skyline by bisection (the gutter scales with L); the best wins.
  std::vector<std::vector<int>> orders(3, std::vector<int>(static_cast<size_t>(C)));
  for (auto& o : orders)
    for (int i = 0; i < C; ++i) o[i] = i;
  auto sort_by = [&](std::vector<int>& o, auto key) {
    std::sort(o.begin(), o.end(), [&](int a, int b) { return key(a) != key(b) ? key(a) > key(b) : a < b; });
  };
  sort_by(orders[0], [&](int i) { return std::max(pl[i].w, pl[i].h); });
  sort_by(orders[1], [&](int i) { return pl[i].w * pl[i].h; });
  sort_by(orders[2], [&](int i) { return std::min(pl[i].w, pl[i].h); });
  double L = INFINITY;
  size_t best_order = 0;
  for (size_t k = 0; k < orders.size(); ++k) {
    auto fits = [&](double side) { return skyline_pack(pl, orders[k], side, gutter * side); };
    double lo = std::sqrt(box_area), hi = std::max(lo, 1e-300);
    int grow = 0;
    while (!fits(hi) && grow < 200) {
      hi *= 1.5;
      ++grow;
    }
    if (grow == 200) continue;
    for (int it = 0; it < 40 && hi - lo > 1e-6 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      (fits(mid) ? hi : lo) = mid;
    }
    if (hi < L) {
      L = hi;
      best_order = k;
    }
  }
  if (!std::isfinite(L)) return out;
  skyline_pack(pl, orders[best_order], L, gutter * L);
  out.side = L;
  return out;
}

Eigen::Vector2d packed_uv(const ChartPlacement& p, double side, const Eigen::Vector2d& uv) {
  const Eigen::Vector2d q = place(p, uv) - p.min_of[p.turn ? 1 : 0] + p.offset;
  return Eigen::Vector2d(std::clamp(q[0] / side, 0.0, 1.0), std::clamp(q[1] / side, 0.0, 1.0));
}

}  // namespace shellmaps
