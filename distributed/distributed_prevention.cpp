// Spec §5 over MPI ranks: the serial prevention loop (core/generation/intersection_prevention.cpp)
// with every decision that spans vertices of several ranks reduced or exchanged.
#include "distributed/distributed_prevention.h"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <string>
#include <unordered_map>
#include <utility>

#include "core/generation/prevention_brackets.h"
#include "core/mesh/vertex_normals.h"
#include "core/offset/extrusion_directions.h"
#include "core/shell/height_ceiling.h"
#include "core/shell/shell.h"
#include "core/validity/offending_vertices.h"
#include "distributed/collective_status.h"
#include "distributed/rank_exchange.h"
#include "distributed/shared_vertices.h"

namespace shellmaps {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

long long sum_over_ranks(MPI_Comm comm, long long x) {
  long long s = 0;
  MPI_Allreduce(&x, &s, 1, MPI_LONG_LONG, MPI_SUM, comm);
  return s;
}

long long max_over_ranks(MPI_Comm comm, long long x) {
  long long s = 0;
  MPI_Allreduce(&x, &s, 1, MPI_LONG_LONG, MPI_MAX, comm);
  return s;
}

// What the loop knows of the piece: its ranks' shared vertices, which of them it owns (the
// lowest rank holding a vertex counts it), its faces by global id, and the valid directions.
struct PieceContext {
  MPI_Comm comm;
  int rank = 0;
  const TriMesh& piece;
  const std::vector<long long>& gid;
  long long global_faces = 0;
  SharedVertices shared;
  std::vector<char> owned;
  std::unordered_map<long long, int> face_of_gid;
  MatrixX3d unit_normals;
  ExtrusionDirections directions;  // of the piece's vertices, over their whole one-ring
  DistributedPoissonSolver* solver = nullptr;  // kept over the rounds (numbering, pattern, multigrid)
};

// The offset of one round: the distributed solve at absolute heights h, moved back onto the
// ceiling, with the displacements no height can fix redirected. Returns the redirected count
// over all ranks (or -1 with `st` set).
int solve_round(const PieceContext& c, const Eigen::VectorXd& h, int k, const Eigen::VectorXd& radii,
                const DistributedPreventionOptions& options, MatrixX3d& layer_points, DistributedPreventionResult& out,
                Status& st, const PoissonHolds* holds = nullptr) {
  DistributedPoissonResult res = c.solver->solve(c.comm, c.piece, c.gid, h, k, options.solve, holds);
  ++out.figures.iterations;
  st = res.status;
  if (!st.ok()) return -1;
  out.figures.seconds_assemble += res.seconds_number + res.seconds_assemble;
  out.figures.seconds_setup += res.seconds_setup;
  out.figures.seconds_solve += res.seconds_solve;
  out.figures.unknowns = res.unknowns;
  out.figures.cg_iterations += res.iterations[0] + res.iterations[1] + res.iterations[2];
  out.figures.multigrid_setups += res.multigrid_reused ? 0 : 1;
  layer_points = std::move(res.layer_points);
  out.figures.ceiling_clamped = clamp_to_ceiling(c.piece.V, layer_points, radii);  // spec §10
  std::vector<char> bad = invalid_displacement_vertices(c.piece, c.unit_normals, k, layer_points);
  agree_on_shared_flags(c.comm, c.shared, bad);  // a vertex's faces may lie on several ranks
  redirect_displacements(c.piece.V, bad, c.directions, k, layer_points);
  long long mine = 0;
  for (int v = 0; v < c.piece.num_vertices(); ++v) mine += c.owned[v] && bad[v] && c.directions.min_dot[v] > 0;
  return static_cast<int>(sum_over_ranks(c.comm, mine));
}

DistributedValidity detect_round(const PieceContext& c, int k, const MatrixX3d& layer_points,
                                 const std::vector<long long>& face_gid, DistributedPreventionResult& out) {
  const int n = c.piece.num_vertices();
  Shell s;
  s.base_vertices = n;
  s.base_faces = c.piece.num_faces();
  s.layers = k;
  s.X.resize(static_cast<Eigen::Index>(k + 1) * n, 3);
  if (n) {
    s.X.topRows(n) = c.piece.V;
    s.X.bottomRows(static_cast<Eigen::Index>(k) * n) = layer_points;
  }
  DistributedValidity d = distributed_shell_validity(c.comm, s, c.piece.F, c.gid, face_gid, c.global_faces);
  out.figures.seconds_detect += d.seconds;
  return d;
}

// The serial offending_vertices of the whole mesh, on this piece: the faces of the findings go
// to the ranks that own them, and after marking their vertices and after each ring the flags
// agree on every rank that holds the vertex (a vertex's faces may lie on several ranks).
std::vector<char> offending_piece_vertices(const PieceContext& c, const DistributedValidity& det, int ring) {
  int ranks = 1;
  MPI_Comm_size(c.comm, &ranks);
  const long long F = c.global_faces;
  std::vector<std::vector<long long>> send(static_cast<size_t>(ranks));
  std::vector<long long> own;
  for (const auto* pairs : {&det.offset_pairs, &det.base_pairs})
    for (const GlobalFacePair& p : *pairs) {  // offset faces only (layer >= 1), as offending_vertices
      if (p.layer_a >= 1) own.push_back(p.face_a);
      if (p.layer_b >= 1) send[p.rank_b].push_back(p.face_b);
    }
  for (long long t : det.inverted_tets) own.push_back((t / 3) % F);
  for (long long g : det.degenerate_faces) own.push_back(g % F);
  for (const std::vector<long long>& got : exchange_with_ranks(c.comm, send)) own.insert(own.end(), got.begin(), got.end());
  ShellIntersections local;
  local.offending_faces.resize(2);
  for (long long g : own) local.offending_faces[1].push_back(c.face_of_gid.at(g));
  std::vector<char> mark = offending_vertices(c.piece, local, 0);
  agree_on_shared_flags(c.comm, c.shared, mark);
  for (int r = 0; r < ring; ++r) {
    grow_by_face_ring(c.piece, mark);
    agree_on_shared_flags(c.comm, c.shared, mark);
  }
  return mark;
}

// The serial loop's "first offending face" (the lowest offset layer, then the lowest face id),
// over all ranks: its global face id, or -1.
long long first_offending_face(MPI_Comm comm, const DistributedValidity& det, long long F) {
  long long key = LLONG_MAX;
  for (const auto* pairs : {&det.offset_pairs, &det.base_pairs})
    for (const GlobalFacePair& p : *pairs) {
      if (p.layer_a >= 1) key = std::min(key, p.layer_a * F + p.face_a);
      if (p.layer_b >= 1) key = std::min(key, p.layer_b * F + p.face_b);
    }
  for (long long t : det.inverted_tets) key = std::min(key, t / 3 + F);  // face f of layer l + 1
  for (long long g : det.degenerate_faces) key = std::min(key, g);
  long long first = LLONG_MAX;
  MPI_Allreduce(&key, &first, 1, MPI_LONG_LONG, MPI_MIN, comm);
  return first == LLONG_MAX ? -1 : first % F;
}

}  // namespace

