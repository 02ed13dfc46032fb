#pragma once
// The volumetric checkerboard of the paper's Figures 8-9: texture space cut into cubes of side
// `cell`, coloured by the parity of floor(u / cell) + floor(v / cell) + floor(w / cell). Through
// the inverse shell map (core/mapping/shell_map.h) it colours any point lying in the shell.
// Spec §8 (the shell map) and §9 (figures).
#include "core/base/eigen_types.h"
#include "core/base/status.h"

namespace shellmaps {

// Parity (0 or 1) of the checkerboard cube holding texture point p; -1 when p is not finite.
// Cubes are anchored at `origin` (a corner of cube (0, 0, 0); null = the texture-space origin);
// `cell` must be > 0 (not checked here).
int checkerboard_parity(const double p[3], double cell, const double* origin = nullptr);

// The parity of every row of P. Fails (InvalidArgument) when cell is not a positive length.
Status checkerboard(const MatrixX3d& P, double cell, Eigen::VectorXi& parity,
                    const Eigen::Vector3d& origin = Eigen::Vector3d::Zero());

}  // namespace shellmaps
