// Tetrahedron stretch, spec §6 (Zhou et al. 2006, section 3.1).
#include "core/stretch/tet_stretch.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include "core/base/parallel_for.h"
#include "core/geometry/tet_volume.h"
#include "core/shell/pinned_corners.h"
#include "core/shell/shell.h"

namespace shellmaps {
namespace {

constexpr long long kBlock = 4096;  // fixed block: partition independent of thread count

// J = Q P^-1 with P^-1 = adj(P) / det P (3x3, row-major), for det P != 0.
inline void jacobian(const double P[9], const double Q[9], double detP, double J[9]) {
  const double id = 1.0 / detP;
  const double Pi[9] = {(P[4] * P[8] - P[5] * P[7]) * id, (P[2] * P[7] - P[1] * P[8]) * id,
                        (P[1] * P[5] - P[2] * P[4]) * id, (P[5] * P[6] - P[3] * P[8]) * id,
                        (P[0] * P[8] - P[2] * P[6]) * id, (P[2] * P[3] - P[0] * P[5]) * id,
                        (P[3] * P[7] - P[4] * P[6]) * id, (P[1] * P[6] - P[0] * P[7]) * id,
                        (P[0] * P[4] - P[1] * P[3]) * id};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      J[3 * i + j] = Q[3 * i] * Pi[j] + Q[3 * i + 1] * Pi[3 + j] + Q[3 * i + 2] * Pi[6 + j];
}

// The upper triangle of A = M^T M (a00 a01 a02 a11 a12 a22) of a row-major 3x3 M.
inline void gram(const double m[9], double a[6]) {
  a[0] = m[0] * m[0] + m[3] * m[3] + m[6] * m[6];
  a[1] = m[0] * m[1] + m[3] * m[4] + m[6] * m[7];
  a[2] = m[0] * m[2] + m[3] * m[5] + m[6] * m[8];
  a[3] = m[1] * m[1] + m[4] * m[4] + m[7] * m[7];
  a[4] = m[1] * m[2] + m[4] * m[5] + m[7] * m[8];
  a[5] = m[2] * m[2] + m[5] * m[5] + m[8] * m[8];
}

// Eigenvalues of the symmetric 3x3 matrix a (a00 a01 a02 a11 a12 a22) by cyclic Jacobi
// rotations; robust for any spectrum. Unsorted.
void jacobi_eigenvalues(double a00, double a01, double a02, double a11, double a12, double a22,
                        double ev[3]) {
  double A[3][3] = {{a00, a01, a02}, {a01, a11, a12}, {a02, a12, a22}};
  for (int sweep = 0; sweep < 32; ++sweep) {
    const double off = A[0][1] * A[0][1] + A[0][2] * A[0][2] + A[1][2] * A[1][2];
    const double diag = A[0][0] * A[0][0] + A[1][1] * A[1][1] + A[2][2] * A[2][2];
    if (off <= 1e-36 * diag || off == 0.0) break;
    static const int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
    for (const auto& pq : pairs) {
      const int p = pq[0], q = pq[1], r = 3 - p - q;
      const double apq = A[p][q];
      if (apq == 0.0) continue;
      const double theta = (A[q][q] - A[p][p]) / (2.0 * apq);
      const double t = (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
      const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
      const double arp = A[r][p], arq = A[r][q];
      A[p][p] -= t * apq;
      A[q][q] += t * apq;
      A[p][q] = A[q][p] = 0.0;
      A[r][p] = A[p][r] = c * arp - s * arq;
      A[r][q] = A[q][r] = s * arp + c * arq;
    }
  }
  ev[0] = A[0][0];
  ev[1] = A[1][1];
  ev[2] = A[2][2];
}

// r = det(B / p) / 2 of B = A - q I (diagonal b00 b11 b22, off-diagonal a01 a02 a12) for p > 0,
// the cos(3 phi) of the trigonometric eigenvalue form (Smith 1961): eigenvalues q + 2 p cos(phi + ...).
inline double half_det_normalized(double b00, double b11, double b22, double a01, double a02, double a12, double p) {
  const double ip = 1.0 / p;
  const double c00 = b00 * ip, c11 = b11 * ip, c22 = b22 * ip;
  const double c01 = a01 * ip, c02 = a02 * ip, c12 = a12 * ip;
  return 0.5 * (c00 * (c11 * c22 - c12 * c12) - c01 * (c01 * c22 - c12 * c02) + c02 * (c01 * c12 - c11 * c02));
}

// Eigenvalues of the symmetric PSD 3x3 matrix by the trigonometric closed form (Smith
// 1961); falls back to Jacobi where acos is ill-conditioned (|r| near 1, where rounding
// in r would cost about half the digits). Sorted descending.
void symmetric_eigenvalues(double a00, double a01, double a02, double a11, double a12, double a22,
                           double ev[3]) {
  const double q = (a00 + a11 + a22) / 3.0;
  const double b00 = a00 - q, b11 = a11 - q, b22 = a22 - q;
  const double p1 = a01 * a01 + a02 * a02 + a12 * a12;
  const double p2 = b00 * b00 + b11 * b11 + b22 * b22 + 2.0 * p1;
  if (p2 == 0.0) {
    ev[0] = ev[1] = ev[2] = q;
    return;
  }
  const double p = std::sqrt(p2 / 6.0);
  const double r = half_det_normalized(b00, b11, b22, a01, a02, a12, p);
  if (!(std::abs(r) < 1.0 - 2e-3)) {
    jacobi_eigenvalues(a00, a01, a02, a11, a12, a22, ev);
    std::sort(ev, ev + 3, [](double x, double y) { return x > y; });
    return;
  }
  const double phi = std::acos(r) / 3.0;
  const double cp = std::cos(phi), sp = std::sin(phi);
  constexpr double kHalfSqrt3 = 0.86602540378443864676;
  ev[0] = q + 2.0 * p * cp;                              // cos(phi)
  ev[2] = q + 2.0 * p * (-0.5 * cp - kHalfSqrt3 * sp);   // cos(phi + 2 pi / 3)
  ev[1] = 3.0 * q - ev[0] - ev[2];
  if (ev[1] > ev[0]) std::swap(ev[0], ev[1]);
  if (ev[2] > ev[1]) std::swap(ev[1], ev[2]);
}

struct TetValues {
  double l2, linf, gmin, det_j, v, v_tex;
};

// Singular values of m scaled by its largest entry; G3 from |det| / (G1 G2), which keeps
// it accurate relative to itself when it is small. det is det(m) when known (or NaN).
inline void singular_values_scaled(const double m[9], double det, double g[3]) {
  double s = 0;
  for (int i = 0; i < 9; ++i) s = std::max(s, std::abs(m[i]));
  if (s == 0.0 || !std::isfinite(s)) {
    g[0] = g[1] = g[2] = (s == 0.0 ? 0.0 : s);
    return;
  }
  const double is = 1.0 / s;
  double n[9];
  for (int i = 0; i < 9; ++i) n[i] = m[i] * is;
  double a[6];  // A = N^T N
  gram(n, a);
  double ev[3];
  symmetric_eigenvalues(a[0], a[1], a[2], a[3], a[4], a[5], ev);
  const double g1 = std::sqrt(std::max(ev[0], 0.0));
  const double g2 = std::sqrt(std::max(ev[1], 0.0));
  double g3 = std::sqrt(std::max(ev[2], 0.0));
  const double dn = std::isnan(det) ? det3(n) : det * is * is * is;
  if (g1 * g2 > 0) g3 = std::min(g2, std::abs(dn) / (g1 * g2));
  g[0] = g1 * s;
  g[1] = g2 * s;
  g[2] = g3 * s;
}

inline TetValues tet_values(const double* x0, const double* x1, const double* x2, const double* x3,
                            const double* tc, int orientation) {
  // Columns of P and Q are the edges from corner 1 (spec §6); stored row-major here.
  const double P[9] = {tc[3] - tc[0], tc[6] - tc[0], tc[9] - tc[0],
                       tc[4] - tc[1], tc[7] - tc[1], tc[10] - tc[1],
                       tc[5] - tc[2], tc[8] - tc[2], tc[11] - tc[2]};
  const double Q[9] = {x1[0] - x0[0], x2[0] - x0[0], x3[0] - x0[0],
                       x1[1] - x0[1], x2[1] - x0[1], x3[1] - x0[1],
                       x1[2] - x0[2], x2[2] - x0[2], x3[2] - x0[2]};
  const double detP = det3(P), detQ = det3(Q);
  TetValues out;
  out.v = std::abs(detQ) / 6.0;
  out.v_tex = std::abs(detP) / 6.0;
  if (detP == 0.0 || !std::isfinite(detP)) {
    out.l2 = out.linf = std::numeric_limits<double>::infinity();
    out.gmin = 0.0;
    out.det_j = 0.0;
    return out;
  }
  double J[9];
  jacobian(P, Q, detP, J);
  double fro2 = 0;
  for (double e : J) fro2 += e * e;
  const double detJ = detQ / detP;
  double g[3];
  singular_values_scaled(J, detJ, g);
  out.l2 = std::sqrt(fro2 / 3.0);  // ||J||_F / sqrt(3) = sqrt((G1^2+G2^2+G3^2)/3)
  out.linf = g[0];
  out.gmin = g[2];
  out.det_j = detJ * (orientation < 0 ? -1.0 : 1.0);
  return out;
}

// The common case in lanes of kLanes tets, branch-free so that the compiler vectorizes it:
// J, |J|_F, det J and the largest two eigenvalues of A = J^T J by the trigonometric closed
// form, with beta = 2 cos(acos(r) / 3) (the largest root of beta^3 - 3 beta - 2 r) from a
// polynomial in sqrt(1 + r) refined by one Halley and one Newton step instead of acos/cos.
// A lane is `ok` when none of the special cases applies (flat texture tet, A a multiple of
// the identity, |r| > 1 - 1e-6, |J|_F^2 outside [1e-150, 1e150]); the others go through
// tet_values, which handles them all. Near |r| = 1 two eigenvalues meet and a rounding
// error e in r moves them by about p e / sqrt(1 - |r|): at 1e-6 that is 1e-13 relative,
// where tet_values' threshold (2e-3, ~1e-15) sends 2.5% of a bunny shell's tets to Jacobi
// and this one almost none. Results agree with tet_values to that accuracy.
constexpr int kLanes = 8;

struct Lanes {
  double p[9][kLanes], q[9][kLanes];  // edge matrices P (texture) and Q (shell), row-major
  double l2[kLanes], linf[kLanes], gmin[kLanes], det_j[kLanes], v[kLanes], v_tex[kLanes];
  double ok[kLanes];  // 1: the values above hold; 0: the lane needs tet_values
};

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))  // 4 lanes per instruction where the CPU has AVX2
#endif
void stretch_lanes(Lanes& L, int n) {
  for (int k = 0; k < n; ++k) {
    const double P[9] = {L.p[0][k], L.p[1][k], L.p[2][k], L.p[3][k], L.p[4][k],
                         L.p[5][k], L.p[6][k], L.p[7][k], L.p[8][k]};
    const double Q[9] = {L.q[0][k], L.q[1][k], L.q[2][k], L.q[3][k], L.q[4][k],
                         L.q[5][k], L.q[6][k], L.q[7][k], L.q[8][k]};
    const double detP = det3(P), detQ = det3(Q);
    double J[9];
    jacobian(P, Q, detP, J);
    double a[6];  // A = J^T J
    gram(J, a);
    const double a00 = a[0], a01 = a[1], a02 = a[2], a11 = a[3], a12 = a[4], a22 = a[5];
    const double fro2 = a00 + a11 + a22;
    const double detJ = detQ * (1.0 / detP);  // as before: det Q times the 1 / det P of jacobian()
    // Eigenvalues q + p beta of A (symmetric_eigenvalues, without the special cases).
    const double qv = fro2 / 3.0;
    const double b00 = a00 - qv, b11 = a11 - qv, b22 = a22 - qv;
    const double p2 = b00 * b00 + b11 * b11 + b22 * b22 + 2.0 * (a01 * a01 + a02 * a02 + a12 * a12);
    const double pv = std::sqrt(p2 / 6.0);
    const double r = half_det_normalized(b00, b11, b22, a01, a02, a12, pv);
    const double t = std::sqrt(r > -1.0 ? 1.0 + r : 0.0);
    // beta(t) to about 8e-07 on [0, sqrt 2] (least-squares fit of 2 cos(acos(t^2 - 1) / 3)).
    double beta = -5.3050941482e-04;
    for (double c : {3.7193554428e-03, -1.3183822378e-02, 3.6360286114e-02, -1.1077947336e-01, 8.1646415701e-01,
                     1.0000007787e+00})
      beta = beta * t + c;
    {  // Halley, then Newton, on f = beta^3 - 3 beta - 2 r
      const double f = (beta * beta - 3.0) * beta - 2.0 * r, d1 = 3.0 * (beta * beta - 1.0), d2 = 6.0 * beta;
      beta -= 2.0 * f * d1 / (2.0 * d1 * d1 - f * d2);
      const double g = (beta * beta - 3.0) * beta - 2.0 * r;
      beta -= g / (3.0 * (beta * beta - 1.0));
    }
    const double disc = 12.0 - 3.0 * beta * beta;
    const double beta3 = -0.5 * (beta + std::sqrt(disc > 0.0 ? disc : 0.0));
    const double beta2 = -beta - beta3;
    const double l1 = qv + pv * beta, l2 = qv + pv * beta2;
    const double g1 = std::sqrt(l1 > 0.0 ? l1 : 0.0), g2 = std::sqrt(l2 > 0.0 ? l2 : 0.0);
    const double g12 = g1 * g2;
    const double g3q = std::abs(detJ) / g12;
    const double g3 = g3q < g2 ? g3q : g2;
    L.l2[k] = std::sqrt(qv);  // ||J||_F / sqrt(3)
    L.linf[k] = g1;
    L.gmin[k] = g3;
    L.det_j[k] = detJ;
    L.v[k] = std::abs(detQ) * (1.0 / 6.0);
    L.v_tex[k] = std::abs(detP) * (1.0 / 6.0);
    double ok = detP != 0.0 ? 1.0 : 0.0;  // (a chain of selects, so that the loop has no branch)
    ok = std::abs(r) < 1.0 - 1e-6 ? ok : 0.0;
    ok = fro2 >= 1e-150 && fro2 <= 1e150 ? ok : 0.0;
    ok = p2 > 0.0 && g12 > 0.0 ? ok : 0.0;
    L.ok[k] = detJ - detJ == 0.0 ? ok : 0.0;  // det J finite
  }
}

}  // namespace

