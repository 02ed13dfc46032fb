// Benchmark of shell generation (issue 3): the Poisson offset on the closed 30k bunny and
// on a Loop-subdivided bunny, h = 10% of the bounding-box diagonal, k = 1 and k = 4.
// Per phase: time and peak memory (VmHWM, reset through /proc/self/clear_refs), and the
// ratio (assemble + factor + solve) / (one CHOLMOD analyze + factorize of the same matrix
// in this process). Both readings side by side. Not a test: prints figures only.
//
// usage: bench_generate [mesh.obj] [loop_levels (default 2)] [--skip-lsq-big] [--skip-big] [--orderings]
//        (--orderings: analyze + factorize per CHOLMOD ordering instead of the phases)
//        [--skip-lsq-k4] [--skip-k4-big]
//        bench_generate --end-to-end MESH [height_fraction (default 0.05)]: `shellmap generate MESH
//        --method poisson --no-prevent-intersections` phase by phase in this process (read, compute,
//        summary, write, and the --json exact check), the ratio wall / compute, and the .vtu written
//        as raw appended data beside inline base64 (the former setting).
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/mesh/loop_subdivision.h"
#include "core/offset/poisson_offset.h"
#include "core/generation/shell_generation.h"
#include "core/solve/sparse_cholesky.h"
#include "core/shell/tet_laplacian.h"
#include "core/stretch/tet_stretch.h"
#include "core/validity/shell_intersections.h"
#include "filters/shell_grid.h"
#include "filters/vtkShellGenerator.h"
#include "readers/read_mesh.h"
#include "readers/trimesh_polydata.h"
#include "readers/xml_writer_settings.h"
#include "peak_memory.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridWriter.h"

using namespace shellmaps;
using shellmaps::bench::peak_mb;
using shellmaps::bench::reset_peak;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Process CPU seconds (all threads): on a loaded machine a better estimate of the
// unloaded wall time of single-threaded phases than the wall clock.
double cpu() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

double diagonal(const TriMesh& m) { return (m.V.colwise().maxCoeff() - m.V.colwise().minCoeff()).norm(); }

// Energy reading, phase by phase, then the baseline factorization of the same matrix.
void bench_energy(const TriMesh& mesh, int k, const char* label) {
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(mesh.num_vertices(), 0.1 * diagonal(mesh));
  ShellSystem sys;
  reset_peak();
  double t0 = now(), c0 = cpu();
  Status s = assemble_shell_laplacian(mesh, h, k, ShellLaplacianPart::EnergyUnknowns, sys);
  const double t_asm = now() - t0, m_asm = peak_mb(), c_asm = cpu() - c0;
  if (!s.ok()) {
    std::printf("%s: assemble failed: %s\n", label, s.message.c_str());
    return;
  }
  SparseCholesky chol;
  reset_peak();
  c0 = cpu();
  double t_sym = 0, t_num = 0;
  s = factor_energy_system(sys.M, mesh.num_vertices(), k, chol, &t_sym, &t_num);
  const double m_fac = peak_mb(), c_fac = cpu() - c0;
  if (!s.ok()) {
    std::printf("%s: factor failed: %s\n", label, s.message.c_str());
    return;
  }
  Eigen::MatrixXd X;
  reset_peak();
  t0 = now();
  c0 = cpu();
  s = chol.solve(Eigen::MatrixXd(sys.rhs), X);
  const double t_sol = now() - t0, m_sol = peak_mb(), c_sol = cpu() - c0;
  const double lnz = chol.factor_nonzeros();
  // Baseline: one CHOLMOD analyze + factorize of the same matrix.
  double t_base = 0, c_base = 0;
  {
    SparseCholesky base;
    t0 = now();
    c0 = cpu();
    factor_energy_system(sys.M, mesh.num_vertices(), k, base);
    t_base = now() - t0;
    c_base = cpu() - c0;
  }
  // End to end through poisson_offset and generate_shell.
  reset_peak();
  t0 = now();
  const PoissonOffsetResult r = poisson_offset(mesh, h, k, PoissonReading::Energy);
  const double t_e2e = now() - t0, m_e2e = peak_mb();
  ShellOptions o;
  o.height = 0.1;
  o.layers = k;
  t0 = now();
  const ShellResult g = generate_shell(mesh, o);
  const double t_gen = now() - t0;
  const double total = t_asm + t_sym + t_num + t_sol;
  std::printf(
      "%-14s k=%d energy    n=%d unknowns=%lld nnz(L_UU upper)=%lld nnz(factor)=%.3g\n"
      "    assemble %.3fs (peak %.0f MB) | analyze %.3fs + factorize %.3fs (peak %.0f MB) | solve x3 %.3fs (peak %.0f MB)\n"
      "    total %.3fs, baseline CHOLMOD analyze+factorize %.3fs, ratio %.2f | poisson_offset %.3fs (peak %.0f MB, %s) "
      "| generate_shell %.3fs (%s)\n"
      "    cpu seconds: assemble %.3f analyze+factorize %.3f solve %.3f total %.3f baseline %.3f ratio %.2f\n",
      label, k, mesh.num_vertices(), static_cast<long long>(sys.M.rows()), static_cast<long long>(sys.M.nonZeros()),
      lnz, t_asm, m_asm, t_sym, t_num, m_fac, t_sol, m_sol, total, t_base, total / t_base, t_e2e, m_e2e,
      r.status.ok() ? "ok" : r.status.message.c_str(), t_gen, g.status.ok() ? "ok" : g.status.message.c_str(), c_asm,
      c_fac, c_sol, c_asm + c_fac + c_sol, c_base, (c_asm + c_fac + c_sol) / c_base);
  std::fflush(stdout);
}

