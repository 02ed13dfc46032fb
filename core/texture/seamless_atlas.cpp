// A seamless atlas by rigid chart moves, one scale and whole-tile packing (spec §10).
#include "core/texture/seamless_atlas.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <queue>
#include <string>
#include <utility>
#include <vector>

#include "core/mesh/uv_charts.h"
#include "core/mesh/vertex_normals.h"
#include "core/stretch/chart_stretch.h"
#include "core/texture/cross_field.h"
#include "core/texture/field_cones.h"
#include "core/texture/seam_constraints.h"
#include "core/texture/seamless_solve.h"
#include "core/texture/whole_tile_packing.h"

namespace shellmaps {
namespace {

using C = std::complex<double>;
C z(const Eigen::Vector2d& p) { return {p.x(), p.y()}; }
C quarter_turns(int k) { return std::polar(1.0, k * M_PI / 2); }
int nearest_quarter(C w) { return ((static_cast<int>(std::lround(std::arg(w) / (M_PI / 2))) % 4) + 4) % 4; }

struct Seam {
  int a, b;     // charts of face_a and face_b
  C a0, a1, b0, b1;
  double length;
};

// One re-solve from `layout` (UV units) with the given turns (nullptr: those of the layout),
// again one translation at a time when it flips and that is affordable.
SeamlessSolve solve_from(const TriMesh& mesh, const MatrixX6d& layout, double tile, const SeamlessOptions& options,
                         const SeamTurns* turns, bool retry) {
  const MatrixX6d reference = layout / tile;
  SeamlessSolveOptions so;
  so.rounding_batch = options.rounding_batch;
  SeamlessSolve s = seamless_solve(mesh, reference, so, turns);
  if (retry && s.status.ok() && s.flipped_faces > 0 && so.rounding_batch > 0 && s.translations <= options.retry_translations) {
    so.rounding_batch = 0;  // more conservative: one translation per re-solve
    SeamlessSolve again = seamless_solve(mesh, reference, so, turns);
    again.solves += s.solves;
    if (again.status.ok() && again.flipped_faces < s.flipped_faces) s = std::move(again);
  }
  return s;
}

bool flip_free(const SeamlessSolve& s) { return s.status.ok() && s.flipped_faces == 0; }

// The input UVs with every chart turned about the origin by its rotation and scaled.
MatrixX6d turned_charts(const TriMesh& mesh, const UVCharts& charts, const std::vector<double>& rotation, double scale) {
  MatrixX6d uv = mesh.UV;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const C turn = scale * std::polar(1.0, rotation[static_cast<size_t>(charts.face_chart[f])]);
    for (int k = 0; k < 3; ++k) {
      const C p = turn * C(mesh.UV(f, 2 * k), mesh.UV(f, 2 * k + 1));
      uv(f, 2 * k) = p.real();
      uv(f, 2 * k + 1) = p.imag();
    }
  }
  return uv;
}

// Replaces r.uv (the rigid layout) by the seamless re-solve unless it flips UV triangles: first
// with the cross field's turns and cuts from the input charts turned to follow the field (every
// field solved without stiffening or untangling, the flip-free ones competing on stretch, then
// the flipped ones untangled with their integers held), then with the rigid layout's own turns.
void solve_seamless(const TriMesh& mesh, double tile, const SeamlessOptions& options, const UVCharts& charts,
                    SeamlessAtlas& r) {
  if (options.cross_field) {
    // A tile's side in mesh units (the atlas' UV area against the surface's), and the fields
    // of the surface as it is and smoothed at a few cone spacings.
    double uv_area = 0;
    for (int f = 0; f < mesh.num_faces(); ++f) uv_area += std::abs(signed_uv_area(mesh, f));
    const double tile_length = uv_area > 0 ? tile * r.scale * std::sqrt(face_areas(mesh).sum() / uv_area) : 0.0;
    std::vector<double> lengths{0.0};
    for (double times : {1.0, 2.0, 0.5})
      if (options.cone_spacing * tile_length > 0) lengths.push_back(times * options.cone_spacing * tile_length);
    struct Candidate {
      SeamlessSolve solve;
      MatrixX6d reference;
      FieldCones cones;
      SeamConstraints constraints;  // of reference and the cones' turns: the solve's, and the untangling's
      int singularities = 0;
    };
    std::vector<Candidate> flipped;
    double kept_l2 = 0;
    // The distortion a flip-free re-solve would leave (the candidates compete on it).
    const auto chart_l2 = [&mesh](const SeamlessSolve& s) {
      TriMesh out = mesh;
      out.UV = s.uv;
      return compute_chart_stretch(out).l2;
    };
    const auto keep = [&r, &kept_l2](Candidate& c, double l2) {
      r.solve = std::move(c.solve);
      kept_l2 = l2;
      r.field_turns = true;
      r.field_singularities = c.singularities;
      r.cut_vertices = static_cast<int>(c.cones.cut_vertices.size());
    };
    for (const CrossField& field : cone_fields(mesh, lengths)) {
      if (r.cone_attempts == options.cone_attempts) break;
      ++r.cone_attempts;
      Candidate c;
      c.cones = field_cones(mesh, charts.face_chart, charts.count, field);
      c.reference = turned_charts(mesh, charts, c.cones.chart_rotation, r.scale) / tile;
      SeamlessSolveOptions so;
      so.rounding_batch = options.rounding_batch;
      so.stiffening_rounds = 0;
      so.untangle = false;
      c.constraints = seam_constraints(mesh, c.reference, &c.cones.turns);
      c.solve = seamless_solve(mesh, c.constraints, c.reference, so);
      c.singularities = static_cast<int>(field.singularities.size());
      if (!c.solve.status.ok()) continue;
      if (!flip_free(c.solve)) {
        flipped.push_back(std::move(c));
        continue;
      }
      const double l2 = chart_l2(c.solve);
      if (!r.field_turns || l2 < kept_l2) keep(c, l2);
    }
    // The flipped ones untangled, the fewest cones and then flips first: where some field was
    // flip-free, those with no more cones than the one kept compete with it on stretch; where
    // none was, the first flip-free one is kept.
    const bool had_flip_free = r.field_turns;
    std::stable_sort(flipped.begin(), flipped.end(), [](const Candidate& a, const Candidate& b) {
      return a.solve.cones != b.solve.cones ? a.solve.cones < b.solve.cones : a.solve.flipped_faces < b.solve.flipped_faces;
    });
    for (Candidate& c : flipped) {
      if (had_flip_free && c.solve.cones > r.solve.cones) continue;
      untangle_seamless_solve(mesh, c.constraints, SeamlessUntangleOptions{}, c.solve);
      const double l2 = flip_free(c.solve) ? chart_l2(c.solve) : 0.0;
      const bool better = !r.field_turns || (flip_free(c.solve) && (!flip_free(r.solve) || l2 < kept_l2)) ||
                          (!flip_free(r.solve) && c.solve.flipped_faces < r.solve.flipped_faces);
      if (better) keep(c, l2);
      if (!had_flip_free && flip_free(r.solve)) break;
    }
  }
  if (!r.field_turns || !flip_free(r.solve)) {
    SeamlessSolve rigid_turns = solve_from(mesh, r.uv, tile, options, nullptr, true);
    if (!r.field_turns || flip_free(rigid_turns) || !r.solve.status.ok() ||
        (rigid_turns.status.ok() && rigid_turns.flipped_faces < r.solve.flipped_faces)) {
      r.solve = std::move(rigid_turns);
      r.field_turns = false;
    }
  }
  const SeamlessSolve& s = r.solve;
  if (!s.status.ok()) {
    r.warning = "the seamless re-solve failed (" + s.status.message + "); kept the rigid layout";
  } else if (s.flipped_faces > 0) {
    r.warning = "the seamless re-solve flipped " + std::to_string(s.flipped_faces) +
                " UV triangles near its " + std::to_string(s.cones) +
                " cones; kept the rigid layout (not seamless; a smaller tile leaves the cones more room)";
  } else {
    r.uv = tile * s.uv;
    r.solved = true;
  }
  r.solve.uv.resize(0, 6);
  r.solve.values.resize(0);
}

}  // namespace

