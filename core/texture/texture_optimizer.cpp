#include "core/texture/texture_optimizer.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

#include "core/base/disjoint_sets.h"
#include "core/geometry/tet_volume.h"
#include "core/shell/face_of_tet.h"

namespace shellmaps {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

// One tet's share of the spec §6 sums for texture corners p (4 x (u, v, w)) and the fixed shell
// edge matrix Q (row-major, columns q2-q1, q3-q1, q4-q1): c1 = L2(T)^2 V(T) with
// L2^2 = ||Q P^-1||_F^2 / 3, c3 = V'(T) = |det P| / 6, and det P itself.
struct TetTerm {
  double c1 = kInf, c3 = 0, det_p = 0;
};

TetTerm tet_term(const double* p, const double* Q, double volume) {
  double P[9];  // row-major, columns p2-p1, p3-p1, p4-p1
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) P[3 * r + c] = p[3 * (c + 1) + r] - p[r];
  // Adjugate (transposed cofactors) of P: P^-1 = adj(P) / det P.
  double A[9];
  A[0] = P[4] * P[8] - P[5] * P[7];
  A[1] = P[2] * P[7] - P[1] * P[8];
  A[2] = P[1] * P[5] - P[2] * P[4];
  A[3] = P[5] * P[6] - P[3] * P[8];
  A[4] = P[0] * P[8] - P[2] * P[6];
  A[5] = P[2] * P[3] - P[0] * P[5];
  A[6] = P[3] * P[7] - P[4] * P[6];
  A[7] = P[1] * P[6] - P[0] * P[7];
  A[8] = P[0] * P[4] - P[1] * P[3];
  TetTerm t;
  t.det_p = P[0] * A[0] + P[1] * A[3] + P[2] * A[6];
  t.c3 = std::abs(t.det_p) / 6.0;
  if (t.det_p == 0 || !std::isfinite(t.det_p)) return t;  // degenerate texture tet: L2 = +inf (spec §6)
  double fro2 = 0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      const double j = Q[3 * r + 0] * A[c] + Q[3 * r + 1] * A[3 + c] + Q[3 * r + 2] * A[6 + c];
      fro2 += j * j;
    }
  fro2 /= t.det_p * t.det_p;  // J = Q adj(P) / det P
  t.c1 = fro2 / 3.0 * volume;  // spec §6: L2(T)^2 = ||J||_F^2 / 3, times V(T)
  return t;
}

// spec §6: L2n(M) = sqrt(sum L2^2 V / sum V) (sum V' / sum V)^(1/3).
double l2n(double s1, double s2, double s3) {
  if (!(s2 > 0) || !std::isfinite(s1)) return kInf;
  return std::sqrt(s1 / s2) * std::cbrt(s3 / s2);
}

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

struct Corner {
  int tet, q;
};

}  // namespace