// analyze + factorize of the energy matrix under each ordering.
void bench_orderings(const TriMesh& mesh, int k, const char* label) {
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(mesh.num_vertices(), 0.1 * diagonal(mesh));
  ShellSystem sys;
  assemble_shell_laplacian(mesh, h, k, ShellLaplacianPart::EnergyUnknowns, sys);
  const char* names[] = {"auto", "amd", "metis", "nesdis"};
  int i = 0;
  for (auto o : {SparseCholesky::Ordering::Auto, SparseCholesky::Ordering::AMD, SparseCholesky::Ordering::METIS,
                 SparseCholesky::Ordering::NestedDissection}) {
    SparseCholesky c;
    c.set_ordering(o);
    double t0 = now();
    c.analyze(sys.M);
    const double ta = now() - t0;
    t0 = now();
    c.factorize(sys.M);
    std::printf("%-14s k=%d ordering %-6s analyze %.3fs factorize %.3fs nnz(factor) %.3g\n", label, k, names[i++], ta,
                now() - t0, c.factor_nonzeros());
  }
  std::fflush(stdout);
}

// Paper-lsq reading end to end; the baseline is CHOLMOD on the same operator squared,
// A^T A (sparse), the matrix whose factor the QR's R equals up to signs.
void bench_lsq(const TriMesh& mesh, int k, const char* label) {
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(mesh.num_vertices(), 0.1 * diagonal(mesh));
  reset_peak();
  double t0 = now(), c0 = cpu();
  const PoissonOffsetResult r = poisson_offset(mesh, h, k, PoissonReading::PaperLsq);
  const double t_e2e = now() - t0, m_e2e = peak_mb(), c_e2e = cpu() - c0;
  if (!r.status.ok()) {
    std::printf("%s: paper-lsq failed: %s\n", label, r.status.message.c_str());
    return;
  }
  ShellSystem sys;
  assemble_shell_laplacian(mesh, h, k, ShellLaplacianPart::Full, sys);
  const Eigen::Index n = mesh.num_vertices();
  SparseMatrixL A = sys.M.rightCols(sys.M.cols() - n);
  SparseMatrixL AtA = SparseMatrixL(A.transpose()) * A;
  AtA.makeCompressed();
  SparseCholesky base;
  t0 = now();
  c0 = cpu();
  base.analyze(AtA);
  base.factorize(AtA);
  const double t_base = now() - t0, c_base = cpu() - c0;
  const double total = r.time.assemble + r.time.factor + r.time.solve;
  std::printf(
      "%-14s k=%d paper-lsq n=%d rows=%lld cols=%lld nnz(R)=%.3g\n"
      "    assemble %.3fs | QR factorize %.3fs | Q^T r + R solve %.3fs | total %.3fs (end to end %.3fs, peak %.0f MB)\n"
      "    baseline CHOLMOD analyze+factorize of A^T A %.3fs, ratio %.2f | cpu seconds: end to end %.3f, baseline %.3f\n",
      label, k, mesh.num_vertices(), static_cast<long long>(A.rows()), static_cast<long long>(A.cols()),
      r.factor_nonzeros, r.time.assemble, r.time.factor, r.time.solve, total, t_e2e, m_e2e, t_base, total / t_base,
      c_e2e, c_base);
  std::fflush(stdout);
}