void singular_values_3x3(const double m[9], double g[3]) {
  singular_values_scaled(m, std::numeric_limits<double>::quiet_NaN(), g);
}

TetStretch compute_tet_stretch(const MatrixX3d& X, const MatrixX4i& T, const MatrixX12d& TC,
                               const Eigen::VectorXi& orientation, const Progress& progress,
                               int threads) {
  const long long t = T.rows();
  TetStretch s;
  s.l2.resize(t);
  s.linf.resize(t);
  s.min_singular.resize(t);
  s.det_j.resize(t);
  s.shell_volume.resize(t);
  s.texture_volume.resize(t);
  const bool has_orientation = orientation.size() == t;
  const double* xp = X.data();
  const int* tp = T.data();
  const double* cp = TC.data();
  std::atomic<bool> stop{false};
  std::atomic<long long> done{0};
  const std::thread::id caller = std::this_thread::get_id();
  progress(0.0, "tet stretch");
  parallel_for_blocks(t, kBlock, threads, [&](long long, long long begin, long long end) {
    if (stop.load(std::memory_order_relaxed)) return;
    Lanes L;
    for (long long first = begin; first < end; first += kLanes) {
      const int n = static_cast<int>(std::min<long long>(kLanes, end - first));
      for (int k = 0; k < n; ++k) {  // gather the edge matrices (columns: edges from corner 0)
        const long long i = first + k;
        const int* tet = tp + 4 * i;
        const double* x0 = xp + 3 * static_cast<long long>(tet[0]);
        const double* tc = cp + 12 * i;
        for (int j = 0; j < 3; ++j) {
          const double* xj = xp + 3 * static_cast<long long>(tet[j + 1]);
          for (int c = 0; c < 3; ++c) {
            L.q[3 * c + j][k] = xj[c] - x0[c];
            L.p[3 * c + j][k] = tc[3 * (j + 1) + c] - tc[c];
          }
        }
      }
      stretch_lanes(L, n);
      for (int k = 0; k < n; ++k) {
        const long long i = first + k;
        const int o = has_orientation ? orientation[i] : 1;
        TetValues v;
        if (L.ok[k] != 0.0) {
          v = {L.l2[k], L.linf[k], L.gmin[k], L.det_j[k] * (o < 0 ? -1.0 : 1.0), L.v[k], L.v_tex[k]};
        } else {
          const int* tet = tp + 4 * i;
          v = tet_values(xp + 3 * static_cast<long long>(tet[0]), xp + 3 * static_cast<long long>(tet[1]),
                         xp + 3 * static_cast<long long>(tet[2]), xp + 3 * static_cast<long long>(tet[3]),
                         cp + 12 * i, o);
        }
        s.l2[i] = v.l2;
        s.linf[i] = v.linf;
        s.min_singular[i] = v.gmin;
        s.det_j[i] = v.det_j;
        s.shell_volume[i] = v.v;
        s.texture_volume[i] = v.v_tex;
      }
    }
    const long long d = done.fetch_add(end - begin, std::memory_order_relaxed) + (end - begin);
    if (std::this_thread::get_id() == caller) {  // progress and abort from one thread only
      if (progress.should_abort()) stop.store(true);
      progress(static_cast<double>(d) / static_cast<double>(t), "tet stretch");
    }
  });
  s.aborted = stop.load();
  if (!s.aborted) progress(1.0, "tet stretch");
  return s;
}