TextureOptimizerResult optimize_texture_space(const Shell& shell, const TextureOptimizerOptions& options,
                                              const Progress& progress) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  TextureOptimizerResult res;
  const int nt = shell.num_tets(), n = shell.base_vertices, k = shell.layers;
  const int F = shell.base_faces;
  if (options.iterations < 0 || options.directions < 1 || options.line_search_steps < 1 || !(options.radius > 0)) {
    res.status = Status::Error(StatusCode::InvalidArgument,
                               "texture optimizer: iterations >= 0, directions >= 1, line_search_steps >= 1 and "
                               "radius > 0 are required");
    return res;
  }
  if (nt == 0 || shell.texture_corners.rows() != nt) {
    res.status = Status::Error(StatusCode::InvalidArgument, "texture optimizer: the shell has no texture corners");
    return res;
  }
  if (n <= 0 || k < 1 || F <= 0 || shell.num_points() != (k + 1) * n) {
    res.status = Status::Error(StatusCode::InvalidArgument,
                               "texture optimizer: the shell's base vertex/face/layer counts do not match its points");
    return res;
  }
  const Eigen::VectorXi orient =
      shell.texture_orientation.size() == nt ? shell.texture_orientation : Eigen::VectorXi::Ones(nt);
  MatrixX12d TC = shell.texture_corners;
  res.before = finalize_stretch(stretch_sums(compute_tet_stretch(shell)));

  // Layered texture space: every corner of layer l has the same w (spec §1: w_l = (l / k) H).
  std::vector<double> w_layer(k + 1, std::numeric_limits<double>::quiet_NaN());
  double w_scale = 0;
  for (int t = 0; t < nt; ++t)
    for (int q = 0; q < 4; ++q) w_scale = std::max(w_scale, std::abs(TC(t, 3 * q + 2)));
  const double w_tol = 1e-9 * (w_scale > 0 ? w_scale : 1.0);
  for (int t = 0; t < nt; ++t)
    for (int q = 0; q < 4; ++q) {
      const int g = shell.T(t, q);
      if (g < 0 || g >= shell.num_points()) {
        res.status = Status::Error(StatusCode::InvalidArgument,
                                   "texture optimizer: tet " + std::to_string(t) + " has an out-of-range point id");
        return res;
      }
      const int l = g / n;
      const double w = TC(t, 3 * q + 2);
      if (std::isnan(w_layer[l])) w_layer[l] = w;
      if (!(std::abs(w - w_layer[l]) <= w_tol)) {
        res.status = Status::Error(StatusCode::InvalidArgument,
                                   "texture optimizer: tet " + std::to_string(t) + " has a layer-" + std::to_string(l) +
                                       " texture corner off the plane w = " + std::to_string(w_layer[l]) +
                                       " (the texture space must be layered, as 'uv' or 'lscm'; 'intrinsic' is not)");
        return res;
      }
    }

  // Charts from the layer-0 corners: per face, its base vertices and their (u, v).
  auto face_of = [&](int t) { return face_of_tet(shell, t); };
  std::vector<std::array<int, 3>> fv(F, {-1, -1, -1});
  std::vector<std::array<std::array<double, 2>, 3>> fuv(F);
  for (int t = 0; t < nt; ++t) {
    const int f = face_of(t);
    if (f < 0 || f >= F) continue;
    for (int q = 0; q < 4; ++q) {
      const int g = shell.T(t, q);
      if (g >= n) continue;
      int s = 0;
      while (s < 3 && fv[f][s] != -1 && fv[f][s] != g) ++s;
      if (s < 3 && fv[f][s] == -1) {
        fv[f][s] = g;
        fuv[f][s] = {TC(t, 3 * q), TC(t, 3 * q + 1)};
      }
    }
  }
  DisjointSets sets(F);
  // Edge incidences (a < b, face, uv at a, uv at b), sorted by edge.
  struct EdgeUse {
    int a, b, f;
    std::array<double, 4> uv;
  };
  std::vector<EdgeUse> uses;
  uses.reserve(3 * F);
  for (int f = 0; f < F; ++f)
    for (int s = 0; s < 3; ++s) {
      int sa = s, sb = (s + 1) % 3;
      if (fv[f][sa] < 0 || fv[f][sb] < 0) continue;
      if (fv[f][sa] > fv[f][sb]) std::swap(sa, sb);
      uses.push_back({fv[f][sa], fv[f][sb], f, {fuv[f][sa][0], fuv[f][sa][1], fuv[f][sb][0], fuv[f][sb][1]}});
    }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return std::tie(x.a, x.b, x.f) < std::tie(y.a, y.b, y.f);
  });
  for (size_t i = 0; i < uses.size();) {
    size_t j = i;
    while (j < uses.size() && uses[j].a == uses[i].a && uses[j].b == uses[i].b) ++j;
    for (size_t x = i; x < j; ++x)
      for (size_t y = x + 1; y < j; ++y)
        if (uses[x].uv == uses[y].uv) sets.unite(uses[x].f, uses[y].f);
    i = j;
  }
  std::vector<int> chart(F, -1);
  int charts = 0;
  {
    std::vector<int> id(F, -1);
    for (int f = 0; f < F; ++f) {
      const int r = sets.find(f);
      if (id[r] < 0) id[r] = charts++;
      chart[f] = id[r];
    }
  }
  res.charts = charts;
  // Chart-boundary vertices: endpoints of edges no other face of the chart shares with the same
  // UVs — the chart's border, and seams along which a chart meets itself (a cut cylinder: the
  // vertex has two UVs in one chart; such seam vertices are held, both copies stay as they are).
  std::unordered_set<long long> boundary;  // chart * n + base vertex
  for (size_t i = 0; i < uses.size();) {
    size_t j = i;
    while (j < uses.size() && uses[j].a == uses[i].a && uses[j].b == uses[i].b) ++j;
    for (size_t x = i; x < j; ++x) {
      int same = 0;
      for (size_t y = i; y < j; ++y)
        if (chart[uses[y].f] == chart[uses[x].f] && uses[y].uv == uses[x].uv) ++same;
      if (same == 1) {
        boundary.insert(static_cast<long long>(chart[uses[x].f]) * n + uses[x].a);
        boundary.insert(static_cast<long long>(chart[uses[x].f]) * n + uses[x].b);
      }
    }
    i = j;
  }

  // Texture vertices of the movable layers: one per (chart, layer, base vertex).
  std::unordered_map<long long, int> group_of;
  std::vector<std::vector<Corner>> corners;
  std::vector<int> group_layer;
  std::unordered_set<long long> fixed_seen;
  for (int t = 0; t < nt; ++t) {
    const int f = face_of(t);
    for (int q = 0; q < 4; ++q) {
      const int g = shell.T(t, q), l = g / n, i = g % n;
      if (l == 0 || (!options.all_layers && l != k)) continue;
      const int c = (f >= 0 && f < F) ? chart[f] : -1;
      const long long key = (static_cast<long long>(c) * (k + 1) + l) * n + i;
      if (c < 0 || boundary.count(static_cast<long long>(c) * n + i)) {
        fixed_seen.insert(key);
        continue;
      }
      auto it = group_of.find(key);
      int gid;
      if (it == group_of.end()) {
        gid = static_cast<int>(corners.size());
        group_of.emplace(key, gid);
        corners.emplace_back();
        group_layer.push_back(l);
      } else {
        gid = it->second;
      }
      corners[gid].push_back({t, q});
    }
  }
  const int ng = static_cast<int>(corners.size());
  res.movable_vertices = ng;
  res.fixed_boundary_vertices = static_cast<int>(fixed_seen.size());

  // Current position of each texture vertex; its corners must agree.
  std::vector<std::array<double, 2>> pos(ng);
  std::vector<double> radius(ng, 0.0);
  for (int gid = 0; gid < ng; ++gid) {
    const Corner c0 = corners[gid][0];
    pos[gid] = {TC(c0.tet, 3 * c0.q), TC(c0.tet, 3 * c0.q + 1)};
    double len = 0;
    int cnt = 0;
    for (const Corner& c : corners[gid]) {
      const double du = TC(c.tet, 3 * c.q) - pos[gid][0], dv = TC(c.tet, 3 * c.q + 1) - pos[gid][1];
      const double scale = 1e-12 * (1.0 + std::abs(pos[gid][0]) + std::abs(pos[gid][1]));
      if (std::abs(du) > scale || std::abs(dv) > scale) {
        res.status = Status::Error(StatusCode::InvalidArgument,
                                   "texture optimizer: tet " + std::to_string(c.tet) + " disagrees with tet " +
                                       std::to_string(c0.tet) + " on the (u, v) of shell vertex " +
                                       std::to_string(shell.T(c.tet, c.q)) + " within one chart");
        res.status.at_vertex(shell.T(c.tet, c.q) % n);
        return res;
      }
      // Local edge length: UV distances to the other corners of the same layer.
      for (int r = 0; r < 4; ++r) {
        if (r == c.q || shell.T(c.tet, r) / n != group_layer[gid]) continue;
        len += std::hypot(TC(c.tet, 3 * r) - pos[gid][0], TC(c.tet, 3 * r + 1) - pos[gid][1]);
        ++cnt;
      }
    }
    radius[gid] = cnt > 0 ? options.radius * len / cnt : 0.0;
  }

  // Fixed per-tet data: Q and V(T); cached terms.
  std::vector<std::array<double, 9>> Q(nt);
  std::vector<double> vol(nt);
  for (int t = 0; t < nt; ++t) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) Q[t][3 * r + c] = shell.X(shell.T(t, c + 1), r) - shell.X(shell.T(t, 0), r);
    vol[t] = std::abs(det3(Q[t].data())) / 6.0;  // V(T)
  }
  std::vector<TetTerm> term(nt);
  double s1 = 0, s2 = 0, s3 = 0;
  auto recompute = [&]() {
    s1 = s2 = s3 = 0;
    for (int t = 0; t < nt; ++t) {
      term[t] = tet_term(&TC(t, 0), Q[t].data(), vol[t]);
      s1 += term[t].c1;
      s2 += vol[t];
      s3 += term[t].c3;
    }
  };
  recompute();
  auto good = [&](int t, double det_p) { return orient[t] * det_p > 0; };

  // Evaluates moving texture vertex gid to (u, v): the new global L2n (+inf when an incident
  // texture tet that was not inverted becomes inverted), and the new sums through *d1, *d3.
  std::vector<TetTerm> trial;
  auto evaluate = [&](int gid, double u, double v, double* d1, double* d3) {
    double a1 = 0, a3 = 0;
    trial.resize(corners[gid].size());
    for (size_t j = 0; j < corners[gid].size(); ++j) {
      const Corner& c = corners[gid][j];
      double p[12];
      std::copy(&TC(c.tet, 0), &TC(c.tet, 0) + 12, p);
      p[3 * c.q] = u;
      p[3 * c.q + 1] = v;
      trial[j] = tet_term(p, Q[c.tet].data(), vol[c.tet]);
      if (good(c.tet, term[c.tet].det_p) && !good(c.tet, trial[j].det_p)) return kInf;
      a1 += trial[j].c1 - term[c.tet].c1;
      a3 += trial[j].c3 - term[c.tet].c3;
    }
    *d1 = a1;
    *d3 = a3;
    return l2n(s1 + a1, s2, s3 + a3);
  };

  std::mt19937_64 rng(options.seed);
  std::vector<char> moved(ng, 0);
  std::vector<int> order(ng);
  std::vector<double> local(ng);
  const double phi = (std::sqrt(5.0) - 1.0) / 2.0;
  long long visited = 0;
  const long long total_visits = static_cast<long long>(ng) * options.iterations;
  for (int it = 0; it < options.iterations && !res.aborted; ++it) {
    if (progress.should_abort()) {
      res.aborted = true;
      break;
    }
    // spec §7: sort the movable vertices by their local L2 stretch, decreasing.
    for (int gid = 0; gid < ng; ++gid) {
      double a = 0, b = 0;
      for (const Corner& c : corners[gid]) {
        a += term[c.tet].c1;
        b += vol[c.tet];
      }
      local[gid] = b > 0 ? std::sqrt(a / b) : 0.0;
    }
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return local[x] > local[y]; });
    for (int gid : order) {
      if ((++visited & 63) == 0) {
        if (progress.should_abort()) {
          res.aborted = true;
          break;
        }
        progress(total_visits > 0 ? static_cast<double>(visited) / total_visits : 1.0, "optimize texture");
      }
      double f_cur = l2n(s1, s2, s3);
      for (int d = 0; d < options.directions; ++d) {
        const double ang = 2.0 * kPi * uniform01(rng);
        const double du = std::cos(ang), dv = std::sin(ang);
        const double u0 = pos[gid][0], v0 = pos[gid][1];
        // det P is affine in the moving corner: the texture tets stay uninverted on [0, tmax).
        double tmax = radius[gid];
        for (const Corner& c : corners[gid]) {
          if (!good(c.tet, term[c.tet].det_p)) continue;
          double p[12];
          std::copy(&TC(c.tet, 0), &TC(c.tet, 0) + 12, p);
          p[3 * c.q] = u0 + du;
          p[3 * c.q + 1] = v0 + dv;
          const double slope = orient[c.tet] * (tet_term(p, Q[c.tet].data(), vol[c.tet]).det_p - term[c.tet].det_p);
          if (slope < 0) tmax = std::min(tmax, orient[c.tet] * term[c.tet].det_p / -slope);
        }
        if (!(tmax > 0)) continue;
        // Golden-section (bisection) line search on [0, tmax] for the lowest global L2n.
        double best = f_cur, best_t = 0, d1 = 0, d3 = 0;
        auto probe = [&](double s) {
          double e1, e3;
          const double f = evaluate(gid, u0 + s * du, v0 + s * dv, &e1, &e3);
          if (f < best) {
            best = f;
            best_t = s;
          }
          return f;
        };
        double a = 0, b = tmax;
        double x1 = b - phi * (b - a), x2 = a + phi * (b - a);
        double f1 = probe(x1), f2 = probe(x2);
        for (int s = 2; s < options.line_search_steps; ++s) {
          if (f1 <= f2) {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - phi * (b - a);
            f1 = probe(x1);
          } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + phi * (b - a);
            f2 = probe(x2);
          }
        }
        if (!(best_t > 0) || !(best < f_cur)) continue;
        // Accept: recompute the move's exact deltas, update sums, cached terms and corners.
        const double nu = u0 + best_t * du, nv = v0 + best_t * dv;
        const double f_new = evaluate(gid, nu, nv, &d1, &d3);
        if (!(f_new < f_cur)) continue;
        for (size_t j = 0; j < corners[gid].size(); ++j) {
          const Corner& c = corners[gid][j];
          term[c.tet] = trial[j];
          TC(c.tet, 3 * c.q) = nu;
          TC(c.tet, 3 * c.q + 1) = nv;
        }
        s1 += d1;
        s3 += d3;
        pos[gid] = {nu, nv};
        moved[gid] = 1;
        ++res.accepted_moves;
        f_cur = f_new;
        if (options.record_moves) res.accepted_l2n.push_back(f_new);
      }
    }
    if (res.aborted) break;
    recompute();  // exact sums from scratch (removes incremental rounding drift)
    res.l2n_per_iteration.push_back(l2n(s1, s2, s3));
    res.iterations = it + 1;
  }
  res.moved_vertices = static_cast<int>(std::count(moved.begin(), moved.end(), 1));
  Shell out = shell;
  out.texture_corners = TC;
  res.after = finalize_stretch(stretch_sums(compute_tet_stretch(out)));
  res.texture_corners = std::move(TC);
  if (res.aborted) res.status = Status::Error(StatusCode::Aborted, "texture optimizer: aborted");
  progress(1.0, "optimize texture");
  res.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return res;
}

}  // namespace shellmaps
