// Benchmark of the distributed Poisson solve (distributed/, PETSc CG + GAMG) against the
// serial direct solve (CHOLMOD), h = 10% of the bounding-box diagonal, one layer by default.
// Rank 0 first runs the serial solve (the baseline, in this process; the other ranks wait),
// then all ranks run the distributed solve on slab pieces of the mesh (each rank drops the
// whole mesh before it starts). Per phase and rank: time, CG iterations, peak memory
// (VmHWM, reset through /proc/self/clear_refs before each phase), ghost values per
// matrix-vector product; the ratios distributed / serial of rank 0's time and of the largest
// rank's peak. Not a test: prints figures only. PETSC_OPTIONS=-log_view adds PETSc's
// message counts and lengths (communication volume) per stage.
//
// --prevent F: spec §5 instead, at h = F of the diagonal: the serial loop (generate_valid_shell,
// CHOLMOD re-solves) against the distributed one (distributed_valid_shell): rounds, lowered
// vertices, time per phase summed over the rounds, peaks; the distributed loop twice, its multigrid
// set up every round (the baseline) and kept while it serves (the ratio of the two).
//
// usage: mpiexec -np N bench_distributed [mesh] [loop_levels (default 0)] [layers (default 1)] [--no-serial]
//        [--prevent F]
#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "core/generation/intersection_prevention.h"
#include "core/mesh/loop_subdivision.h"
#include "core/offset/poisson_offset.h"
#include "core/mesh/procedural_meshes.h"
#include "distributed/distributed_poisson.h"
#include "distributed/distributed_prevention.h"
#include "distributed/mesh_partition.h"
#include "distributed/petsc_session.h"
#include "readers/read_mesh.h"
#include "peak_memory.h"

using namespace shellmaps;
using shellmaps::bench::peak_mb;
using shellmaps::bench::reset_peak;

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

double diagonal(const TriMesh& m) { return (m.V.colwise().maxCoeff() - m.V.colwise().minCoeff()).norm(); }

