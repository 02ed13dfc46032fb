// The per-vertex rule of the prevention loop (spec §5).
#include "core/generation/prevention_brackets.h"

#include <algorithm>
#include <cmath>

namespace shellmaps {

void record_valid_fractions(const Eigen::VectorXd& phi, PreventionBrackets& b) {
  for (Eigen::Index i = 0; i < phi.size(); ++i) b.lo[i] = std::max(b.lo[i], phi[i]);
}

int blame_offending_vertices(const std::vector<char>& bad, const Eigen::VectorXd& phi, PreventionBrackets& b) {
  int count = 0;
  for (Eigen::Index i = 0; i < phi.size(); ++i)
    if (bad[i] && phi[i] > b.lo[i]) {
      b.hi[i] = std::min(b.hi[i], phi[i]);
      ++count;
    }
  return count;
}

int blame_raised_vertices(const Eigen::VectorXd& phi, PreventionBrackets& b) {
  int count = 0;
  for (Eigen::Index i = 0; i < phi.size(); ++i)
    if (phi[i] > b.lo[i]) {
      b.hi[i] = std::min(b.hi[i], phi[i]);
      ++count;
    }
  return count;
}

FractionStep next_fractions(const PreventionBrackets& b, const PreventionOptions& options,
                            const std::vector<char>& pinned, bool last_valid, Eigen::VectorXd& phi) {
  FractionStep step;
  for (Eigen::Index i = 0; i < phi.size(); ++i) {
    double next = phi[i];
    if (b.lo[i] > 0) {  // a valid level is known
      const double top = std::min(b.hi[i], 1.0);
      if (phi[i] == b.hi[i]) next = b.lo[i];  // blamed in the last round: back to the valid level
      else if (last_valid) next = top - b.lo[i] > options.tolerance ? 0.5 * (b.lo[i] + top) : b.lo[i];
    } else if (b.hi[i] <= 1) {  // still descending: halve below the lowest invalid level,
      // then quarter below 1/16 (sliver faces need ~1e-4; 11 solves reach 1/65536)
      next = std::min(phi[i], (b.hi[i] > 1.0 / 16 ? 0.5 : 0.25) * b.hi[i]);
      const bool is_pinned = i < static_cast<Eigen::Index>(pinned.size()) && pinned[i];
      if (next < options.min_fraction && !is_pinned) step.stuck_vertex = static_cast<int>(i);
    }
    if (next != phi[i]) step.moved = true;
    phi[i] = next;
  }
  return step;
}

long long fraction_units(const Eigen::VectorXd& phi, const std::vector<char>& counted) {
  long long units = 0;
  for (Eigen::Index i = 0; i < phi.size(); ++i)
    if (counted.empty() || counted[static_cast<size_t>(i)]) units += std::llround(std::ldexp(phi[i], 32));
  return units;
}

bool raise_has_stalled(long long previous_units, long long units, long long vertices,
                       const PreventionOptions& options) {
  return static_cast<double>(units - previous_units) < options.min_gain * std::ldexp(static_cast<double>(vertices), 32);
}

std::vector<char> invalid_displacement_vertices(const TriMesh& mesh, const MatrixX3d& unit_face_normals, int layers,
                                                const MatrixX3d& layer_points) {
  const int n = mesh.num_vertices();
  std::vector<char> bad(static_cast<size_t>(n), 0);
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int i = mesh.F(f, c);
      const Eigen::RowVector3d u = layer_points.row(static_cast<Eigen::Index>(layers - 1) * n + i) - mesh.V.row(i);
      if (u.dot(unit_face_normals.row(f)) <= 0) bad[i] = 1;
    }
  return bad;
}

int redirect_displacements(const MatrixX3d& V, const std::vector<char>& bad, const ExtrusionDirections& directions,
                           int layers, MatrixX3d& layer_points) {
  const Eigen::Index n = V.rows();
  int count = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!bad[i] || !(directions.min_dot.size() == n && directions.min_dot[i] > 0)) continue;
    ++count;
    for (int l = 1; l <= layers; ++l) {
      const Eigen::Index row = static_cast<Eigen::Index>(l - 1) * n + i;
      const double length = (layer_points.row(row) - V.row(i)).norm();
      layer_points.row(row) = V.row(i) + length * directions.d.row(i);
    }
  }
  return count;
}

}  // namespace shellmaps