TetStretch compute_tet_stretch(const Shell& shell, const Progress& progress, int threads) {
  TetStretch s = compute_tet_stretch(shell.X, shell.T, shell.texture_corners, shell.texture_orientation,
                                     progress, threads);
  std::vector<char> pinned = pinned_tet_mask(shell, true);  // spec §10: collapsed in both spaces
  if (std::find(pinned.begin(), pinned.end(), 1) == pinned.end()) return s;
  for (Eigen::Index t = 0; t < shell.T.rows(); ++t)
    if (pinned[static_cast<size_t>(t)]) {
      s.l2[t] = s.linf[t] = s.min_singular[t] = s.shell_volume[t] = s.texture_volume[t] = 0.0;
      s.det_j[t] = std::numeric_limits<double>::quiet_NaN();
    }
  s.pinned = std::move(pinned);
  return s;
}

StretchSums combine_stretch_sums(const StretchSums& a, const StretchSums& b) {
  StretchSums c;
  c.l2sq_v = a.l2sq_v + b.l2sq_v;
  c.v = a.v + b.v;
  c.v_tex = a.v_tex + b.v_tex;
  c.linf_max = std::max(a.linf_max, b.linf_max);
  c.inverted = a.inverted + b.inverted;
  c.tets = a.tets + b.tets;
  return c;
}