DistributedPreventionResult distributed_valid_shell(MPI_Comm comm, const TriMesh& piece,
                                                    const std::vector<long long>& gid,
                                                    const std::vector<long long>& face_gid, long long global_faces,
                                                    const Eigen::VectorXd& requested, int k,
                                                    const DistributedPreventionOptions& options,
                                                    const Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  DistributedPreventionResult out;
  const PreventionOptions& prevention = options.prevention;
  DistributedPoissonSolver solver;
  PieceContext c{comm, 0, piece, gid, global_faces, {}, {}, {}, {}, {}, &solver};
  DistributedPreventionOptions opts = options;  // CG asks the abort flag too
  if (!opts.solve.aborted && progress.aborted) opts.solve.aborted = progress.aborted;
  MPI_Comm_rank(comm, &c.rank);
  const int n = piece.num_vertices(), nf = piece.num_faces();
  auto finish = [&](std::string reason) {
    out.figures.stop_reason = std::move(reason);
    out.figures.seconds = seconds_since(t0);
    return out;
  };

  // 0. The inputs, agreed on: sizes, ascending global ids (the serial split), the ceiling ratio.
  Status st;
  if (static_cast<int>(gid.size()) != n || static_cast<int>(face_gid.size()) != nf || requested.size() != n)
    st = Status::Error(StatusCode::InvalidArgument, "rank " + std::to_string(c.rank) +
                                                        ": the piece, its global ids and heights disagree in size");
  for (int v = 1; v < n && st.ok(); ++v)
    if (gid[v] <= gid[v - 1])
      st = Status::Error(StatusCode::InvalidArgument, "rank " + std::to_string(c.rank) +
                                                          ": the piece's vertices are not in ascending global id");
  if (st.ok() && !(options.max_height_ratio >= 1))
    st = Status::Error(StatusCode::InvalidArgument, "the maximum height ratio must be >= 1 (got " +
                                                        std::to_string(options.max_height_ratio) + ")");
  out.status = agree_across_ranks(comm, st);
  if (!out.status.ok()) return finish("bad input");

  // 1. Shared vertices, owners, and the valid directions over each vertex's whole one-ring.
  c.shared = find_shared_vertices(comm, gid);
  c.owned.assign(static_cast<size_t>(n), 1);
  for (int q = 0; q < c.rank && q < static_cast<int>(c.shared.with.size()); ++q)
    for (int v : c.shared.with[q]) c.owned[v] = 0;
  for (int f = 0; f < nf; ++f) c.face_of_gid[face_gid[f]] = f;
  c.unit_normals = face_normals(piece);
  {
    const ExtrusionDirections halo = extrusion_directions(piece_with_halo(comm, piece, gid, c.shared));
    c.directions.d = halo.d.topRows(n);
    c.directions.min_dot = halo.min_dot.head(n);
    long long worst = LLONG_MAX;  // the lowest global id without a valid direction
    for (int v : halo.infeasible)
      if (v < n) worst = std::min(worst, gid[v]);
    long long first = LLONG_MAX;
    MPI_Allreduce(&worst, &first, 1, MPI_LONG_LONG, MPI_MIN, comm);
    if (first != LLONG_MAX) {
      out.status = Status::Error(StatusCode::InvalidMesh,
                                 "base vertex " + std::to_string(first) +
                                     " has no valid extrusion direction (a fold); the serial path pins it on a refined "
                                     "mesh (spec §10), which Solver 'distributed' does not: use Solver 'direct'")
                       .at_vertex(static_cast<int>(first));
      return finish("no valid direction");
    }
  }

  // 2. The full height (round 0), as the serial loop starts.
  const Eigen::VectorXd radii = ceiling_radii(requested, k, options.max_height_ratio);
  MatrixX3d probe;
  int redirected = solve_round(c, requested, k, radii, opts, probe, out, out.status);
  if (out.status.code == StatusCode::Aborted) return finish("aborted");
  if (!out.status.ok()) return finish("offset failed");
  out.figures.redirected_vertices = redirected;
  DistributedValidity det = detect_round(c, k, probe, face_gid, out);
  out.initial = det;
  if (!det.status.ok()) {
    out.status = det.status;
    return finish("detection failed");
  }
  Eigen::VectorXd phi = Eigen::VectorXd::Ones(n);
  if (det.valid()) {
    out.layer_points = probe;
    out.fraction = phi;
    out.final_check = det;
    return finish("valid at full height");
  }

  // 3. The serial loop (core/generation/intersection_prevention.cpp), each decision over all ranks,
  // its re-solves holding the lowered vertices near a fraction of their full-height displacement.
  PoissonHolds holds;
  holds.weight = prevention.hold;
  holds.full = probe;
  PreventionBrackets brackets(n);
  bool have_valid = false;
  long long valid_units = 0;  // fraction_units of valid_phi over all ranks
  long long owned_vertices = 0;
  for (int v = 0; v < n; ++v) owned_vertices += c.owned[v];
  const long long global_vertices = sum_over_ranks(comm, owned_vertices);
  Eigen::VectorXd valid_phi;
  MatrixX3d valid_points;
  DistributedValidity valid_det;
  out.figures.stop_reason = "converged";
  for (;;) {
    if (det.valid()) {
      const long long units = sum_over_ranks(comm, fraction_units(phi, c.owned));  // exact: any order
      const bool stalled = have_valid && raise_has_stalled(valid_units, units, global_vertices, prevention);
      have_valid = true;
      valid_units = units;
      valid_phi = phi;
      valid_points = probe;
      valid_det = det;
      record_valid_fractions(phi, brackets);
      if (stalled) break;  // the raising's stop rule, as the serial loop
    } else {
      // As the serial loop: the offending rings, grown, then every raised vertex.
      bool any = blame_in_growing_rings(have_valid, prevention, [&](int r) {
        return sum_over_ranks(comm, blame_offending_vertices(offending_piece_vertices(c, det, r), phi, brackets));
      });
      if (!any) any = sum_over_ranks(comm, blame_raised_vertices(phi, brackets)) > 0;
      if (!any) {
        const long long f = first_offending_face(comm, det, global_faces);
        out.status = Status::Error(StatusCode::InvalidMesh,
                                   "the shell stays invalid where no vertex can be lowered further (face " +
                                       std::to_string(f) + ")")
                         .at_face(static_cast<int>(f));
        out.figures.stop_reason = "cannot move";
        break;
      }
    }
    const FractionStep step = next_fractions(brackets, prevention, {}, det.valid(), phi);
    const bool moved = max_over_ranks(comm, step.moved ? 1 : 0) > 0;
    // The serial loop names the last stuck vertex: the highest global id.
    const long long stuck = max_over_ranks(comm, step.stuck_vertex >= 0 ? gid[step.stuck_vertex] : -1);
    if (stuck >= 0) {
      out.status = Status::Error(StatusCode::InvalidMesh,
                                 "the shell is still invalid at " + std::to_string(prevention.min_fraction) +
                                     " of the height around base vertex " + std::to_string(stuck) +
                                     " (the base surface may touch itself there)")
                       .at_vertex(static_cast<int>(stuck));
      out.figures.stop_reason = "cannot move";
      break;
    }
    if (!moved && det.valid()) break;  // every bracket closed: converged
    if (!moved) {
      out.figures.stop_reason = "cannot move";
      if (!have_valid) out.status = Status::Error(StatusCode::InvalidMesh, "no valid shell could be reached");
      break;
    }
    if (out.figures.iterations >= prevention.max_iterations) {
      out.figures.stop_reason = "iteration limit";
      break;
    }
    double elapsed = seconds_since(t0), longest = 0;
    MPI_Allreduce(&elapsed, &longest, 1, MPI_DOUBLE, MPI_MAX, comm);
    if (prevention.max_seconds > 0 && longest > prevention.max_seconds) {
      out.figures.stop_reason = "time limit";
      break;
    }
    if (max_over_ranks(comm, progress.should_abort() ? 1 : 0) > 0) {  // one rank's abort ends all
      out.status = Status::Error(StatusCode::Aborted, "aborted");
      return finish("aborted");
    }
    progress(0.2 + 0.7 * std::min(1.0, double(out.figures.iterations) / prevention.max_iterations), "preventing intersections");
    holds.phi = phi;
    redirected = solve_round(c, requested.cwiseProduct(phi), k, radii, opts, probe, out, st, &holds);
    if (st.code == StatusCode::Aborted) {  // inside CG, on any rank
      out.status = st;
      return finish("aborted");
    }
    if (!st.ok()) {
      out.status = st;
      out.figures.stop_reason = "offset failed";
      break;
    }
    out.figures.redirected_vertices = std::max(out.figures.redirected_vertices, redirected);
    det = detect_round(c, k, probe, face_gid, out);
    if (!det.status.ok()) {
      out.status = det.status;
      out.figures.stop_reason = "detection failed";
      break;
    }
  }

  if (!have_valid) {
    if (out.status.ok())
      out.status = Status::Error(StatusCode::InvalidMesh, "no valid shell within the limits (" + out.figures.stop_reason + ")");
    out.final_check = det;
    return finish(out.figures.stop_reason);
  }
  // As the serial loop: every stop after a valid round returns the last valid shell, the
  // reason reported.
  out.status = Status::Success();
  out.layer_points = std::move(valid_points);
  out.fraction = valid_phi;
  out.final_check = valid_det;
  long long lowered = 0;
  for (int v = 0; v < n; ++v) lowered += c.owned[v] && valid_phi[v] < 1.0;
  out.figures.lowered_vertices = sum_over_ranks(comm, lowered);
  progress(1.0, "done");
  return finish(out.figures.stop_reason);
}

}  // namespace shellmaps
