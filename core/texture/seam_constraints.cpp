// Seam constraints of a seamless parametrization by Gaussian elimination (spec §10).
#include "core/texture/seam_constraints.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <map>
#include <queue>
#include <utility>

#include "core/base/disjoint_sets.h"
#include "core/base/edge_key.h"

namespace shellmaps {
namespace {

using C = std::complex<double>;
using Row = std::vector<LinearTerm>;

// Sorts by unknown, adds up repeats, drops zeros (coefficients are small rationals: exact).
void compact(Row& r) {
  std::sort(r.begin(), r.end(), [](const LinearTerm& a, const LinearTerm& b) { return a.var < b.var; });
  size_t out = 0;
  for (size_t i = 0; i < r.size();) {
    LinearTerm t = r[i++];
    while (i < r.size() && r[i].var == t.var) t.coef += r[i++].coef;
    if (std::abs(t.coef) > 1e-9) r[out++] = t;
  }
  r.resize(out);
}

// Gaussian elimination of sparse rows sum coef x = 0: each row, rewritten over the unknowns
// still free, eliminates one of them (a UV if it has any, the largest coefficient; else a
// translation of coefficient +-1, the newest). Eliminated unknowns keep their expression,
// brought up to date when read (path compression, as in union-find).
class Elimination {
 public:
  Elimination(int unknowns, int uv_unknowns) : expr_(static_cast<size_t>(unknowns)), gone_(static_cast<size_t>(unknowns), 0), uv_(uv_unknowns) {}

  bool eliminated(int v) const { return gone_[static_cast<size_t>(v)] != 0; }

  const Row& resolve(int v) {
    Row& e = expr_[static_cast<size_t>(v)];
    if (std::none_of(e.begin(), e.end(), [&](const LinearTerm& t) { return eliminated(t.var); })) return e;
    Row out;
    for (const LinearTerm& t : Row(e)) {
      if (!eliminated(t.var)) {
        out.push_back(t);
        continue;
      }
      for (const LinearTerm& s : resolve(t.var)) out.push_back({s.var, t.coef * s.coef});
    }
    compact(out);
    expr_[static_cast<size_t>(v)] = std::move(out);
    return expr_[static_cast<size_t>(v)];
  }

  void add_row(const Row& row) {
    Row r;
    for (const LinearTerm& t : row) {
      if (!eliminated(t.var)) {
        r.push_back(t);
        continue;
      }
      for (const LinearTerm& s : resolve(t.var)) r.push_back({s.var, t.coef * s.coef});
    }
    compact(r);
    if (r.empty()) return;  // implied by earlier rows
    int pivot = -1;
    for (size_t i = 0; i < r.size(); ++i)
      if (r[i].var < uv_ && (pivot < 0 || std::abs(r[i].coef) >= std::abs(r[static_cast<size_t>(pivot)].coef)))
        pivot = static_cast<int>(i);
    if (pivot < 0) {
      for (size_t i = 0; i < r.size(); ++i)
        if (std::abs(std::abs(r[i].coef) - 1) < 1e-12) pivot = static_cast<int>(i);
      if (pivot < 0) {
        ++non_unit_pivots;
        pivot = static_cast<int>(r.size()) - 1;
      }
    }
    const LinearTerm p = r[static_cast<size_t>(pivot)];
    Row e;
    for (const LinearTerm& t : r)
      if (t.var != p.var) e.push_back({t.var, -t.coef / p.coef});
    expr_[static_cast<size_t>(p.var)] = std::move(e);
    gone_[static_cast<size_t>(p.var)] = 1;
  }

  int non_unit_pivots = 0;

