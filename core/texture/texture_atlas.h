#pragma once
// A texture atlas for any mesh (spec §1 texture space; the Iso-charts step of the paper, after
// UVAtlas): disk charts (core/texture/chart_segmentation.h) each flattened by LSCM, charts split
// until their normalized 2D L2 stretch (Sander 2001, core/stretch/chart_stretch.h) meets a bound,
// then scaled to one texel density and packed into [0, 1]^2 with a gutter (skyline packing of the charts' boxes).
#include "core/base/eigen_types.h"
#include "core/base/progress.h"
#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

struct TextureAtlasOptions {
  double max_stretch = 1.15;  // bound on each chart's normalized 2D L2 stretch (>= 1)
  int max_charts = 0;         // stop splitting for stretch at this many charts (0: no limit)
  double max_normal_deviation_deg = 50.0;  // region growing threshold of the initial charts
  double gutter = 1.0 / 512;  // gap between chart boxes and at the border, fraction of the square's side
  bool rotate_charts = true;  // rotate each chart to its minimal-area bounding box before packing
};

struct TextureAtlas {
  Status status;
  MatrixX6d uv;                // per-corner UVs in [0, 1]^2 (the layout of TriMesh::UV)
  Eigen::VectorXi face_chart;  // per face: its chart, 0..charts-1
  int charts = 0;
  int stretch_splits = 0;      // charts split because their stretch exceeded max_stretch
  int validity_splits = 0;     // charts split because LSCM folded them (flipped or overlapping UVs)
  int mirrored_charts = 0;     // charts mirrored to positive orientation
  double l2_stretch_2d = 0;    // normalized Sander L2 of the whole atlas
  double linf_stretch_2d = 0;  // normalized Sander Linf of the whole atlas
  double max_chart_l2 = 0;     // the largest per-chart normalized L2
  double packing_efficiency = 0;  // sum of chart UV areas / area of the unit square
  double time_s = 0;           // wall time of compute_texture_atlas
};

// Builds the atlas of a manifold, oriented mesh (closed or open, any genus; checked with
// validate_for_shell). Charts whose LSCM map has flipped or self-overlapping triangles are
// always split; charts over max_stretch are split, worst first, while fewer than max_charts.
// Every chart keeps a positive orientation; positions stay shared, UVs are per corner (seams).
// Fails with InvalidArgument (bad option), InvalidMesh (naming the element) or Aborted.
TextureAtlas compute_texture_atlas(const TriMesh& mesh, const TextureAtlasOptions& options = {},
                                   const Progress& progress = {});

// The mesh with its UVs replaced by the atlas' (mesh.UV = atlas.uv), or the status' error.
Status apply_texture_atlas(TriMesh& mesh, const TextureAtlasOptions& options = {}, TextureAtlas* result = nullptr);

}  // namespace shellmaps