StretchSums stretch_sums(const TetStretch& s, int threads) {
  const long long t = s.l2.size();
  const long long blocks = (t + kBlock - 1) / kBlock;
  std::vector<StretchSums> part(static_cast<size_t>(blocks));
  parallel_for_blocks(t, kBlock, threads, [&](long long b, long long begin, long long end) {
    StretchSums p;
    for (long long i = begin; i < end; ++i) {
      if (!s.pinned.empty() && s.pinned[static_cast<size_t>(i)]) continue;  // spec §10
      const double l2 = s.l2[i], v = s.shell_volume[i];
      p.l2sq_v += l2 * l2 * v;
      p.v += v;
      p.v_tex += s.texture_volume[i];
      p.linf_max = std::max(p.linf_max, s.linf[i]);
      if (!(s.det_j[i] > 0.0)) ++p.inverted;  // det J * orientation <= 0 (or NaN)
    }
    p.tets = end - begin;
    part[static_cast<size_t>(b)] = p;
  });
  StretchSums total;
  for (const auto& p : part) total = combine_stretch_sums(total, p);  // fixed block order
  return total;
}

GlobalStretch finalize_stretch(const StretchSums& sums) {
  GlobalStretch g;
  g.inverted = sums.inverted;
  g.tets = sums.tets;
  if (sums.tets == 0 || !(sums.v > 0.0)) return g;
  // spec §6: L2(M) = sqrt(sum L2^2 V / sum V); L2n = L2(M) (sum V' / sum V)^(1/3).
  g.l2_raw = std::sqrt(sums.l2sq_v / sums.v);
  const double factor = std::cbrt(sums.v_tex / sums.v);
  g.l2 = g.l2_raw * factor;
  g.linf_raw = sums.linf_max;
  g.linf = sums.linf_max * factor;
  return g;
}

GlobalStretch global_stretch(const Shell& shell, int threads) {
  return finalize_stretch(stretch_sums(compute_tet_stretch(shell, {}, threads), threads));
}

}  // namespace shellmaps
