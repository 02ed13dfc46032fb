#include "core/texture/texture_atlas.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <queue>
#include <string>
#include <utility>
#include <vector>

#include "core/texture/chart_segmentation.h"
#include "core/stretch/chart_stretch.h"
#include "core/texture/lscm.h"
#include "core/mesh/mesh_checks.h"
#include "core/mesh/uv_overlaps.h"

namespace shellmaps {

namespace {

// One chart flattened on its own (local UV units: those of LSCM, about the 3D ones).
struct FlatChart {
  std::vector<int> faces;          // ids into the mesh
  std::vector<int> global_vertex;  // sub-mesh vertex -> mesh vertex
  MatrixX3i local_F;               // faces over sub-mesh vertices
  Eigen::MatrixXd uv;              // sub-mesh vertex -> (u, v)
  double l2 = 0;                   // normalized 2D L2 stretch of the chart
  double area_3d = 0, area_2d = 0;
  bool valid = false;              // LSCM succeeded with no flipped or overlapping triangle
  bool mirrored = false;
};

FlatChart flatten(const TriMesh& mesh, std::vector<int> faces) {
  FlatChart c;
  c.faces = std::move(faces);
  TriMesh sub = chart_submesh(mesh, c.faces, &c.global_vertex);
  c.local_F = sub.F;
  const LSCMResult r = lscm(sub);
  if (!r.status.ok()) return c;
  c.uv = r.vertex_uv;
  sub.UV = r.uv;
  ChartStretch s = compute_chart_stretch(sub);
  double signed_area = s.area_2d.sum();
  if (signed_area < 0) {  // a mirrored chart: flip u so it turns the way its faces do
    c.uv.col(0) *= -1.0;
    for (int f = 0; f < sub.num_faces(); ++f)
      for (int k = 0; k < 3; ++k) sub.UV(f, 2 * k) *= -1.0;
    s = compute_chart_stretch(sub);
    c.mirrored = true;
  }
  c.area_3d = s.area_3d.sum();
  c.area_2d = s.area_2d.sum();
  c.l2 = s.l2;
  c.valid = s.flipped == 0 && std::isfinite(s.l2) && c.area_2d > 0 && find_uv_overlaps(sub, 1).pairs.empty();
  return c;
}

struct Placement {
  double angle = 0;     // rotation before packing
  bool turn = false;    // a further quarter turn, chosen by the packer (orientation kept)
  double scale = 1;     // to the common texel density
  Eigen::Vector2d min_of[2];  // box corner after rotation, without / with the quarter turn
  double w = 0, h = 0;  // box size without the quarter turn (with it: h x w)
  Eigen::Vector2d offset{0, 0};  // box corner in the packed square (before dividing by its side)
  double width() const { return turn ? h : w; }
  double height() const { return turn ? w : h; }
};

Eigen::Vector2d place(const Placement& p, const Eigen::Vector2d& uv) {
  const double c = std::cos(p.angle), s = std::sin(p.angle);
  Eigen::Vector2d q(p.scale * (c * uv[0] + s * uv[1]), p.scale * (-s * uv[0] + c * uv[1]));  // rotate by -angle
  if (p.turn) q = Eigen::Vector2d(q[1], -q[0]);  // a quarter turn, clockwise (orientation kept)
  return q;
}

double cross2(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// Convex hull (Andrew's monotone chain), counter-clockwise.
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a[0] != b[0] ? a[0] < b[0] : a[1] < b[1]; });
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross2(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross2(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

// The rotation of a chart's minimal-area bounding box: one of its hull's edge directions.
double minimal_box_angle(const std::vector<Eigen::Vector2d>& pts) {
  const auto hull = convex_hull(pts);
  double best_area = INFINITY, best = 0;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d e = hull[(i + 1) % hull.size()] - hull[i];
    if (!(e.norm() > 0)) continue;
    const double a = std::atan2(e[1], e[0]), c = std::cos(a), s = std::sin(a);
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (const auto& q : hull) {
      const double x = c * q[0] + s * q[1], y = -s * q[0] + c * q[1];
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
    const double area = (x1 - x0) * (y1 - y0);
    if (area < best_area) {
      best_area = area;
      best = a;
    }
  }
  return best;
}

// Skyline packing (bottom-left, best fit) of the boxes, in `order`, in a square of side L
// with gutter g around and between boxes; each box goes where its top is lowest, upright or
// turned a quarter. Returns false when a box does not fit.
bool skyline_pack(std::vector<Placement>& pl, const std::vector<int>& order, double L, double g) {
  struct Segment {
    double x, y, w;
  };
  std::vector<Segment> sky{{g, g, L - g}};  // boxes are inflated by g on their right and top
  for (int i : order) {
    Placement& p = pl[i];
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

}  // namespace

TextureAtlas compute_texture_atlas(const TriMesh& mesh, const TextureAtlasOptions& options, const Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  TextureAtlas out;
  if (!(options.max_stretch >= 1.0)) {
    out.status = Status::Error(StatusCode::InvalidArgument,
                               "max stretch must be >= 1 (normalized 2D L2), got " + std::to_string(options.max_stretch));
    return out;
  }
  if (options.max_charts < 0) {
    out.status = Status::Error(StatusCode::InvalidArgument,
                               "max charts must be >= 0 (0: no limit), got " + std::to_string(options.max_charts));
    return out;
  }
  if (!(options.gutter >= 0 && options.gutter < 0.1)) {
    out.status = Status::Error(StatusCode::InvalidArgument,
                               "gutter must be in [0, 0.1) of the square's side, got " + std::to_string(options.gutter));
    return out;
  }
  ChartSegmentationOptions so;
  so.max_normal_deviation_deg = options.max_normal_deviation_deg;
  const ChartSegmentation seg = segment_charts(mesh, so);
  if (!seg.status.ok()) {
    out.status = seg.status;
    return out;
  }
  progress(0.1, "charts");
  const MatrixX3i adj = face_adjacency(mesh);
  std::vector<std::vector<int>> initial(static_cast<size_t>(seg.count));
  for (int f = 0; f < mesh.num_faces(); ++f) initial[seg.face_chart[f]].push_back(f);

  // Flatten every chart; split the ones LSCM folds until all are valid.
  std::vector<FlatChart> charts;
  std::vector<std::vector<int>> pending = std::move(initial);
  const size_t total_faces = static_cast<size_t>(mesh.num_faces());
  size_t flattened_faces = 0;
  auto split_into = [&](const std::vector<int>& faces, std::vector<std::vector<int>>& to) {
    for (auto& part : split_chart(mesh, adj, faces))
      if (!part.empty()) make_disk_charts(mesh, adj, part, to);
  };
  // Flattens every face set of `work`, splitting those that do not flatten validly, and hands
  // each valid chart to `accept`; false (out.status set) on abort or a face that cannot flatten.
  auto flatten_all = [&](std::vector<std::vector<int>>& work, const auto& accept) {
    while (!work.empty()) {
      if (progress.should_abort()) {
        out.status = Status::Error(StatusCode::Aborted, "texture atlas aborted");
        return false;
      }
      std::vector<int> faces = std::move(work.back());
      work.pop_back();
      FlatChart c = flatten(mesh, std::move(faces));
      if (!c.valid && c.faces.size() > 1) {
        ++out.validity_splits;
        split_into(c.faces, work);
        continue;
      }
      if (!c.valid) {
        out.status = Status::Error(StatusCode::NumericalFailure,
                                   "texture atlas: face " + std::to_string(c.faces[0]) + " could not be flattened");
        out.status.at_face(c.faces[0]);
        return false;
      }
      accept(std::move(c));
    }
    return true;
  };
  if (!flatten_all(pending, [&](FlatChart&& c) {
        flattened_faces += c.faces.size();
        progress(0.1 + 0.4 * static_cast<double>(flattened_faces) / static_cast<double>(total_faces),
                 "flattening charts");
        charts.push_back(std::move(c));
      }))
    return out;

  // Split for stretch, worst chart first (Iso-charts), while the chart budget allows.
  auto worse = [&](int a, int b) { return charts[a].l2 < charts[b].l2; };
  std::priority_queue<int, std::vector<int>, decltype(worse)> heap(worse);
  std::vector<char> alive(charts.size(), 1);
  for (size_t i = 0; i < charts.size(); ++i) heap.push(static_cast<int>(i));
  int live = static_cast<int>(charts.size());
  while (!heap.empty()) {
    const int i = heap.top();
    if (!(charts[i].l2 > options.max_stretch) || charts[i].faces.size() < 2) break;
    if (options.max_charts > 0 && live + 1 > options.max_charts) break;
    if (progress.should_abort()) {
      out.status = Status::Error(StatusCode::Aborted, "texture atlas aborted");
      return out;
    }
    heap.pop();
    alive[i] = 0;
    --live;
    ++out.stretch_splits;
    std::vector<std::vector<int>> work;
    split_into(charts[i].faces, work);
    if (!flatten_all(work, [&](FlatChart&& c) {
          charts.push_back(std::move(c));
          alive.push_back(1);
          ++live;
          heap.push(static_cast<int>(charts.size()) - 1);
        }))
      return out;
  }
  std::vector<FlatChart> kept;
  for (size_t i = 0; i < charts.size(); ++i)
    if (alive[i]) kept.push_back(std::move(charts[i]));
  charts = std::move(kept);
  progress(0.6, "packing");

  // Common texel density (each chart's UV area = its surface area), minimal boxes, skyline packing.
  const int C = static_cast<int>(charts.size());
  std::vector<Placement> pl(static_cast<size_t>(C));
  double box_area = 0, uv_area = 0;
  for (int i = 0; i < C; ++i) {
    FlatChart& c = charts[i];
    Placement& p = pl[i];
    out.mirrored_charts += c.mirrored ? 1 : 0;
    out.max_chart_l2 = std::max(out.max_chart_l2, c.l2);
    p.scale = std::sqrt(c.area_3d / c.area_2d);
    std::vector<Eigen::Vector2d> pts(static_cast<size_t>(c.uv.rows()));
    for (int v = 0; v < c.uv.rows(); ++v) pts[v] = c.uv.row(v).transpose();
    p.angle = options.rotate_charts ? minimal_box_angle(pts) : 0.0;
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
    box_area += p.w * p.h;
    uv_area += p.scale * p.scale * c.area_2d;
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
    auto fits = [&](double side) { return skyline_pack(pl, orders[k], side, options.gutter * side); };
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
  if (!std::isfinite(L)) {
    out.status = Status::Error(StatusCode::InvalidArgument, std::to_string(C) + " charts do not fit in the unit square with a gutter of " +
                                                               std::to_string(options.gutter) + "; lower the gutter");
    return out;
  }
  skyline_pack(pl, orders[best_order], L, options.gutter * L);

  out.charts = C;
  out.uv.resize(mesh.num_faces(), 6);
  out.face_chart.resize(mesh.num_faces());
  for (int i = 0; i < C; ++i) {
    const FlatChart& c = charts[i];
    const Placement& p = pl[i];
    std::vector<Eigen::Vector2d> vuv(static_cast<size_t>(c.uv.rows()));
    for (int v = 0; v < c.uv.rows(); ++v) {
      const Eigen::Vector2d q = place(p, c.uv.row(v).transpose()) - p.min_of[p.turn ? 1 : 0] + p.offset;
      vuv[v] = Eigen::Vector2d(std::clamp(q[0] / L, 0.0, 1.0), std::clamp(q[1] / L, 0.0, 1.0));
    }
    for (size_t k = 0; k < c.faces.size(); ++k) {
      const int f = c.faces[k];
      out.face_chart[f] = i;
      for (int j = 0; j < 3; ++j) {
        const Eigen::Vector2d& q = vuv[c.local_F(static_cast<Eigen::Index>(k), j)];
        out.uv(f, 2 * j) = q[0];
        out.uv(f, 2 * j + 1) = q[1];
      }
    }
  }
  out.packing_efficiency = uv_area / (L * L);
  TriMesh textured;
  textured.V = mesh.V;
  textured.F = mesh.F;
  textured.UV = out.uv;
  const ChartStretch s = compute_chart_stretch(textured);
  out.l2_stretch_2d = s.l2;
  out.linf_stretch_2d = s.linf;
  progress(1.0, "atlas");
  out.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

Status apply_texture_atlas(TriMesh& mesh, const TextureAtlasOptions& options, TextureAtlas* result) {
  TextureAtlas a = compute_texture_atlas(mesh, options);
  if (a.status.ok()) mesh.UV = a.uv;
  const Status st = a.status;
  if (result) *result = std::move(a);
  return st;
}

}  // namespace shellmaps