// Spec §5, serial then distributed (see the header); the whole mesh is dropped before the
// distributed loop.
void prevention_figures(TriMesh& mesh, double fraction, int k, bool serial, int rank, int ranks) {
  const double h = fraction * diagonal(mesh);
  double serial_total = 0, serial_peak = 0;
  if (serial && rank == 0) {
    reset_peak();
    ShellOptions o;
    o.method = OffsetMethod::Poisson;
    o.height = h;
    o.height_is_fraction = false;
    o.layers = k;
    const double t0 = now();
    const PreventionResult p = generate_valid_shell(mesh, o);
    serial_total = now() - t0;
    serial_peak = peak_mb();
    int lowered = 0;
    for (Eigen::Index i = 0; i < p.achieved.vertex_fraction.size(); ++i) lowered += p.achieved.vertex_fraction[i] < 1;
    std::printf("serial loop (CHOLMOD): %d rounds (%s), %d lowered, initial: %d self-, %d base intersections, %d "
                "inverted; total %.2fs, peak %.0f MB%s\n",
                p.iterations, p.stop_reason.c_str(), lowered, p.initial.offset_self_intersections(),
                p.initial.offset_base_intersections(), p.initial.num_inverted_tets(), serial_total, serial_peak,
                p.result.status.ok() ? "" : (" FAILED: " + p.result.status.message).c_str());
  }
  MPI_Barrier(MPI_COMM_WORLD);
  MeshPiece piece = extract_piece(mesh, slab_partition(mesh, ranks), rank);
  const long long F = mesh.num_faces();
  mesh = TriMesh{};
  const std::vector<long long> face_gid(piece.faces.begin(), piece.faces.end());
  // Twice: a multigrid set up every round (the baseline), then kept while it serves.
  double baseline_total = 0;
  for (double growth : {0.0, DistributedPoissonOptions{}.reuse_growth}) {
    reset_peak();
    const double t0 = now();
    DistributedPreventionOptions options;
    options.solve.reuse_growth = growth;
    const DistributedPreventionResult r =
        distributed_valid_shell(MPI_COMM_WORLD, piece.mesh, piece.global_ids, face_gid, F,
                                Eigen::VectorXd::Constant(piece.mesh.num_vertices(), h), k, options);
    const double total = now() - t0;
    double row[6] = {r.figures.seconds_assemble, r.figures.seconds_setup, r.figures.seconds_solve, r.figures.seconds_detect, total, peak_mb()};
    std::vector<double> all(static_cast<size_t>(6) * ranks);
    MPI_Gather(row, 6, MPI_DOUBLE, all.data(), 6, MPI_DOUBLE, 0, MPI_COMM_WORLD);
    if (rank != 0) continue;
    std::printf("distributed loop, multigrid %s: %d rounds (%s), %lld lowered, initial: %lld self-, %lld base "
                "intersections, %lld inverted, %lld cross-rank pairs; CG iterations %lld, multigrid set-ups %d%s\n",
                growth > 0 ? "kept" : "set up every round", r.figures.iterations, r.figures.stop_reason.c_str(), r.figures.lowered_vertices,
                r.initial.offset_self_intersections, r.initial.offset_base_intersections, r.initial.inverted,
                r.initial.cross_rank_pairs, r.figures.cg_iterations, r.figures.multigrid_setups,
                r.status.ok() ? "" : (" FAILED: " + r.status.message).c_str());
    double largest = 0;
    for (int q = 0; q < ranks; ++q) {
      const double* v = &all[static_cast<size_t>(6) * q];
      largest = std::max(largest, v[5]);
      std::printf("  rank %d: assemble %.2fs setup %.2fs solve %.2fs detect %.2fs total %.2fs, peak %.0f MB\n", q, v[0],
                  v[1], v[2], v[3], v[4], v[5]);
    }
    if (growth > 0) std::printf("ratio kept / set up every round: rank 0 time %.2f\n", total / baseline_total);
    baseline_total = total;
    if (serial)
      std::printf("ratios distributed / serial: rank 0 time %.2f, largest rank's peak %.2f\n", total / serial_total,
                  largest / serial_peak);
  }
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  std::vector<std::string> pos;
  bool serial = true;
  double prevent = 0;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--no-serial")) serial = false;
    else if (!std::strcmp(argv[i], "--prevent") && i + 1 < argc) prevent = std::stod(argv[++i]);
    else pos.push_back(argv[i]);
  }
  const std::string path = pos.size() > 0 ? pos[0] : std::string(SHELLMAPS_SHARED_MESHES) + "/bunny_closed_30k.obj";
  const int levels = pos.size() > 1 ? std::stoi(pos[1]) : 0;
  const int k = pos.size() > 2 ? std::stoi(pos[2]) : 1;

  TriMesh mesh;
  if (!read_mesh(path, mesh).ok()) {
    if (rank == 0) std::fprintf(stderr, "bench_distributed: cannot read %s, using a bumpy sphere\n", path.c_str());
    mesh = make_bumpy_sphere(6);
  }
  mesh.UV.resize(0, 6);
  if (levels > 0) mesh = loop_subdivide(mesh, levels);
  const double h = 0.1 * diagonal(mesh);
  if (rank == 0)
    std::printf("%s, Loop x%d: %d vertices, %d faces, k = %d, %d rank(s) (shared machine: times are noisy)\n",
                path.c_str(), levels, mesh.num_vertices(), mesh.num_faces(), k, ranks);
  if (prevent > 0) {
    prevention_figures(mesh, prevent, k, serial, rank, ranks);
    finish_petsc();
    MPI_Finalize();
    return 0;
  }

  double serial_total = 0, serial_peak = 0;
  if (serial && rank == 0) {
    reset_peak();
    const double base = peak_mb();
    const PoissonOffsetResult r = poisson_offset(mesh, Eigen::VectorXd::Constant(mesh.num_vertices(), h), k);
    serial_total = r.time.assemble + r.time.factor + r.time.solve;
    serial_peak = peak_mb();
    std::printf("serial direct (CHOLMOD): assemble %.2fs factor %.2fs solve %.2fs total %.2fs, peak %.0f MB (%.0f MB "
                "before), factor nnz %.3g%s\n",
                r.time.assemble, r.time.factor, r.time.solve, serial_total, serial_peak, base, r.factor_nonzeros,
                r.status.ok() ? "" : (" FAILED: " + r.status.message).c_str());
  }
  MPI_Barrier(MPI_COMM_WORLD);

  MeshPiece piece = extract_piece(mesh, slab_partition(mesh, ranks), rank);
  mesh = TriMesh{};
  reset_peak();
  const double base = peak_mb();
  const double t0 = now();
  const DistributedPoissonResult r = distributed_poisson_offset(
      MPI_COMM_WORLD, piece.mesh, piece.global_ids, Eigen::VectorXd::Constant(piece.mesh.num_vertices(), h), k);
  const double total = now() - t0;
  const double peak = peak_mb();
  double row[10] = {r.seconds_number + r.seconds_assemble, r.seconds_setup, r.seconds_solve, total, peak, base,
                    static_cast<double>(r.owned_unknowns), static_cast<double>(r.ghost_values),
                    static_cast<double>(piece.mesh.num_faces()), r.status.ok() ? 1.0 : 0.0};
  std::vector<double> all(static_cast<size_t>(10) * ranks);
  MPI_Gather(row, 10, MPI_DOUBLE, all.data(), 10, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  if (rank == 0) {
    std::printf("distributed (PETSc CG + GAMG): %lld unknowns, CG iterations x %d y %d z %d, ghost values per matvec "
                "%lld (%.1f kB over all ranks)%s\n",
                r.unknowns, r.iterations[0], r.iterations[1], r.iterations[2], r.ghost_values_all_ranks,
                8.0 * r.ghost_values_all_ranks / 1024.0, r.status.ok() ? "" : (" FAILED: " + r.status.message).c_str());
    double largest = 0;
    for (int q = 0; q < ranks; ++q) {
      const double* v = &all[static_cast<size_t>(10) * q];
      largest = std::max(largest, v[4]);
      std::printf("  rank %d: %.0f faces, %.0f rows, %.0f ghosts; assemble %.2fs setup %.2fs solve %.2fs total %.2fs, "
                  "peak %.0f MB (%.0f MB before)\n",
                  q, v[8], v[6], v[7], v[0], v[1], v[2], v[3], v[4], v[5]);
    }
    if (serial)
      std::printf("ratios distributed / serial: rank 0 time %.2f, largest rank's peak %.2f (%.0f / %.0f MB)\n",
                  total / serial_total, largest / serial_peak, largest, serial_peak);
  }
  finish_petsc();
  MPI_Finalize();
  return 0;
}