// Writes `grid` to `file` (raw appended, or inline base64 binary as before); seconds and MB.
double write_vtu(vtkUnstructuredGrid* grid, const std::string& file, bool appended, double& mb) {
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetInputData(grid);
  w->SetFileName(file.c_str());
  if (appended) {
    configure_xml_writer(w, XmlCompression::LZ4);
  } else {
    w->SetDataModeToBinary();
    w->SetCompressorTypeToLZ4();
  }
  const double t0 = now();
  w->Write();
  const double t = now() - t0;
  mb = static_cast<double>(std::filesystem::file_size(file)) / 1e6;
  std::filesystem::remove(file);
  return t;
}

// `shellmap generate MESH --method poisson --no-prevent-intersections` in its phases, as the CLI
// runs them (cmd_generate.cpp): read (read_mesh, TriMesh -> polydata), compute (vtkShellGenerator),
// summary (the grid read back, per-tet stretch for the inverted count), write (.vtu, LZ4), and the
// exact check --json adds. Per texture space: intrinsic, and auto (the default: an atlas here).
void bench_end_to_end(const std::string& path, double fraction) {
  const std::string file = (std::filesystem::temp_directory_path() / "bench_generate_end_to_end.vtu").string();
  for (int texture : {vtkShellGenerator::TEXTURE_INTRINSIC, vtkShellGenerator::TEXTURE_AUTO}) {
    reset_peak();
    double t0 = now();
    TriMesh mesh;
    const Status s = read_mesh(path, mesh);
    if (!s.ok()) {
      std::printf("cannot read %s: %s\n", path.c_str(), s.message.c_str());
      return;
    }
    vtkSmartPointer<vtkPolyData> input = trimesh_to_polydata(mesh);
    const double t_read = now() - t0, m_read = peak_mb();
    t0 = now();
    vtkNew<vtkShellGenerator> gen;
    gen->SetInputData(input);
    gen->SetMethod(vtkShellGenerator::POISSON);
    gen->SetPreventIntersections(false);
    gen->SetHeight(fraction);
    gen->SetHeightIsFraction(true);
    gen->SetTextureSpace(texture);
    gen->Update();
    const double t_compute = now() - t0, m_compute = peak_mb();
    vtkUnstructuredGrid* grid = gen->GetOutput();
    if (grid->GetNumberOfCells() == 0) {
      std::printf("generation failed: %s\n", gen->GetLastErrorMessage());
      return;
    }
    t0 = now();
    Shell shell;
    grid_to_shell(grid, shell);
    const TetStretch st = compute_tet_stretch(shell);
    const double t_summary = now() - t0;
    double mb = 0, mb_inline = 0;
    const double t_write = write_vtu(grid, file, true, mb), m_write = peak_mb();
    const double t_inline = write_vtu(grid, file, false, mb_inline);
    t0 = now();
    const ShellIntersections check = detect_shell_intersections(shell);
    const double t_check = now() - t0;
    const double wall = t_read + t_compute + t_summary + t_write;
    std::printf(
        "end to end %s, %s texture: %d vertices, %lld tets, %d inverted\n"
        "    read %.3fs | compute %.3fs (core %.3fs) | summary %.3fs | write %.3fs (%.1f MB; inline base64 %.3fs, "
        "%.1f MB, ratio %.2f)\n"
        "    wall / compute %.2f (read + compute + summary + write %.3fs) | --json check %.3fs (%s): %.2f | peak "
        "%.0f MB (read %.0f, compute %.0f)\n",
        path.c_str(), texture == vtkShellGenerator::TEXTURE_INTRINSIC ? "intrinsic" : "auto", mesh.num_vertices(),
        static_cast<long long>(grid->GetNumberOfCells()), static_cast<int>((st.det_j.array() <= 0).count()), t_read,
        t_compute, grid->GetFieldData()->GetArray("TimeTotal") ? grid->GetFieldData()->GetArray("TimeTotal")->GetTuple1(0) : -1.0,
        t_summary, t_write, mb, t_inline, mb_inline, t_inline / t_write, wall / t_compute, wall, t_check,
        check.valid() ? "valid" : "not valid", (wall + t_check) / t_compute, m_write, m_read, m_compute);
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 3 && !std::strcmp(argv[1], "--end-to-end")) {
    bench_end_to_end(argv[2], argc >= 4 ? std::stod(argv[3]) : 0.05);
    return 0;
  }
  std::string path = std::string(SHELLMAPS_SHARED_MESHES) + "/bunny_closed_30k.obj";
  int levels = 2;
  bool skip_lsq_big = false, skip_big = false, orderings = false, skip_lsq_k4 = false, skip_k4_big = false;
  std::vector<std::string> pos;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--skip-lsq-big")) skip_lsq_big = true;
    else if (!std::strcmp(argv[i], "--skip-big")) skip_big = true;
    else if (!std::strcmp(argv[i], "--orderings")) orderings = true;
    else if (!std::strcmp(argv[i], "--skip-lsq-k4")) skip_lsq_k4 = true;
    else if (!std::strcmp(argv[i], "--skip-k4-big")) skip_k4_big = true;
    else pos.push_back(argv[i]);
  }
  if (pos.size() > 0) path = pos[0];
  if (pos.size() > 1) levels = std::stoi(pos[1]);
  TriMesh mesh;
  std::vector<std::string> warnings;
  const Status s = read_mesh(path, mesh, &warnings);
  if (!s.ok()) {
    std::printf("cannot read %s: %s\n", path.c_str(), s.message.c_str());
    return 1;
  }
  std::printf("mesh %s: %d vertices, %d faces; h = 10%% of the bbox diagonal\n", path.c_str(), mesh.num_vertices(),
              mesh.num_faces());
  if (orderings) {
    for (int k : {1, 4}) bench_orderings(mesh, k, "bunny");
  } else {
    for (int k : {1, 4}) {
      bench_energy(mesh, k, "bunny");
      if (k == 1 || !skip_lsq_k4) bench_lsq(mesh, k, "bunny");
    }
  }
  if (skip_big) return 0;
  Status ls;
  const double t0 = now();
  const TriMesh big = loop_subdivide(mesh, levels, &ls);
  std::printf("Loop subdivision x%d: %d vertices, %d faces (%.2fs)\n", levels, big.num_vertices(), big.num_faces(),
              now() - t0);
  if (!ls.ok()) return 1;
  for (int k : {1, 4}) {
    if (k == 4 && skip_k4_big) break;
    if (orderings) {
      bench_orderings(big, k, "bunny-loop");
      continue;
    }
    bench_energy(big, k, "bunny-loop");
    if (!skip_lsq_big) bench_lsq(big, k, "bunny-loop");
  }
  return 0;
}
