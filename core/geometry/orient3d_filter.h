#pragma once
// A sound floating-point filter for the sign of orient3d (spec §5: exact predicates): the
// determinant evaluated in double with Shewchuk's static error bound ("Adaptive Precision
// Floating-Point Arithmetic and Fast Robust Geometric Predicates", 1997, orient3d's first
// stage, errboundA = (7 + 56 eps) eps with eps = 2^-53, rounding of the differences
// included). Where it answers, the answer is the exact sign; where it cannot, it says so
// and the caller asks the exact predicate (core/geometry/exact_predicates.h).
#include <cmath>

namespace shellmaps {

// +1 or -1 when the sign of det[b - a, c - a, d - a] is certain from double arithmetic,
// 0 when it is not (the exact sign may be anything, zero included). Tiny magnitudes (where
// underflow could void the bound) and non-finite values give 0.
inline int orient3d_filtered(const double* a, const double* b, const double* c, const double* d) {
  // Shewchuk's orient3d(a, b, c, d) is the sign of det[a - d, b - d, c - d] =
  // -det[b - a, c - a, d - a]: hence the swapped sign below.
  const double adx = a[0] - d[0], bdx = b[0] - d[0], cdx = c[0] - d[0];
  const double ady = a[1] - d[1], bdy = b[1] - d[1], cdy = c[1] - d[1];
  const double adz = a[2] - d[2], bdz = b[2] - d[2], cdz = c[2] - d[2];
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * std::fabs(adz) +
                           (std::fabs(cdxady) + std::fabs(adxcdy)) * std::fabs(bdz) +
                           (std::fabs(adxbdy) + std::fabs(bdxady)) * std::fabs(cdz);
  constexpr double eps = 1.1102230246251565e-16;  // 2^-53
  constexpr double errbound = (7.0 + 56.0 * eps) * eps;
  // Products below ~1e-250 could be subnormal (the bound assumes none is): no answer.
  if (!(permanent > 1e-250) || !(permanent < 1e250)) return 0;
  const double bound = errbound * permanent;
  if (det > bound) return -1;
  if (det < -bound) return 1;
  return 0;
}

}  // namespace shellmaps