 private:
  std::vector<Row> expr_;
  std::vector<char> gone_;
  int uv_;
};

struct Seam {
  int fa, fb, v[2], ta[2], tb[2];
  C a[2], b[2];
  int k = 0;
};

C corner_uv(const MatrixX6d& uv, int f, int j) { return {uv(f, 2 * j), uv(f, 2 * j + 1)}; }
int corner_of(const TriMesh& m, int f, int v) { return m.F(f, 0) == v ? 0 : m.F(f, 1) == v ? 1 : 2; }
// i^k as the matrix [[c, -s], [s, c]].
void quarter(int k, double& c, double& s) {
  static const double cs[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  c = cs[k][0];
  s = cs[k][1];
}

}  // namespace

SeamConstraints seam_constraints(const TriMesh& mesh, const MatrixX6d& uv, const SeamTurns* turns) {
  SeamConstraints out;
  const int m = mesh.num_faces();
  std::map<std::pair<int, int>, std::vector<int>> edge_faces;
  for (int f = 0; f < m; ++f)
    for (int j = 0; j < 3; ++j) {
      const int a = mesh.F(f, j), b = mesh.F(f, (j + 1) % 3);
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  // Texture vertices: corners of one base vertex joined across edges where their UVs agree.
  DisjointSets sets(3 * m);
  auto is_cut = [&](const std::pair<int, int>& edge) {
    return turns != nullptr && turns->cuts.count(edge_key(edge.first, edge.second)) != 0;
  };
  for (const auto& [edge, faces] : edge_faces) {
    if (faces.size() != 2 || is_cut(edge)) continue;
    for (int v : {edge.first, edge.second}) {
      const int cf = corner_of(mesh, faces[0], v), cg = corner_of(mesh, faces[1], v);
      if (corner_uv(uv, faces[0], cf) == corner_uv(uv, faces[1], cg)) sets.unite(3 * faces[0] + cf, 3 * faces[1] + cg);
    }
  }
  std::vector<int> tv(static_cast<size_t>(3 * m), -1);
  std::vector<C> tv_uv;
  for (int c = 0; c < 3 * m; ++c) {
    const int root = sets.find(c);
    if (tv[static_cast<size_t>(root)] < 0) {
      tv[static_cast<size_t>(root)] = static_cast<int>(tv_uv.size());
      tv_uv.push_back(corner_uv(uv, root / 3, root % 3));
    }
    tv[static_cast<size_t>(c)] = tv[static_cast<size_t>(root)];
  }
  const int T = static_cast<int>(tv_uv.size());
  out.texture_vertices = T;
  // Seam edges, and the seam of each base edge (for the turns around a vertex).
  std::vector<Seam> seams;
  std::map<std::pair<int, int>, int> seam_of;
  for (const auto& [edge, faces] : edge_faces) {
    if (faces.size() != 2) continue;
    Seam s;
    s.fa = faces[0];
    s.fb = faces[1];
    bool differs = false;
    for (int j = 0; j < 2; ++j) {
      s.v[j] = j == 0 ? edge.first : edge.second;
      const int ca = corner_of(mesh, s.fa, s.v[j]), cb = corner_of(mesh, s.fb, s.v[j]);
      s.ta[j] = tv[static_cast<size_t>(3 * s.fa + ca)];
      s.tb[j] = tv[static_cast<size_t>(3 * s.fb + cb)];
      s.a[j] = corner_uv(uv, s.fa, ca);
      s.b[j] = corner_uv(uv, s.fb, cb);
      differs = differs || s.ta[j] != s.tb[j];
    }
    if (!differs && !is_cut(edge)) continue;
    seam_of[edge] = static_cast<int>(seams.size());
    seams.push_back(s);
  }
  const int E = static_cast<int>(seams.size());
  out.seam_edges = E;
  // Seam curves: edges sharing a pair of distinct texture vertices at a common end, with the
  // relative orientation (+1: the same copy on side a), and one turn per curve.
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> by_pair;  // (ta, tb) sorted -> (seam, +-1)
  for (int e = 0; e < E; ++e)
    for (int j = 0; j < 2; ++j) {
      const Seam& s = seams[static_cast<size_t>(e)];
      if (s.ta[j] == s.tb[j]) continue;
      by_pair[{std::min(s.ta[j], s.tb[j]), std::max(s.ta[j], s.tb[j])}].push_back({e, s.ta[j] < s.tb[j] ? 1 : -1});
    }
  std::vector<std::vector<std::pair<int, int>>> next(static_cast<size_t>(E));
  for (const auto& [pair, list] : by_pair)
    for (size_t i = 1; i < list.size(); ++i) {
      const int rel = list[0].second * list[i].second;
      next[static_cast<size_t>(list[0].first)].push_back({list[i].first, rel});
      next[static_cast<size_t>(list[i].first)].push_back({list[0].first, rel});
    }
  std::vector<int> sign(static_cast<size_t>(E), 0);
  for (int root = 0; root < E; ++root) {
    if (sign[static_cast<size_t>(root)] != 0) continue;
    ++out.seam_curves;
    std::vector<int> curve{root};
    sign[static_cast<size_t>(root)] = 1;
    for (size_t i = 0; i < curve.size(); ++i)
      for (const auto& [d, rel] : next[static_cast<size_t>(curve[i])])
        if (sign[static_cast<size_t>(d)] == 0) {
          sign[static_cast<size_t>(d)] = sign[static_cast<size_t>(curve[i])] * rel;
          curve.push_back(d);
        }
    double votes[4] = {0, 0, 0, 0};  // length-weighted votes for the curve's quarter turn
    for (int e : curve) {
      const Seam& s = seams[static_cast<size_t>(e)];
      const C da = s.a[1] - s.a[0], db = s.b[1] - s.b[0];
      if (std::abs(da) == 0 || std::abs(db) == 0) continue;
      const int q = static_cast<int>(std::lround(sign[static_cast<size_t>(e)] * std::arg(db / da) / (M_PI / 2)));
      votes[((q % 4) + 4) % 4] += 0.5 * (std::abs(da) + std::abs(db));
    }
    const int k = static_cast<int>(std::max_element(votes, votes + 4) - votes);
    for (int e : curve) seams[static_cast<size_t>(e)].k = ((sign[static_cast<size_t>(e)] * k) % 4 + 4) % 4;
  }
  if (turns != nullptr)
    for (Seam& s : seams) {
      auto it = turns->turn.find({s.fa, s.fb});
      int k = 0;
      if (it != turns->turn.end()) {
        k = it->second;
      } else if ((it = turns->turn.find({s.fb, s.fa})) != turns->turn.end()) {
        k = -it->second;
      } else {
        const C da = s.a[1] - s.a[0], db = s.b[1] - s.b[0];
        if (std::abs(da) > 0 && std::abs(db) > 0) k = static_cast<int>(std::lround(std::arg(db / da) / (M_PI / 2)));
      }
      s.k = ((k % 4) + 4) % 4;
    }
  // Cones: interior base vertices whose turns, crossing the seams around them, do not close.
  const int n = mesh.num_vertices();
  std::vector<int> turn(static_cast<size_t>(n), 0);
  std::vector<char> open(static_cast<size_t>(n), 0), used(static_cast<size_t>(n), 0);
  for (int f = 0; f < m; ++f)
    for (int j = 0; j < 3; ++j) {
      const int v = mesh.F(f, j), w = mesh.F(f, (j + 2) % 3);  // leaving f counterclockwise about v
      used[static_cast<size_t>(v)] = 1;
      const std::pair<int, int> key{std::min(v, w), std::max(v, w)};
      if (edge_faces[key].size() != 2) open[static_cast<size_t>(v)] = 1;
      const auto it = seam_of.find(key);
      if (it == seam_of.end()) continue;
      const Seam& s = seams[static_cast<size_t>(it->second)];
      turn[static_cast<size_t>(v)] += s.fa == f ? s.k : -s.k;
    }
  for (int v = 0; v < n; ++v)
    if (used[static_cast<size_t>(v)] && !open[static_cast<size_t>(v)] && ((turn[static_cast<size_t>(v)] % 4) + 4) % 4 != 0)
      ++out.cones;
  // The rows u_b(j) - i^k u_a(j) - t_e = 0, eliminated.
  const int uv_unknowns = 2 * T, total = 2 * T + 2 * E;
  Elimination elim(total, uv_unknowns);
  for (int e = 0; e < E; ++e) {
    const Seam& s = seams[static_cast<size_t>(e)];
    double c, sn;
    quarter(s.k, c, sn);
    for (int j = 0; j < 2; ++j) {
      const int a = 2 * s.ta[j], b = 2 * s.tb[j], t = uv_unknowns + 2 * e;
      elim.add_row({{b, 1}, {a, -c}, {a + 1, sn}, {t, -1}});          // u: b_u - (c a_u - s a_v) - t_u
      elim.add_row({{b + 1, 1}, {a, -sn}, {a + 1, -c}, {t + 1, -1}});  // v: b_v - (s a_u + c a_v) - t_v
    }
  }
  out.non_unit_pivots = elim.non_unit_pivots;
  // Free unknowns and their values in the input layout.
  std::vector<int> free_of(static_cast<size_t>(total), -1);
  for (int x = 0; x < total; ++x) {
    if (elim.eliminated(x)) continue;
    free_of[static_cast<size_t>(x)] = out.unknowns++;
    out.translation.push_back(x >= uv_unknowns ? 1 : 0);
    if (x < uv_unknowns) {
      const C p = tv_uv[static_cast<size_t>(x / 2)];
      out.reference.push_back(x % 2 == 0 ? p.real() : p.imag());
    } else {
      const Seam& s = seams[static_cast<size_t>((x - uv_unknowns) / 2)];
      const C t = s.b[0] - std::pow(C(0, 1), s.k) * s.a[0];
      out.reference.push_back((x - uv_unknowns) % 2 == 0 ? t.real() : t.imag());
    }
  }
  out.corner.resize(static_cast<size_t>(6 * m));
  for (int f = 0; f < m; ++f)
    for (int j = 0; j < 3; ++j)
      for (int a = 0; a < 2; ++a) {
        const int x = 2 * tv[static_cast<size_t>(3 * f + j)] + a;
        Row r = elim.eliminated(x) ? elim.resolve(x) : Row{{x, 1.0}};
        for (LinearTerm& t : r) t.var = free_of[static_cast<size_t>(t.var)];
        out.corner[static_cast<size_t>(6 * f + 2 * j + a)] = std::move(r);
      }
  return out;
}

MatrixX6d corner_uvs(const SeamConstraints& s, const Eigen::VectorXd& values) {
  const Eigen::Index m = static_cast<Eigen::Index>(s.corner.size() / 6);
  MatrixX6d uv(m, 6);
  for (Eigen::Index f = 0; f < m; ++f)
    for (int i = 0; i < 6; ++i) {
      double x = 0;
      for (const LinearTerm& t : s.corner[static_cast<size_t>(6 * f + i)]) x += t.coef * values[t.var];
      uv(f, i) = x;
    }
  return uv;
}

}  // namespace shellmaps
