// The texture atlas driver: option checks, initial charts, flattening with validity splits,
// stretch splits worst first (Iso-charts), packing (core/texture/chart_packing.h), the UVs.
#include "core/texture/texture_atlas.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <string>
#include <utility>
#include <vector>

#include "core/base/stopwatch.h"
#include "core/stretch/chart_stretch.h"
#include "core/texture/chart_packing.h"
#include "core/texture/chart_segmentation.h"
#include "core/texture/flat_chart.h"

namespace shellmaps {

namespace {

Status check_options(const TextureAtlasOptions& options) {
  if (!(options.max_stretch >= 1.0))
    return Status::Error(StatusCode::InvalidArgument,
                         "max stretch must be >= 1 (normalized 2D L2), got " + std::to_string(options.max_stretch));
  if (options.max_charts < 0)
    return Status::Error(StatusCode::InvalidArgument,
                         "max charts must be >= 0 (0: no limit), got " + std::to_string(options.max_charts));
  if (!(options.gutter >= 0 && options.gutter < 0.1))
    return Status::Error(StatusCode::InvalidArgument,
                         "gutter must be in [0, 0.1) of the square's side, got " + std::to_string(options.gutter));
  return Status::Success();
}

// Flattens face sets into valid charts: a set LSCM folds is split (core/texture/chart_segmentation.h)
// into disk charts that are flattened in turn.
class ChartFlattener {
 public:
  ChartFlattener(const TriMesh& mesh, const Progress& progress, TextureAtlas& out)
      : mesh_(mesh), adj_(face_adjacency(mesh)), progress_(progress), out_(out) {}

  // Splits the faces into disk charts, appended to `to`.
  void split_into(const std::vector<int>& faces, std::vector<std::vector<int>>& to) const {
    for (auto& part : split_chart(mesh_, adj_, faces))
      if (!part.empty()) make_disk_charts(mesh_, adj_, part, to);
  }

  // Flattens every face set of `work`, splitting those that do not flatten validly, and hands
  // each valid chart to `accept`; false (out.status set) on abort or a face that cannot flatten.
  template <class Accept>
  bool flatten_all(std::vector<std::vector<int>>& work, const Accept& accept) {
    while (!work.empty()) {
      if (progress_.should_abort()) {
        out_.status = Status::Error(StatusCode::Aborted, "texture atlas aborted");
        return false;
      }
      std::vector<int> faces = std::move(work.back());
      work.pop_back();
      FlatChart c = flatten_chart(mesh_, std::move(faces));
      if (!c.valid && c.faces.size() > 1) {
        ++out_.validity_splits;
        split_into(c.faces, work);
        continue;
      }
      if (!c.valid) {
        out_.status = Status::Error(StatusCode::NumericalFailure,
                                    "texture atlas: face " + std::to_string(c.faces[0]) + " could not be flattened");
        out_.status.at_face(c.faces[0]);
        return false;
      }
      accept(std::move(c));
    }
    return true;
  }

 private:
  const TriMesh& mesh_;
  const MatrixX3i adj_;
  const Progress& progress_;
  TextureAtlas& out_;
};

// Splits for stretch, worst chart first (Iso-charts), while the chart budget allows; returns
// false (out.status set) on abort or a chart that cannot flatten. charts keeps the live ones.
bool split_for_stretch(ChartFlattener& flattener, const TextureAtlasOptions& options, const Progress& progress,
                       std::vector<FlatChart>& charts, TextureAtlas& out) {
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
      return false;
    }
    heap.pop();
    alive[i] = 0;
    --live;
    ++out.stretch_splits;
    std::vector<std::vector<int>> work;
    flattener.split_into(charts[i].faces, work);
    if (!flattener.flatten_all(work, [&](FlatChart&& c) {
          charts.push_back(std::move(c));
          alive.push_back(1);
          ++live;
          heap.push(static_cast<int>(charts.size()) - 1);
        }))
      return false;
  }
  std::vector<FlatChart> kept;
  for (size_t i = 0; i < charts.size(); ++i)
    if (alive[i]) kept.push_back(std::move(charts[i]));
  charts = std::move(kept);
  return true;
}

// The packed per-corner UVs, face charts and the atlas' stretch figures.
void write_atlas(const TriMesh& mesh, const std::vector<FlatChart>& charts, const ChartPacking& packing,
                 TextureAtlas& out) {
  const int C = static_cast<int>(charts.size());
  out.charts = C;
  out.uv.resize(mesh.num_faces(), 6);
  out.face_chart.resize(mesh.num_faces());
  for (int i = 0; i < C; ++i) {
    const FlatChart& c = charts[i];
    out.mirrored_charts += c.mirrored ? 1 : 0;
    out.max_chart_l2 = std::max(out.max_chart_l2, c.l2);
    std::vector<Eigen::Vector2d> vuv(static_cast<size_t>(c.uv.rows()));
    for (int v = 0; v < c.uv.rows(); ++v)
      vuv[v] = packed_uv(packing.placements[i], packing.side, c.uv.row(v).transpose());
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
  out.packing_efficiency = packing.uv_area / (packing.side * packing.side);
  TriMesh textured;
  textured.V = mesh.V;
  textured.F = mesh.F;
  textured.UV = out.uv;
  const ChartStretch s = compute_chart_stretch(textured);
  out.l2_stretch_2d = s.l2;
  out.linf_stretch_2d = s.linf;
}

}  // namespace

TextureAtlas compute_texture_atlas(const TriMesh& mesh, const TextureAtlasOptions& options, const Progress& progress) {
  const auto t0 = SteadyClock::now();
  TextureAtlas out;
  out.status = check_options(options);
  if (!out.status.ok()) return out;
  ChartSegmentationOptions so;
  so.max_normal_deviation_deg = options.max_normal_deviation_deg;
  const ChartSegmentation seg = segment_charts(mesh, so);
  if (!seg.status.ok()) {
    out.status = seg.status;
    return out;
  }
  progress(0.1, "charts");
  ChartFlattener flattener(mesh, progress, out);
  std::vector<std::vector<int>> pending(static_cast<size_t>(seg.count));
  for (int f = 0; f < mesh.num_faces(); ++f) pending[seg.face_chart[f]].push_back(f);

  // Flatten every chart; split the ones LSCM folds until all are valid.
  std::vector<FlatChart> charts;
  const size_t total_faces = static_cast<size_t>(mesh.num_faces());
  size_t flattened_faces = 0;
  if (!flattener.flatten_all(pending, [&](FlatChart&& c) {
        flattened_faces += c.faces.size();
        progress(0.1 + 0.4 * static_cast<double>(flattened_faces) / static_cast<double>(total_faces),
                 "flattening charts");
        charts.push_back(std::move(c));
      }))
    return out;
  if (!split_for_stretch(flattener, options, progress, charts, out)) return out;
  progress(0.6, "packing");

  const ChartPacking packing = pack_charts(charts, options.rotate_charts, options.gutter);
  if (!std::isfinite(packing.side)) {
    out.status = Status::Error(StatusCode::InvalidArgument, std::to_string(charts.size()) +
                                                                " charts do not fit in the unit square with a gutter of " +
                                                                std::to_string(options.gutter) + "; lower the gutter");
    return out;
  }
  write_atlas(mesh, charts, packing, out);
  progress(1.0, "atlas");
  out.time_s = seconds_since(t0);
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
