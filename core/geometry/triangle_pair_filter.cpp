// Separating planes in double with certain signs (spec §5), in front of the exact test.
#include "core/geometry/triangle_pair_filter.h"

#include "core/geometry/orient3d_filter.h"

namespace shellmaps {
namespace {

using Tri = std::array<Eigen::Vector3d, 3>;

// Certain side (+1 / -1) of point p against the plane of t, 0 when uncertain.
int side(const Tri& t, const Eigen::Vector3d& p) {
  return orient3d_filtered(t[0].data(), t[1].data(), t[2].data(), p.data());
}

// The points p, q lie certainly strictly on one side of t's plane (so t is not degenerate
// and the closed segment pq misses the closed triangle t).
bool segment_off_plane(const Tri& t, const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
  const int s = side(t, p);
  return s != 0 && side(t, q) == s;
}

}  // namespace

bool triangles_certainly_apart(const Tri& pa, const std::array<int, 3>& ia, const Tri& pb,
                               const std::array<int, 3>& ib) {
  int common = 0, sa = 0, sb = 0;  // number of shared ids; corners of the last shared one
  unsigned shared_a = 0, shared_b = 0;  // bit masks of the shared corners
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (ia[i] == ib[j]) {
        ++common;
        sa = i;
        sb = j;
        shared_a |= 1u << i;
        shared_b |= 1u << j;
      }
  if (common == 0) {
    const int s = side(pa, pb[0]);
    if (s != 0 && side(pa, pb[1]) == s && side(pa, pb[2]) == s) return true;
    const int t = side(pb, pa[0]);
    return t != 0 && side(pb, pa[1]) == t && side(pb, pa[2]) == t;
  }
  if (common == 1)  // A ∩ B != {s} iff an edge opposite s meets the other triangle
    return segment_off_plane(pb, pa[(sa + 1) % 3], pa[(sa + 2) % 3]) &&
           segment_off_plane(pa, pb[(sb + 1) % 3], pb[(sb + 2) % 3]);
  const auto two_bits = [](unsigned m) { return m == 3u || m == 5u || m == 6u; };
  if (common == 2 && two_bits(shared_a) && two_bits(shared_b)) {  // false unless the four corners are coplanar
    const int oa = shared_a == 6u ? 0 : shared_a == 5u ? 1 : 2;
    const int ob = shared_b == 6u ? 0 : shared_b == 5u ? 1 : 2;
    return orient3d_filtered(pa[(oa + 1) % 3].data(), pa[(oa + 2) % 3].data(), pa[oa].data(), pb[ob].data()) != 0;
  }
  return false;  // the same three ids: always an intersection
}

}  // namespace shellmaps
