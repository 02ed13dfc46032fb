#pragma once
// Snapping a UV atlas toward a seamless one (spec §10): seam transitions that are symmetries of
// the tiling by squares of side S (core/texture/seam_residual.h), so the tile pattern continues
// across seams. Each chart is moved rigidly and all are scaled by one factor, which leaves every
// chart's distortion as it was (up to that scale): chart rotations are synchronized over the
// chart graph (a spanning tree, each rotation the length-weighted circular mean mod 90 degrees
// of what its seams with the parent ask), one rotation per connected component aligns the
// charts' own periods (seams of a chart with itself, as on a cut cylinder) with the axes, the
// scale makes the longest such period a whole number of tiles, chart translations are solved
// down the same tree so each tree seam becomes a symmetry, and every chart is then shifted by
// whole tiles into its own cell of a shelf layout (no overlaps). Seams off the tree and seams
// of charts whose corners do not add up (cones) keep a residual, which is measured.
#include "core/base/eigen_types.h"
#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"
#include "core/texture/seam_residual.h"

namespace shellmaps {

struct SeamlessAtlas {
  Status status;
  MatrixX6d uv;          // the new per-corner UVs (UV units: tiles of side `tile`)
  int charts = 0;
  double scale = 1;      // the one scale applied to every chart
  SeamResidual before, after;  // seam residuals in tile units, of the input UVs and of uv
};

// `mesh` must carry per-corner UVs; tile > 0 is the tile side of the later map (--tile-size).
// Fails (InvalidArgument) without UVs or with a bad tile size.
SeamlessAtlas seamless_atlas(const TriMesh& mesh, double tile);

}  // namespace shellmaps
