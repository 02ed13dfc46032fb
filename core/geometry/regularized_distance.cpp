#include "core/geometry/regularized_distance.h"

#include <algorithm>
#include <cmath>

#include "core/base/parallel_for.h"

namespace shellmaps {

namespace {

// One pass of a truncated (3 sigma), normalized Gaussian along `axis` of a dims grid,
// clamping at the grid's ends (only the outer 3 sigma, beyond the region used, see it).
void gaussian_pass(std::vector<double>& f, const Eigen::Vector3i& dims, int axis, double sigma_cells, int threads) {
  const int r = std::max(1, static_cast<int>(std::ceil(3.0 * sigma_cells)));
  std::vector<double> w(2 * r + 1);
  double sum = 0.0;
  for (int t = -r; t <= r; ++t) sum += w[t + r] = std::exp(-0.5 * t * t / (sigma_cells * sigma_cells));
  for (double& v : w) v /= sum;
  const int len = dims[axis];
  const long long stride = axis == 0 ? 1 : axis == 1 ? dims.x() : static_cast<long long>(dims.x()) * dims.y();
  const long long lines = static_cast<long long>(dims.x()) * dims.y() * dims.z() / len;
  std::vector<double> out(f.size());
  parallel_for_blocks(lines, 64, threads, [&](long long, long long begin, long long end) {
    for (long long line = begin; line < end; ++line) {
      // The first node of line `line`: the other two axes' indices, in order.
      long long base;
      if (axis == 0) base = line * dims.x();
      else if (axis == 1) base = (line / dims.x()) * dims.x() * dims.y() + line % dims.x();
      else base = line;
      for (int i = 0; i < len; ++i) {
        double acc = 0.0;
        for (int t = -r; t <= r; ++t) acc += w[t + r] * f[base + std::clamp(i + t, 0, len - 1) * stride];
        out[base + i * stride] = acc;
      }
    }
  });
  f.swap(out);
}

}  // namespace

RegularizedDistance::RegularizedDistance(const ClosestPointQuery& query, const Eigen::Vector3d& lo,
                                         const Eigen::Vector3d& hi, double reach, double sigma, double cell,
                                         int max_cells, int threads) {
  const double margin0 = reach + 3.0 * sigma;
  const Eigen::Vector3d extent0 = (hi - lo).array() + 2.0 * margin0;
  cell_ = std::max(cell, extent0.maxCoeff() / std::max(8, max_cells));
  sigma_ = std::max(sigma, 1.5 * cell_);
  const double margin = reach + 3.0 * sigma_ + cell_;
  origin_ = lo.array() - margin;
  const Eigen::Vector3d extent = (hi - lo).array() + 2.0 * margin;
  for (int a = 0; a < 3; ++a) dims_[a] = std::max(2, static_cast<int>(std::ceil(extent[a] / cell_)) + 1);
  const long long total = static_cast<long long>(dims_.x()) * dims_.y() * dims_.z();
  // d^2 exactly at every node the result can depend on: a node farther from S than reach
  // plus the smoothing's cube of support (sqrt 3 (3 sigma + cell)) plus the two cells of the
  // gradient stencil and the interpolation feeds only nodes beyond reach. Nodes on a coarse
  // lattice (every 4th) bound the others (d is 1-Lipschitz); the far ones keep that bound.
  const int stride = 4;
  const double needed = reach + std::sqrt(3.0) * (3.0 * sigma_ + cell_) + 2.0 * cell_;
  auto coarse_dims = [&](int a) { return (dims_[a] - 1 + stride - 1) / stride + 1; };
  const Eigen::Vector3i cd(coarse_dims(0), coarse_dims(1), coarse_dims(2));
  const long long coarse_total = static_cast<long long>(cd.x()) * cd.y() * cd.z();
  auto coarse_node = [&](long long id) {
    const int c[3] = {static_cast<int>(id % cd.x()), static_cast<int>((id / cd.x()) % cd.y()),
                      static_cast<int>(id / (static_cast<long long>(cd.x()) * cd.y()))};
    Eigen::Vector3i n;
    for (int a = 0; a < 3; ++a) n[a] = std::min(c[a] * stride, dims_[a] - 1);
    return n;
  };
  std::vector<double> coarse(static_cast<size_t>(coarse_total));
  parallel_for_blocks(coarse_total, 256, threads, [&](long long, long long begin, long long end) {
    for (long long id = begin; id < end; ++id)
      coarse[id] = std::sqrt(query.closest(origin_ + cell_ * coarse_node(id).cast<double>()).squared_distance);
  });
  std::vector<double> phi(static_cast<size_t>(total));
  parallel_for_blocks(total, 1024, threads, [&](long long, long long begin, long long end) {
    for (long long id = begin; id < end; ++id) {
      const int c[3] = {static_cast<int>(id % dims_.x()), static_cast<int>((id / dims_.x()) % dims_.y()),
                        static_cast<int>(id / (static_cast<long long>(dims_.x()) * dims_.y()))};
      int q[3];
      for (int a = 0; a < 3; ++a) q[a] = std::min((c[a] + stride / 2) / stride, cd[a] - 1);
      const Eigen::Vector3i near = coarse_node((static_cast<long long>(q[2]) * cd.y() + q[1]) * cd.x() + q[0]);
      const Eigen::Vector3d x = origin_ + cell_ * Eigen::Vector3d(c[0], c[1], c[2]);
      const double bound = coarse[(static_cast<long long>(q[2]) * cd.y() + q[1]) * cd.x() + q[0]] -
                           cell_ * (near - Eigen::Vector3i(c[0], c[1], c[2])).cast<double>().norm();
      phi[id] = bound > needed ? bound * bound : query.closest(x).squared_distance;
    }
  });
  for (int a = 0; a < 3; ++a) gaussian_pass(phi, dims_, a, sigma_ / cell_, threads);
  grad_.assign(static_cast<size_t>(total), Eigen::Vector3d::Zero());
  parallel_for_blocks(total, 1024, threads, [&](long long, long long begin, long long end) {
    for (long long id = begin; id < end; ++id) {
      const int c[3] = {static_cast<int>(id % dims_.x()), static_cast<int>((id / dims_.x()) % dims_.y()),
                        static_cast<int>(id / (static_cast<long long>(dims_.x()) * dims_.y()))};
      Eigen::Vector3d g;
      for (int a = 0; a < 3; ++a) {
        int lo_c[3] = {c[0], c[1], c[2]}, hi_c[3] = {c[0], c[1], c[2]};
        lo_c[a] = std::max(0, c[a] - 1);
        hi_c[a] = std::min(dims_[a] - 1, c[a] + 1);
        g[a] = (phi[index(hi_c[0], hi_c[1], hi_c[2])] - phi[index(lo_c[0], lo_c[1], lo_c[2])]) /
               ((hi_c[a] - lo_c[a]) * cell_);
      }
      grad_[id] = g;
    }
  });
}

Eigen::Vector3d RegularizedDistance::gradient(const Eigen::Vector3d& x) const {
  const Eigen::Vector3d q = (x - origin_) / cell_;
  int c[3];
  double t[3];
  for (int a = 0; a < 3; ++a) {
    if (!(q[a] >= 0.0) || q[a] > dims_[a] - 1) return Eigen::Vector3d::Zero();
    c[a] = std::min(static_cast<int>(q[a]), dims_[a] - 2);
    t[a] = q[a] - c[a];
  }
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  for (int corner = 0; corner < 8; ++corner) {
    const int di = corner & 1, dj = (corner >> 1) & 1, dk = (corner >> 2) & 1;
    const double w = (di ? t[0] : 1 - t[0]) * (dj ? t[1] : 1 - t[1]) * (dk ? t[2] : 1 - t[2]);
    g += w * grad_[index(c[0] + di, c[1] + dj, c[2] + dk)];
  }
  return g;
}

}  // namespace shellmaps
