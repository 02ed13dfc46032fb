// Whole-tile shelf packing of a seamless atlas' charts (spec §10).
#include "core/texture/whole_tile_packing.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace shellmaps {

void pack_by_whole_tiles(const Eigen::VectorXi& face_chart, int charts, double tile, MatrixX6d& uv) {
  const size_t n = static_cast<size_t>(std::max(charts, 0));
  std::vector<Eigen::Vector2d> lo(n, Eigen::Vector2d::Constant(1e300)), hi(n, Eigen::Vector2d::Constant(-1e300));
  for (Eigen::Index f = 0; f < uv.rows(); ++f) {
    const size_t c = static_cast<size_t>(face_chart[f]);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d p(uv(f, 2 * k), uv(f, 2 * k + 1));
      lo[c] = lo[c].cwiseMin(p);
      hi[c] = hi[c].cwiseMax(p);
    }
  }
  std::vector<Eigen::Vector2i> cells(n, Eigen::Vector2i::Zero());
  double area = 0;
  for (size_t c = 0; c < n; ++c) {
    if (lo[c].x() > hi[c].x()) continue;  // a chart without faces
    const Eigen::Vector2d start = lo[c] / tile;
    const Eigen::Vector2d frac = start - start.array().floor().matrix();
    for (int a = 0; a < 2; ++a)
      cells[c][a] = static_cast<int>(std::ceil(frac[a] + (hi[c][a] - lo[c][a]) / tile + 1e-6));
    area += cells[c].cast<double>().prod();
  }
  std::vector<size_t> by_height(n);
  std::iota(by_height.begin(), by_height.end(), size_t{0});
  std::stable_sort(by_height.begin(), by_height.end(), [&](size_t a, size_t b) { return cells[a].y() > cells[b].y(); });
  const int row_width = std::max(1, static_cast<int>(std::ceil(1.2 * std::sqrt(area))));
  std::vector<Eigen::Vector2d> shift(n, Eigen::Vector2d::Zero());
  int x = 0, y = 0, row_height = 0;
  for (size_t c : by_height) {
    if (lo[c].x() > hi[c].x()) continue;
    const Eigen::Vector2i size = cells[c];
    if (x > 0 && x + size.x() > row_width) {
      x = 0;
      y += row_height;
      row_height = 0;
    }
    const Eigen::Vector2d start = (lo[c] / tile).array().floor().matrix();
    shift[c] = tile * (Eigen::Vector2d(x, y) - start);
    x += size.x();
    row_height = std::max(row_height, size.y());
  }
  for (Eigen::Index f = 0; f < uv.rows(); ++f) {
    const Eigen::Vector2d& s = shift[static_cast<size_t>(face_chart[f])];
    for (int k = 0; k < 3; ++k) {
      uv(f, 2 * k) += s.x();
      uv(f, 2 * k + 1) += s.y();
    }
  }
}

}  // namespace shellmaps
