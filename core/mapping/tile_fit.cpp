// Fitting a tile into the unit tile (spec §8).
#include "core/mapping/tile_fit.h"

#include <algorithm>

namespace shellmaps {

bool parse_tile_fit(const std::string& s, TileFit& fit) {
  if (s == "none") fit = TileFit::None;
  else if (s == "box") fit = TileFit::Box;
  else if (s == "uniform") fit = TileFit::Uniform;
  else return false;
  return true;
}

const char* to_string(TileFit fit) {
  switch (fit) {
    case TileFit::None: return "none";
    case TileFit::Box: return "box";
    case TileFit::Uniform: return "uniform";
  }
  return "none";
}

MatrixX3d fit_tile(const MatrixX3d& V, TileFit fit) {
  if (fit == TileFit::None || V.rows() == 0) return V;
  const Eigen::RowVector3d lo = V.colwise().minCoeff(), hi = V.colwise().maxCoeff();
  const Eigen::RowVector3d extent = hi - lo, centre = 0.5 * (lo + hi);
  Eigen::RowVector3d scale;
  if (fit == TileFit::Box) {
    for (int k = 0; k < 3; ++k) scale[k] = extent[k] > 0 ? 1.0 / extent[k] : 0.0;
  } else {
    const double largest = extent.maxCoeff();
    scale.setConstant(largest > 0 ? 1.0 / largest : 0.0);
  }
  MatrixX3d out(V.rows(), 3);
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    out.row(i) = (V.row(i) - centre).cwiseProduct(scale).array() + 0.5;
  // A flat axis keeps its value when that lies in [0, 1] (a flat tile at a chosen height).
  for (int k = 0; k < 3; ++k)
    if (!(extent[k] > 0) && lo[k] >= 0 && lo[k] <= 1) out.col(k).setConstant(lo[k]);
  return out;
}

bool in_unit_box(const MatrixX3d& V, double tol) {
  if (V.rows() == 0) return true;
  return V.minCoeff() >= -tol && V.maxCoeff() <= 1.0 + tol;
}

}  // namespace shellmaps
