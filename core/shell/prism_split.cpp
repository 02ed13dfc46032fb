#include "core/shell/prism_split.h"

#include <algorithm>
#include <utility>

namespace shellmaps {

std::array<PrismTet, 3> split_prism(int f0, int f1, int f2) {
  // Spec §2: sort the ids. The parity of the sorting permutation tells whether (a, b, c)
  // turns like the face (even) or against it (odd).
  int s[3] = {f0, f1, f2};
  int swaps = 0;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2 - i; ++j)
      if (s[j] > s[j + 1]) {
        std::swap(s[j], s[j + 1]);
        ++swaps;
      }
  const int a = s[0], b = s[1], c = s[2];
  std::array<PrismTet, 3> t = {{
      {{{a, 0}, {b, 0}, {c, 0}, {c, 1}}},  // (a, b, c, c')
      {{{a, 0}, {b, 0}, {b, 1}, {c, 1}}},  // (a, b, b', c')
      {{{a, 0}, {a, 1}, {b, 1}, {c, 1}}},  // (a, a', b', c')
  }};
  // With (a, b, c) counter-clockwise about the normal n and primes displaced by h n (h > 0):
  // vol(a,b,c,c') = 2A h_c / 6 > 0, vol(a,b,b',c') = -2A h_b / 6 < 0, vol(a,a',b',c') = 2A h_a / 6 > 0.
  const bool even = (swaps % 2) == 0;
  const bool negative[3] = {!even, even, !even};
  for (int j = 0; j < 3; ++j)
    if (negative[j]) std::swap(t[j][0], t[j][1]);
  return t;
}

MatrixX4i split_prisms(const MatrixX3i& F, int n, int layers, Eigen::VectorXi* prism_id, Eigen::VectorXi* layer) {
  const Eigen::Index nf = F.rows();
  const Eigen::Index nt = 3 * static_cast<Eigen::Index>(layers) * nf;
  MatrixX4i T(nt, 4);
  if (prism_id) prism_id->resize(nt);
  if (layer) layer->resize(nt);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const auto tets = split_prism(F(f, 0), F(f, 1), F(f, 2));
    for (int l = 0; l < layers; ++l) {
      for (int j = 0; j < 3; ++j) {
        const Eigen::Index row = 3 * (static_cast<Eigen::Index>(l) * nf + f) + j;
        for (int q = 0; q < 4; ++q) {
          const PrismCorner& pc = tets[j][q];
          T(row, q) = (l + pc.up) * n + pc.vertex;
        }
        if (prism_id) (*prism_id)[row] = static_cast<int>(f);
        if (layer) (*layer)[row] = l;
      }
    }
  }
  return T;
}

}  // namespace shellmaps
