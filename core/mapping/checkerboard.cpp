// Volumetric checkerboard of texture coordinates (the paper's Figures 8-9).
#include "core/mapping/checkerboard.h"

#include <cmath>
#include <string>

namespace shellmaps {

int checkerboard_parity(const double p[3], double cell, const double* origin) {
  long long sum = 0;
  for (int k = 0; k < 3; ++k) {
    const double c = std::floor((p[k] - (origin ? origin[k] : 0.0)) / cell);
    if (!std::isfinite(c) || std::abs(c) > 1e15) return -1;
    sum += static_cast<long long>(c);
  }
  return static_cast<int>(((sum % 2) + 2) % 2);
}

Status checkerboard(const MatrixX3d& P, double cell, Eigen::VectorXi& parity, const Eigen::Vector3d& origin) {
  if (!(cell > 0) || !std::isfinite(cell)) {
    parity.resize(0);
    return Status::Error(StatusCode::InvalidArgument,
                         "checkerboard cell size must be a positive length, got " + std::to_string(cell));
  }
  parity.resize(P.rows());
  for (Eigen::Index i = 0; i < P.rows(); ++i) parity[i] = checkerboard_parity(&P(i, 0), cell, origin.data());
  return Status::Success();
}

}  // namespace shellmaps
