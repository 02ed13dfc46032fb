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
// With `solve` (the default) the UVs are re-solved so that every seam transition is a tiling
// symmetry up to round-off (core/texture/seamless_solve.h), at the price of some distortion,
// before the packing. The seams' quarter turns, and so the cones, follow a cross field
// (core/texture/field_cones.h): every chart turned to follow the field, cut through the field's
// singularities inside it, each seam's turn the field's matching across it. The fields of the
// surface as it is and smoothed at 0.5, 1 and 2 times cone_spacing tiles are tried (each
// smoothing removes the cones of details smaller than it) and the flip-free re-solve of least
// 2D L2 stretch kept; re-solves that flip UV triangles are untangled with their whole-tile
// translations held (core/texture/seamless_untangle.h; the fewest cones first, those with more
// cones than a flip-free one not at all). Where all still flip, the turns of the rigid layout are
// tried too. If both flip (also after a second, one-at-a-time rounding where that is affordable)
// the rigid layout is kept and `warning` says so.
#include <string>

#include "core/base/eigen_types.h"
#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"
#include "core/texture/seam_residual.h"
#include "core/texture/seamless_solve.h"

namespace shellmaps {

struct SeamlessOptions {
  bool solve = true;             // re-solve the UVs with the seam constraints (false: rigid moves only)
  double rounding_batch = 0.125; // share of the free translations rounded per re-solve
  int retry_translations = 400;  // on flips, round one at a time again when at most this many
  bool cross_field = true;       // the seam turns from a cross field (false: from the rigid layout)
  // Details of the surface smaller than this many tiles place no cones: the cross field may be
  // taken on the surface smoothed at that length (core/texture/field_cones.h's cone_field).
  double cone_spacing = 1.5;
  int cone_attempts = 4;         // cross fields tried at most (the fewest singularities first)
};

struct SeamlessAtlas {
  Status status;
  MatrixX6d uv;          // the new per-corner UVs (UV units: tiles of side `tile`)
  int charts = 0;
  double scale = 1;      // the one scale applied to every chart
  SeamResidual before, after;  // seam residuals in tile units, of the input UVs and of uv
  bool solved = false;   // uv is the re-solve (false: the rigid layout)
  std::string warning;   // why the re-solve was not kept (empty when it was, or not asked for)
  SeamlessSolve solve;   // the re-solve's report (its uv moved into uv when kept, else empty);
                         // cones, flipped_faces, ... of the one kept, or of the last tried
  bool field_turns = false;     // the re-solve's turns came from the cross field (false: the rigid layout)
  int field_singularities = 0;  // singular vertices of that cross field
  int cut_vertices = 0;         // vertices inside charts the charts were cut through (field singularities)
  int cone_attempts = 0;        // cross fields tried
  double l2_stretch_before = 0, l2_stretch_after = 0;  // normalized Sander 2D L2 of the input and of uv
};

// `mesh` must carry per-corner UVs; tile > 0 is the tile side of the later map (--tile-size).
// Fails (InvalidArgument) without UVs or with a bad tile size.
SeamlessAtlas seamless_atlas(const TriMesh& mesh, double tile, const SeamlessOptions& options = {});

}  // namespace shellmaps
