#include "core/mapping/covered_share.h"

#include <Eigen/Geometry>

#include <vector>

#include "core/shell/face_of_tet.h"

namespace shellmaps {

double covered_share(const Shell& shell, const Eigen::VectorXi& tet) {
  const int nf = shell.base_faces, n = shell.base_vertices;
  if (nf <= 0 || shell.num_tets() < 3 * nf) return 0.0;
  std::vector<char> covered(static_cast<size_t>(nf), 0);
  for (Eigen::Index i = 0; i < tet.size(); ++i)
    if (tet[i] >= 0 && tet[i] < shell.num_tets()) covered[static_cast<size_t>(face_of_tet(shell, tet[i]))] = 1;
  double total = 0, hit = 0;
  for (int f = 0; f < nf; ++f) {
    // The base triangle of prism (f, 0): the layer-0 corners of its three tets.
    int corner[3], found = 0;
    for (int j = 0; j < 3 && found < 3; ++j)
      for (int k = 0; k < 4 && found < 3; ++k) {
        const int v = shell.T(3 * f + j, k);
        bool seen = v >= n;
        for (int c = 0; c < found; ++c) seen = seen || corner[c] == v;
        if (!seen) corner[found++] = v;
      }
    if (found < 3) continue;
    const Eigen::Vector3d a = shell.X.row(corner[0]), b = shell.X.row(corner[1]), c = shell.X.row(corner[2]);
    const double area = 0.5 * (b - a).cross(c - a).norm();
    total += area;
    if (covered[static_cast<size_t>(f)]) hit += area;
  }
  return total > 0 ? hit / total : 0.0;
}

}  // namespace shellmaps
