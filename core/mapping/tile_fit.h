#pragma once
// Fitting a tile into the unit tile (spec §8): a geometric texture is a mesh over [0,1]^2 x [0,1],
// but tiles as users have them (a model in its own units) are not. Box scales each axis of the
// tile's bounding box onto [0, 1]; Uniform scales all axes by one factor (the largest extent
// becomes 1, proportions kept) and centres the tile in the unit box; None leaves it as it is.
// A flat axis (zero extent) keeps its value when that lies in [0, 1] (a flat tile at a chosen
// height stays there), else it is placed at 0.5.
#include <string>

#include "core/base/eigen_types.h"

namespace shellmaps {

enum class TileFit { None = 0, Box = 1, Uniform = 2 };

// "none" | "box" | "uniform"; false on anything else.
bool parse_tile_fit(const std::string& s, TileFit& fit);
const char* to_string(TileFit fit);

// V (n x 3, finite) fitted into [0,1]^3 as `fit` says; an empty V is returned unchanged.
MatrixX3d fit_tile(const MatrixX3d& V, TileFit fit);

// True when every row of V lies in [0,1]^3 (within tol).
bool in_unit_box(const MatrixX3d& V, double tol = 1e-9);

}  // namespace shellmaps
