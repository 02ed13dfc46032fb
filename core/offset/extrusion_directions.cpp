// Extrusion directions and the largest uniform valid thickness (the barrier start).
#include "core/offset/extrusion_directions.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <Eigen/Dense>

#include "core/geometry/exact_predicates.h"
#include "core/offset/extrusion_obstruction.h"
#include "core/geometry/min_norm_point.h"
#include "core/base/parallel_for.h"
#include "core/base/point_incidence.h"
#include "core/shell/pinned_corners.h"
#include "core/shell/prism_split.h"
#include "core/mesh/vertex_normals.h"

namespace shellmaps {
namespace {

double det3(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) { return a.dot(b.cross(c)); }

// Minimum-norm point of {x : n_s . x = 1, s in S} for 1-3 unit normals; false when the
// normals are (nearly) dependent.
bool min_norm_on_planes(const Eigen::Vector3d* n[3], int m, Eigen::Vector3d& x) {
  if (m == 1) {
    x = *n[0];
    return true;
  }
  if (m == 2) {
    const double c = n[0]->dot(*n[1]);
    if (1.0 - c * c < 1e-12) return false;
    x = (*n[0] + *n[1]) / (1.0 + c);
    return true;
  }
  Eigen::Matrix3d N;
  N.row(0) = n[0]->transpose();
  N.row(1) = n[1]->transpose();
  N.row(2) = n[2]->transpose();
  if (std::abs(N.determinant()) < 1e-9) return false;
  x = N.inverse() * Eigen::Vector3d::Ones();  // three independent planes meet in one point
  return true;
}

double eval_cubic(const double c[4], double a) { return c[0] + a * (c[1] + a * (c[2] + a * c[3])); }

// Bisection on [lo, hi] with p(lo) > 0 >= p(hi); returns the last point known positive.
double bisect_root(const double c[4], double lo, double hi) {
  for (int it = 0; it < 80 && hi - lo > 1e-15 * std::max(1.0, hi); ++it) {
    const double mid = 0.5 * (lo + hi);
    if (eval_cubic(c, mid) > 0) lo = mid;
    else hi = mid;
  }
  return lo;
}

}  // namespace

void det_cubic(const Eigen::Vector3d a[3], const Eigen::Vector3d b[3], double c[4]) {
  c[0] = det3(a[0], a[1], a[2]);
  c[1] = det3(b[0], a[1], a[2]) + det3(a[0], b[1], a[2]) + det3(a[0], a[1], b[2]);
  c[2] = det3(a[0], b[1], b[2]) + det3(b[0], a[1], b[2]) + det3(b[0], b[1], a[2]);
  c[3] = det3(b[0], b[1], b[2]);
}

double smallest_positive_cubic_root(const double c[4]) {
  const double inf = std::numeric_limits<double>::infinity();
  if (!(c[0] > 0)) return 0.0;
  if (c[1] >= 0 && c[2] >= 0 && c[3] >= 0) return inf;  // every term grows: no positive root
  // Critical points of p (roots of p' = c1 + 2 c2 a + 3 c3 a^2) split (0, inf) into monotone pieces.
  double crit[2];
  int nc = 0;
  const double A = 3 * c[3], B = 2 * c[2], C = c[1];
  const double scale = std::abs(A) + std::abs(B) + std::abs(C);
  if (std::abs(A) > 1e-14 * scale) {
    const double disc = B * B - 4 * A * C;
    if (disc >= 0) {
      const double sq = std::sqrt(disc);
      const double q = -0.5 * (B + (B >= 0 ? sq : -sq));
      double r0 = q / A, r1 = q != 0 ? C / q : r0;
      if (r0 > r1) std::swap(r0, r1);
      if (r0 > 0) crit[nc++] = r0;
      if (r1 > 0 && r1 != r0) crit[nc++] = r1;
    }
  } else if (std::abs(B) > 0) {
    const double r = -C / B;
    if (r > 0) crit[nc++] = r;
  }
  double lo = 0;
  for (int i = 0; i < nc; ++i) {
    if (eval_cubic(c, crit[i]) <= 0) return bisect_root(c, lo, crit[i]);
    lo = crit[i];
  }
  // Last piece [lo, inf): p is monotone there; it has a root only if p eventually goes negative.
  const double lead = std::abs(c[3]) > 0 ? c[3] : (std::abs(c[2]) > 0 ? c[2] : c[1]);
  if (!(lead < 0)) return inf;
  double hi = std::max(1.0, 2 * lo);
  for (int it = 0; it < 2000 && eval_cubic(c, hi) > 0; ++it) hi *= 2;
  if (eval_cubic(c, hi) > 0) return inf;
  return bisect_root(c, lo, hi);
}

ExtrusionDirections extrusion_directions(const TriMesh& mesh) {
  ExtrusionDirections out;
  const int n = mesh.num_vertices();
  const MatrixX3d fn = face_normals(mesh);
  const MatrixX3d awn = angle_weighted_normals(mesh);
  const PointIncidence at = triangles_at_points(mesh.F, n);  // vertex -> incident faces
  const std::vector<int>& start = at.start;
  const std::vector<int>& faces = at.rows;
  out.d.setZero(n, 3);
  out.min_dot.setZero(n);
  std::vector<char> bad(n, 0);
  parallel_for_blocks(n, 256, 0, [&](long long, long long b, long long e) {
    std::vector<Eigen::Vector3d> nr;
    for (long long i = b; i < e; ++i) {
      const int m = start[i + 1] - start[i];
      if (m == 0) continue;
      nr.clear();
      for (int q = start[i]; q < start[i + 1]; ++q) nr.push_back(fn.row(faces[q]).transpose());
      // QP: min |x|^2 s.t. n_t . x >= 1; the optimum has 1-3 active constraints, so it is the
      // smallest feasible minimum-norm point over all active sets of size 1-3.
      double best = std::numeric_limits<double>::infinity();
      Eigen::Vector3d bx = Eigen::Vector3d::Zero();
      auto feasible = [&](const Eigen::Vector3d& x) {
        for (const auto& nt : nr)
          if (nt.dot(x) < 1 - 1e-10) return false;
        return true;
      };
      auto consider = [&](const Eigen::Vector3d* sel[3], int k) {
        Eigen::Vector3d x;
        if (!min_norm_on_planes(sel, k, x)) return;
        const double q = x.squaredNorm();
        if (q < best && feasible(x)) {
          best = q;
          bx = x;
        }
      };
      for (int a = 0; a < m; ++a) {
        const Eigen::Vector3d* s1[3] = {&nr[a], nullptr, nullptr};
        consider(s1, 1);
        for (int b2 = a + 1; b2 < m; ++b2) {
          const Eigen::Vector3d* s2[3] = {&nr[a], &nr[b2], nullptr};
          consider(s2, 2);
          for (int c = b2 + 1; c < m; ++c) {
            const Eigen::Vector3d* s3[3] = {&nr[a], &nr[b2], &nr[c]};
            consider(s3, 3);
          }
        }
      }
      Eigen::Vector3d d = awn.row(i).transpose();
      if (std::isfinite(best) && bx.norm() > 0) {
        d = bx.normalized();
      } else {
        // Nearly parallel normals make every active set of 1-3 ill-posed (the optimum's
        // planes meet at a grazing angle): the hull's min-norm point is well conditioned there.
        const MinNormPoint p = min_norm_point(nr);
        if (p.x.norm() > 0) {
          d = p.x.normalized();
          best = 1.0 / p.x.squaredNorm();
        }
      }
      double md = std::numeric_limits<double>::infinity();
      for (const auto& nt : nr) md = std::min(md, nt.dot(d));
      out.d.row(i) = d.transpose();
      out.min_dot[i] = md;
      if (!std::isfinite(best) || !(md > 0)) bad[i] = 1;
    }
  });
  for (int i = 0; i < n; ++i)
    if (bad[i]) out.infeasible.push_back(i);
  if (!out.infeasible.empty()) {
    const int v = out.infeasible.front();
    out.status = extrusion_obstruction(
        mesh, fn, std::vector<int>(faces.begin() + start[v], faces.begin() + start[v + 1]), out.infeasible);
  }
  return out;
}

Shell extruded_shell(const TriMesh& mesh, const MatrixX3d& d, const Eigen::VectorXd& h, int layers,
                     const Eigen::VectorXd& s) {
  Shell sh;
  const int n = mesh.num_vertices();
  sh.base_vertices = n;
  sh.base_faces = mesh.num_faces();
  sh.layers = layers;
  sh.height = n ? h.mean() : 0.0;
  sh.X.resize(static_cast<Eigen::Index>(layers + 1) * n, 3);
  for (int l = 0; l <= layers; ++l)
    for (int i = 0; i < n; ++i)
      sh.X.row(static_cast<Eigen::Index>(l) * n + i) =
          mesh.V.row(i) + (static_cast<double>(l) / layers) * s[i] * h[i] * d.row(i);
  sh.T = split_prisms(mesh.F, n, layers, &sh.prism_id, &sh.layer);
  return sh;
}

bool all_tets_positive(const Shell& shell) {
  std::atomic<bool> ok{true};
  parallel_for_blocks(shell.num_tets(), 4096, 0, [&](long long, long long b, long long e) {
    for (long long t = b; t < e && ok.load(std::memory_order_relaxed); ++t) {
      const auto p = [&](int q) -> Eigen::Vector3d { return shell.X.row(shell.T(t, q)).transpose(); };
      if (!is_pinned_tet(shell, t) && orient3d(p(0), p(1), p(2), p(3)) <= 0) ok = false;
    }
  });
  return ok;
}

std::vector<int> nonpositive_tets(const Shell& shell) {
  const int nt = shell.num_tets();
  std::vector<char> bad(static_cast<size_t>(nt), 0);
  parallel_for_blocks(nt, 4096, 0, [&](long long, long long b, long long e) {
    for (long long t = b; t < e; ++t) {
      const auto p = [&](int q) -> Eigen::Vector3d { return shell.X.row(shell.T(t, q)).transpose(); };
      bad[t] = !is_pinned_tet(shell, t) && orient3d(p(0), p(1), p(2), p(3)) <= 0;
    }
  });
  std::vector<int> out;
  for (int t = 0; t < nt; ++t)
    if (bad[t]) out.push_back(t);
  return out;
}

Eigen::VectorXd thickest_extrusion(const TriMesh& mesh, const MatrixX3d& d, const Eigen::VectorXd& h, int layers,
                                   const Eigen::VectorXd& vertex_root, double max_ratio, double lower_factor) {
  const int n = mesh.num_vertices();
  Eigen::VectorXd s(n);
  for (int i = 0; i < n; ++i) s[i] = std::clamp(vertex_root[i], 0.0, 1.0);
  // Lipschitz limit along edges (a few sweeps; each only lowers).
  for (int sweep = 0; sweep < 50; ++sweep) {
    bool changed = false;
    for (int f = 0; f < mesh.num_faces(); ++f)
      for (int j = 0; j < 3; ++j) {
        const int a = mesh.F(f, j), b = mesh.F(f, (j + 1) % 3);
        if (s[a] > max_ratio * s[b]) {
          s[a] = max_ratio * s[b];
          changed = true;
        } else if (s[b] > max_ratio * s[a]) {
          s[b] = max_ratio * s[a];
          changed = true;
        }
      }
    if (!changed) break;
  }
  for (int round = 0;; ++round) {
    const std::vector<int> bad = nonpositive_tets(extruded_shell(mesh, d, h, layers, s));
    if (bad.empty()) break;
    if (round >= 200) {
      const Shell sh = extruded_shell(mesh, d, h, layers, s);
      for (int t : bad)
        for (int q = 0; q < 4; ++q) s[sh.T(t, q) % n] = 0;
      break;
    }
    const Shell sh = extruded_shell(mesh, d, h, layers, s);
    std::vector<char> mark(static_cast<size_t>(n), 0);
    for (int t : bad)
      for (int q = 0; q < 4; ++q)
        if (sh.T(t, q) >= n) mark[sh.T(t, q) % n] = 1;
    for (int i = 0; i < n; ++i)
      if (mark[i]) s[i] *= lower_factor;
  }
  return s;
}

UniformThickness max_uniform_thickness(const TriMesh& mesh, const MatrixX3d& d, const Eigen::VectorXd& h,
                                       int layers) {
  UniformThickness out;
  const int n = mesh.num_vertices();
  const Shell unit = extruded_shell(mesh, d, h, layers, Eigen::VectorXd::Ones(n));
  // Tet t at thickness s: corners v_i + s w_i with w_i = (l / k) h_i d_i; its edge matrix is
  // A + s B (A from the base positions of its corners, B from w), det a cubic in s.
  const int nt = unit.num_tets();
  std::vector<double> root(nt);
  parallel_for_blocks(nt, 4096, 0, [&](long long, long long b, long long e) {
    for (long long t = b; t < e; ++t) {
      if (is_pinned_tet(unit, t)) {  // spec §10: left out, as the validity check leaves it out
        root[t] = std::numeric_limits<double>::infinity();
        continue;
      }
      Eigen::Vector3d base[4], w[4];
      for (int q = 0; q < 4; ++q) {
        const int g = unit.T(t, q);
        base[q] = mesh.V.row(g % n).transpose();
        w[q] = unit.X.row(g).transpose() - base[q];
      }
      Eigen::Vector3d A[3], B[3];
      for (int j = 0; j < 3; ++j) {
        A[j] = base[j + 1] - base[0];
        B[j] = w[j + 1] - w[0];
      }
      double c[4];
      det_cubic(A, B, c);
      if (c[0] > 0) {
        root[t] = smallest_positive_cubic_root(c);
      } else {
        // A tet with two or more corners on the base (det 0 at s = 0): divide out the s factors.
        double cc[4] = {c[1], c[2], c[3], 0.0};
        if (!(cc[0] > 0)) {
          cc[0] = c[2];
          cc[1] = c[3];
          cc[2] = 0;
        }
        root[t] = cc[0] > 0 ? smallest_positive_cubic_root(cc) : 0.0;
      }
    }
  });
  double r = std::numeric_limits<double>::infinity();
  out.vertex_root = Eigen::VectorXd::Constant(n, r);
  for (int t = 0; t < nt; ++t) {
    r = std::min(r, root[t]);
    for (int q = 0; q < 4; ++q) {
      double& vr = out.vertex_root[unit.T(t, q) % n];
      vr = std::min(vr, root[t]);
    }
  }
  out.root_bound = r;
  if (!(r > 0)) return out;
  auto valid = [&](double s) { return all_tets_positive(extruded_shell(mesh, d, h, layers, Eigen::VectorXd::Constant(n, s))); };
  double s = std::min(1.0, r);
  if (valid(s)) {
    out.fraction = s;
    return out;
  }
  double hi = s, lo = 0;
  for (int it = 0; it < 60; ++it) {  // find a certified lower end
    s *= 0.5;
    if (valid(s)) {
      lo = s;
      break;
    }
    hi = s;
  }
  if (lo == 0) return out;
  for (int it = 0; it < 30; ++it) {  // bisection between certified lo and rejected hi
    const double mid = 0.5 * (lo + hi);
    if (valid(mid)) lo = mid;
    else hi = mid;
  }
  out.fraction = lo;
  return out;
}

}  // namespace shellmaps