SeamlessAtlas seamless_atlas(const TriMesh& mesh, double tile, const SeamlessOptions& options) {
  SeamlessAtlas r;
  if (!mesh.has_uv()) {
    r.status = Status::Error(StatusCode::InvalidArgument, "the mesh has no UVs: build an atlas first");
    return r;
  }
  if (!(tile > 0) || !std::isfinite(tile)) {
    r.status = Status::Error(StatusCode::InvalidArgument, "the tile size must be > 0");
    return r;
  }
  const UVCharts charts = compute_uv_charts(mesh);
  const int n = charts.count;
  r.charts = n;
  r.before = seam_residual(mesh.F, mesh.UV, tile);
  std::vector<Seam> seams;
  std::vector<std::vector<int>> around(static_cast<size_t>(n));  // chart -> its seams
  for (const SeamEdgeUV& e : seam_edges_of(mesh.F, mesh.UV)) {
    Seam s{charts.face_chart[e.face_a], charts.face_chart[e.face_b], z(e.a0), z(e.a1), z(e.b0), z(e.b1), 0.0};
    s.length = 0.5 * (std::abs(s.a1 - s.a0) + std::abs(s.b1 - s.b0));
    if (!(s.length > 0)) continue;
    around[static_cast<size_t>(s.a)].push_back(static_cast<int>(seams.size()));
    if (s.b != s.a) around[static_cast<size_t>(s.b)].push_back(static_cast<int>(seams.size()));
    seams.push_back(s);
  }
  // Each seam seen from chart c: (c's copy, the other chart's copy, the other chart).
  auto from = [](const Seam& s, int c, C& p0, C& p1, C& q0, C& q1) {
    if (s.a == c) p0 = s.a0, p1 = s.a1, q0 = s.b0, q1 = s.b1;
    else p0 = s.b0, p1 = s.b1, q0 = s.a0, q1 = s.a1;
    return s.a == c ? s.b : s.a;
  };
  // 1. Rotations down a spanning tree (breadth first): rho_b = rho_a - arg(w) mod 90 degrees,
  // w the turn from a's copy of a seam to b's, averaged over their seams in 4x angle space.
  std::vector<double> rho(static_cast<size_t>(n), 0.0);
  std::vector<int> parent(static_cast<size_t>(n), -2), order, component(static_cast<size_t>(n), -1);
  for (int root = 0; root < n; ++root) {
    if (parent[static_cast<size_t>(root)] != -2) continue;
    parent[static_cast<size_t>(root)] = -1;
    component[static_cast<size_t>(root)] = root;
    std::queue<int> q;
    q.push(root);
    while (!q.empty()) {
      const int c = q.front();
      q.pop();
      order.push_back(c);
      std::vector<int> next;
      for (int si : around[static_cast<size_t>(c)]) {
        C p0, p1, q0, q1;
        const int d = from(seams[static_cast<size_t>(si)], c, p0, p1, q0, q1);
        if (parent[static_cast<size_t>(d)] != -2) continue;
        C sum(0, 0);
        for (int sj : around[static_cast<size_t>(d)]) {
          C r0, r1, t0, t1;
          if (from(seams[static_cast<size_t>(sj)], d, r0, r1, t0, t1) != c || c == d) continue;
          // d's copy turned by rho_d should match c's copy turned by rho_c, mod 90 degrees.
          const double want = rho[static_cast<size_t>(c)] + std::arg((t1 - t0) / (r1 - r0));
          sum += seams[static_cast<size_t>(sj)].length * std::polar(1.0, 4 * want);
        }
        rho[static_cast<size_t>(d)] = std::arg(sum) / 4;
        parent[static_cast<size_t>(d)] = c;
        component[static_cast<size_t>(d)] = root;
        q.push(d);
      }
    }
  }
  // 2. Per component, the rotation aligning the charts' own periods with the axes, and the
  // scale making the longest period whole tiles.
  std::vector<C> align(static_cast<size_t>(n), C(0, 0));
  double longest = 0;
  for (const Seam& s : seams) {
    if (s.a != s.b) continue;
    const C period = std::polar(1.0, rho[static_cast<size_t>(s.a)]) * (0.5 * (s.b0 + s.b1 - s.a0 - s.a1));
    if (std::abs(period) == 0) continue;
    align[static_cast<size_t>(component[static_cast<size_t>(s.a)])] +=
        s.length * std::pow(period / std::abs(period), 4);
    longest = std::max(longest, std::abs(period));
  }
  for (int c = 0; c < n; ++c) {
    const C a = align[static_cast<size_t>(component[static_cast<size_t>(c)])];
    if (std::abs(a) > 0) rho[static_cast<size_t>(c)] -= std::arg(a) / 4;
  }
  if (longest > 0) r.scale = tile * std::max(1.0, std::round(longest / tile)) / longest;
  // 3. Rotate and scale every chart, then translations down the tree: tau_d makes d's seams
  // with its parent c (turned by their common quarter turn k) whole-tile translations.
  r.uv = mesh.UV;
  std::vector<C> turn(static_cast<size_t>(n));
  for (int c = 0; c < n; ++c) turn[static_cast<size_t>(c)] = r.scale * std::polar(1.0, rho[static_cast<size_t>(c)]);
  std::vector<C> tau(static_cast<size_t>(n), C(0, 0));
  for (int d : order) {
    const int c = parent[static_cast<size_t>(d)];
    if (c < 0) continue;
    C votes(0, 0), shift(0, 0);
    double weight = 0;
    for (int pass = 0; pass < 2; ++pass)
      for (int sj : around[static_cast<size_t>(d)]) {
        C r0, r1, t0, t1;
        if (from(seams[static_cast<size_t>(sj)], d, r0, r1, t0, t1) != c) continue;
        // New coordinates: c's copy t' = turn_c t + tau_c, d's copy r' = turn_d r + tau_d.
        const C tc0 = turn[static_cast<size_t>(c)] * t0 + tau[static_cast<size_t>(c)],
                tc1 = turn[static_cast<size_t>(c)] * t1 + tau[static_cast<size_t>(c)];
        const C rd0 = turn[static_cast<size_t>(d)] * r0, rd1 = turn[static_cast<size_t>(d)] * r1;
        const double w = seams[static_cast<size_t>(sj)].length;
        if (pass == 0) {
          votes += w * std::polar(1.0, 4 * std::arg((tc1 - tc0) / (rd1 - rd0)));
          continue;
        }
        // d's copy, turned by k, lands on c's: i^k (rd + tau_d) = tc  =>  tau_d = i^-k tc - rd.
        const C back = quarter_turns(-nearest_quarter(std::polar(1.0, std::arg(votes) / 4)));
        shift += w * (0.5 * (back * tc0 - rd0 + back * tc1 - rd1));
        weight += w;
      }
    tau[static_cast<size_t>(d)] = weight > 0 ? shift / weight : C(0, 0);
  }
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const int c = charts.face_chart[f];
    for (int k = 0; k < 3; ++k) {
      const C p = turn[static_cast<size_t>(c)] * C(mesh.UV(f, 2 * k), mesh.UV(f, 2 * k + 1)) + tau[static_cast<size_t>(c)];
      r.uv(f, 2 * k) = p.real();
      r.uv(f, 2 * k + 1) = p.imag();
    }
  }
  // 4. The seamless re-solve from there (spec §10), kept when it flips nothing.
  if (options.solve) solve_seamless(mesh, tile, options, charts, r);
  // 5. Whole-tile shifts into a shelf layout of cells (in tiles), one chart per cell.
  pack_by_whole_tiles(charts.face_chart, n, tile, r.uv);
  r.after = seam_residual(mesh.F, r.uv, tile);
  TriMesh out = mesh;
  r.l2_stretch_before = compute_chart_stretch(out).l2;
  out.UV = r.uv;
  r.l2_stretch_after = compute_chart_stretch(out).l2;
  return r;
}

}  // namespace shellmaps
