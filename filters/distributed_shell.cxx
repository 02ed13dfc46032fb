#include "distributed_shell.h"

#include "vtkMultiProcessController.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#ifndef SHELLMAPS_HAVE_DISTRIBUTED

namespace shellmaps {

bool distributed_solver_available() { return false; }

Status distributed_shell(vtkPolyData*, vtkMultiProcessController*, const DistributedShellSettings&, vtkUnstructuredGrid*,
                         vtkPolyData*, DistributedShellFigures&, const Progress&) {
  return Status::Error(StatusCode::Unsupported,
                       "Solver 'distributed' is unavailable: this build has no PETSc (install petsc-dev and rebuild)");
}

}  // namespace shellmaps

#else

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "core/generation/achieved_height.h"
#include "core/shell/face_of_tet.h"
#include "core/shell/height_ceiling.h"
#include "core/shell/prism_split.h"
#include "core/shell/shell.h"
#include "core/texture/texture_space.h"
#include "distributed/collective_status.h"
#include "distributed/distributed_mesh_checks.h"
#include "distributed/distributed_orientation.h"
#include "distributed/distributed_poisson.h"
#include "distributed/distributed_prevention.h"
#include "distributed/distributed_validity.h"
#include "distributed/petsc_session.h"
#include "field_data.h"
#include "readers/trimesh_polydata.h"
#include "shell_grid.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkMPI.h"
#include "vtkMPICommunicator.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

namespace shellmaps {

bool distributed_solver_available() { return true; }

namespace {

MPI_Comm communicator_of(vtkMultiProcessController* controller) {
  if (controller && controller->GetNumberOfProcesses() > 1)
    if (auto* mc = vtkMPICommunicator::SafeDownCast(controller->GetCommunicator()))
      if (mc->GetMPIComm() && mc->GetMPIComm()->GetHandle()) return *mc->GetMPIComm()->GetHandle();
  return MPI_COMM_SELF;
}

// This rank's own faces (ghost cells dropped) and the vertices they use, in ascending
// global id, so that the local split (spec §2, by sorted ids) is the serial one.
struct LocalPiece {
  TriMesh mesh;
  std::vector<long long> point_gid, face_gid;  // face_gid: -1 when the input has no cell ids
  Eigen::VectorXd array_height;                // per vertex, when a height array is named
};

Status make_piece(vtkPolyData* input, bool need_point_ids, const std::string& height_array, int rank,
                  LocalPiece& out) {
  const std::string on = " on rank " + std::to_string(rank);
  if (!input || input->GetNumberOfCells() == 0) return Status::Success();  // an empty piece
  if (input->GetNumberOfCells() != input->GetNumberOfPolys())
    return Status::Error(StatusCode::InvalidMesh, "Solver 'distributed' needs a surface of triangles only (vertices, "
                                                  "lines or strips" + on + "; apply Extract Surface and Triangulate)");
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
    if (input->GetCellSize(c) != 3)
      return Status::Error(StatusCode::InvalidMesh, "cell " + std::to_string(c) + on + " has " +
                                                        std::to_string(input->GetCellSize(c)) +
                                                        " points; Solver 'distributed' needs triangles (apply Triangulate)")
          .at_face(static_cast<int>(c));
  vtkDataArray* pids = input->GetPointData()->GetGlobalIds();
  if (!pids && need_point_ids)
    return Status::Error(StatusCode::InvalidArgument, "the piece" + on + " has no point global ids: apply Generate "
                                                      "Global Ids before Redistribute DataSet");
  TriMesh whole;
  Status st = polydata_to_trimesh(input, whole);
  if (!st.ok()) return st;
  if (whole.num_faces() != input->GetNumberOfCells())
    return Status::Error(StatusCode::InvalidMesh, "the piece" + on + " did not convert one triangle per cell");
  vtkDataArray* height = nullptr;
  if (!height_array.empty()) {
    height = input->GetPointData()->GetArray(height_array.c_str());
    if (!height || height->GetNumberOfComponents() != 1)
      return Status::Error(StatusCode::InvalidArgument, "the input has no 1-component point array '" + height_array +
                                                            "' for the height" + on);
  }
  vtkUnsignedCharArray* ghosts = input->GetCellGhostArray();
  vtkDataArray* cids = input->GetCellData()->GetGlobalIds();

  std::vector<int> faces;
  std::vector<char> used(static_cast<size_t>(whole.num_vertices()), 0);
  for (int f = 0; f < whole.num_faces(); ++f) {
    if (ghosts && (ghosts->GetValue(f) & vtkDataSetAttributes::DUPLICATECELL)) continue;
    faces.push_back(f);
    for (int c = 0; c < 3; ++c) used[whole.F(f, c)] = 1;
  }
  std::vector<int> verts;
  for (int v = 0; v < whole.num_vertices(); ++v)
    if (used[v]) verts.push_back(v);
  auto gid_of = [&](int v) { return pids ? static_cast<long long>(pids->GetTuple1(v)) : static_cast<long long>(v); };
  std::stable_sort(verts.begin(), verts.end(), [&](int a, int b) { return gid_of(a) < gid_of(b); });
  std::vector<int> local(static_cast<size_t>(whole.num_vertices()), -1);
  const int n = static_cast<int>(verts.size()), nf = static_cast<int>(faces.size());
  out.mesh.V.resize(n, 3);
  out.point_gid.resize(static_cast<size_t>(n));
  if (height) out.array_height.resize(n);
  for (int j = 0; j < n; ++j) {
    local[verts[j]] = j;
    out.mesh.V.row(j) = whole.V.row(verts[j]);
    out.point_gid[j] = gid_of(verts[j]);
    if (height) out.array_height[j] = height->GetTuple1(verts[j]);
  }
  out.mesh.F.resize(nf, 3);
  out.face_gid.assign(static_cast<size_t>(nf), -1);
  for (int j = 0; j < nf; ++j) {
    for (int c = 0; c < 3; ++c) out.mesh.F(j, c) = local[whole.F(faces[j], c)];
    if (cids) out.face_gid[j] = static_cast<long long>(cids->GetTuple1(faces[j]));
  }
  return Status::Success();
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

Status distributed_shell(vtkPolyData* input, vtkMultiProcessController* controller,
                         const DistributedShellSettings& settings, vtkUnstructuredGrid* grid_out,
                         vtkPolyData* surface_out, DistributedShellFigures& figures, const Progress& progress) {
  const auto t_start = std::chrono::steady_clock::now();
  MPI_Comm comm = communicator_of(controller);
  int rank = 0, ranks = 1;
  if (Status st = ensure_petsc(); !st.ok()) return st;  // (in a program without MPI, PETSc starts it)
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  figures.ranks = ranks;

  // 1. This rank's piece, refused on every rank when one rank's is bad.
  LocalPiece piece;
  Status st = settings.layers >= 1 ? make_piece(input, ranks > 1, settings.height_array, rank, piece)
                                   : Status::Error(StatusCode::InvalidArgument, "layers must be >= 1");
  st = agree_across_ranks(comm, st);
  if (!st.ok()) return st;
  const int n = piece.mesh.num_vertices(), nf = piece.mesh.num_faces(), k = settings.layers;

  // The whole mesh's face numbering (cell global ids, else rank order).
  long long faces_here = nf, F = 0, first_face = 0;
  MPI_Allreduce(&faces_here, &F, 1, MPI_LONG_LONG, MPI_SUM, comm);
  MPI_Exscan(&faces_here, &first_face, 1, MPI_LONG_LONG, MPI_SUM, comm);
  if (rank == 0) first_face = 0;
  std::vector<long long> face_gid(static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f) face_gid[f] = piece.face_gid[f] >= 0 ? piece.face_gid[f] : first_face + f;

  // The direct path's mesh checks on the whole mesh (ids are global): faces flipped against their
  // neighbours, closed components turned outward, then the preconditions of shell generation.
  const OrientationRepair orientation = distributed_orient_faces(comm, piece.mesh, piece.point_gid, face_gid);
  if (!orientation.status.ok()) return orientation.status;
  figures.reoriented_faces = orientation.flipped_faces;
  figures.minority_faces = orientation.minority_faces;
  figures.inverted_components = orientation.inverted_components;
  st = distributed_validate_for_shell(comm, piece.mesh, piece.point_gid, face_gid);
  if (!st.ok()) return st;

  // 2. Heights: fractions of the whole mesh's bounding-box diagonal (reduced over the ranks).
  double lo[3], hi[3], glo[3], ghi[3];
  for (int d = 0; d < 3; ++d) {
    lo[d] = n ? piece.mesh.V.col(d).minCoeff() : std::numeric_limits<double>::infinity();
    hi[d] = n ? piece.mesh.V.col(d).maxCoeff() : -std::numeric_limits<double>::infinity();
  }
  MPI_Allreduce(lo, glo, 3, MPI_DOUBLE, MPI_MIN, comm);
  MPI_Allreduce(hi, ghi, 3, MPI_DOUBLE, MPI_MAX, comm);
  const double diagonal = std::sqrt((ghi[0] - glo[0]) * (ghi[0] - glo[0]) + (ghi[1] - glo[1]) * (ghi[1] - glo[1]) +
                                    (ghi[2] - glo[2]) * (ghi[2] - glo[2]));
  const double scale = settings.height_is_fraction ? diagonal : 1.0;
  const double height = settings.height * scale;
  const Eigen::VectorXd h = piece.array_height.size() == n ? Eigen::VectorXd(piece.array_height * scale)
                                                           : Eigen::VectorXd::Constant(n, height);
  figures.height_absolute = height;

  // 3. The solve (collective; fails on every rank together): one, or the prevention loop's
  // rounds (spec §5); points beyond the ceiling moved onto it.
  MatrixX3d layer_points;
  Eigen::VectorXd texture_h = h;  // the heights reached (spec §5)
  DistributedPreventionResult prevention;
  long long N = 0;
  if (settings.prevent_intersections) {
    DistributedPreventionOptions po;
    po.max_height_ratio = settings.max_height_ratio;
    prevention = distributed_valid_shell(comm, piece.mesh, piece.point_gid, face_gid, F, h, k, po, progress);
    if (!prevention.status.ok()) return prevention.status;
    layer_points = std::move(prevention.layer_points);
    texture_h = h.cwiseProduct(prevention.fraction);
    figures.prevention = prevention.figures;
    figures.cg_iterations_total = prevention.figures.cg_iterations;
    figures.seconds_assemble = prevention.figures.seconds_assemble;
    figures.seconds_setup = prevention.figures.seconds_setup;
    figures.seconds_solve = prevention.figures.seconds_solve;
    figures.unknowns = prevention.figures.unknowns;
    N = prevention.figures.unknowns / k;
  } else {
    DistributedPoissonOptions so;
    so.aborted = progress.aborted;  // asked inside CG, over the ranks
    DistributedPoissonResult res = distributed_poisson_offset(comm, piece.mesh, piece.point_gid, h, k, so);
    if (!res.status.ok()) return res.status;
    figures.cg_iterations = res.iterations;
    figures.cg_iterations_total = res.iterations[0] + res.iterations[1] + res.iterations[2];
    figures.seconds_assemble = res.seconds_number + res.seconds_assemble;
    figures.seconds_setup = res.seconds_setup;
    figures.seconds_solve = res.seconds_solve;
    figures.unknowns = res.unknowns;
    figures.ghost_values_all_ranks = res.ghost_values_all_ranks;
    N = res.unknowns / k;
    layer_points = std::move(res.layer_points);
    clamp_to_ceiling(piece.mesh.V, layer_points, ceiling_radii(h, k, settings.max_height_ratio));  // spec §10
  }

  // 4. This rank's tets (spec §2 split on ids ordered as the global ones), intrinsic texture.
  Shell s;
  s.base_vertices = n;
  s.base_faces = nf;
  s.layers = k;
  s.height = height;
  s.X.resize(static_cast<Eigen::Index>(k + 1) * n, 3);
  if (n) {
    s.X.topRows(n) = piece.mesh.V;
    s.X.bottomRows(static_cast<Eigen::Index>(k) * n) = layer_points;
  }
  s.T = split_prisms(piece.mesh.F, n, k, &s.prism_id, &s.layer);
  TextureCorners tc;
  st = texture_corners(piece.mesh, texture_h, height, k, TextureSpaceKind::Intrinsic, s.T, s.prism_id, tc);
  st = agree_across_ranks(comm, st);
  if (!st.ok()) return st;
  s.texture_corners = std::move(tc.corners);
  s.texture_orientation = std::move(tc.orientation);
  vtkSmartPointer<vtkUnstructuredGrid> grid = shell_to_grid(s, {"poisson", "intrinsic"});

  // 5. Validity across the ranks (spec §5; prisms near other pieces exchanged), reduced; the
  // prevention loop has checked its shell already.
  const DistributedValidity valid = settings.prevent_intersections
                                        ? prevention.final_check
                                        : distributed_shell_validity(comm, s, piece.mesh.F, piece.point_gid, face_gid, F);
  if (!valid.status.ok()) return valid.status;

  // 6. The whole shell's numbering: point (l, g) is l N + g, tet j of prism (f, l) is 3 (l F + f) + j.
  vtkNew<vtkIdTypeArray> pid, cid;
  pid->SetName("GlobalIds");
  pid->SetNumberOfTuples(grid->GetNumberOfPoints());
  for (int l = 0; l <= k; ++l)
    for (int v = 0; v < n; ++v) pid->SetValue(static_cast<vtkIdType>(l) * n + v, l * N + piece.point_gid[v]);
  cid->SetName("GlobalIds");
  cid->SetNumberOfTuples(grid->GetNumberOfCells());
  for (vtkIdType t = 0; t < grid->GetNumberOfCells(); ++t) {
    const int f = s.prism_id[t], l = s.layer[t];
    cid->SetValue(t, 3 * (l * F + face_gid[f]) + t % 3);
  }
  grid->GetPointData()->SetGlobalIds(pid);
  grid->GetCellData()->SetGlobalIds(cid);
  vtkFieldData* fd = grid->GetFieldData();
  set_field_text(fd, "Solver", "distributed");
  set_field_count(fd, "SolverRanks", ranks);
  set_field_count(fd, "GlobalBaseVertices", N);
  set_field_count(fd, "GlobalBaseFaces", F);
  set_field_count(fd, "CGIterations", figures.cg_iterations_total);
  if (!settings.prevent_intersections) set_field_count(fd, "GhostValuesPerMatVec", figures.ghost_values_all_ranks);
  set_field_value(fd, "TimeAssemble", figures.seconds_assemble);
  set_field_value(fd, "TimeFactor", figures.seconds_setup);  // the multigrid set-up
  set_field_value(fd, "TimeSolve", figures.seconds_solve);
  figures.seconds_total = seconds_since(t_start);
  set_field_value(fd, "TimeTotal", figures.seconds_total);
  set_field_value(fd, "HeightAbsolute", height);
  set_field_value(fd, "ReorientedFaces", figures.reoriented_faces);
  set_field_count(fd, "OffsetSelfIntersections", valid.offset_self_intersections);
  set_field_count(fd, "OffsetBaseIntersections", valid.offset_base_intersections);
  set_field_count(fd, "InvertedTets", valid.inverted);
  set_field_count(fd, "DegenerateFaces", valid.degenerate);
  set_field_count(fd, "CrossRankPairs", valid.cross_rank_pairs);
  set_field_flag(fd, "Valid", valid.valid());
  set_field_value(fd, "DetectionSeconds", settings.prevent_intersections ? figures.prevention.seconds_detect : valid.seconds);
  if (settings.prevent_intersections) {  // spec §5: the height each point and prism reached
    const AchievedHeight achieved = summarize_achieved_height(piece.mesh, h, prevention.fraction);
    vtkNew<vtkDoubleArray> ph, ch;
    ph->SetName("AchievedHeight");
    ph->SetNumberOfTuples(grid->GetNumberOfPoints());
    for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i) ph->SetValue(i, achieved.vertex[i % n]);
    ch->SetName("AchievedHeight");
    ch->SetNumberOfTuples(grid->GetNumberOfCells());
    for (vtkIdType t = 0; t < grid->GetNumberOfCells(); ++t) ch->SetValue(t, achieved.face[face_of_tet(s, static_cast<int>(t))]);
    grid->GetPointData()->AddArray(ph);
    grid->GetCellData()->AddArray(ch);
    double lowest = n ? achieved.min_fraction : 1.0, all_lowest = 1.0;
    MPI_Allreduce(&lowest, &all_lowest, 1, MPI_DOUBLE, MPI_MIN, comm);
    set_field_value(fd, "MinAchievedHeightFraction", all_lowest);
    set_field_value(fd, "PreventionIterations", figures.prevention.iterations);
    set_field_text(fd, "PreventionStop", figures.prevention.stop_reason);
    set_field_value(fd, "RedirectedVertices", figures.prevention.redirected_vertices);
    set_field_count(fd, "LoweredVertices", figures.prevention.lowered_vertices);
    set_field_count(fd, "MultigridSetups", figures.prevention.multigrid_setups);
    set_field_count(fd, "InitialOffsetSelfIntersections", prevention.initial.offset_self_intersections);
    set_field_count(fd, "InitialInvertedTets", prevention.initial.inverted);
  }
  grid_out->ShallowCopy(grid);

  TriMesh top;
  top.V = n ? MatrixX3d(layer_points.bottomRows(n)) : MatrixX3d(0, 3);
  top.F = piece.mesh.F;
  vtkSmartPointer<vtkPolyData> surface = trimesh_to_polydata(top);
  vtkNew<vtkIdTypeArray> sid;
  sid->SetName("GlobalIds");
  sid->SetNumberOfTuples(n);
  for (int v = 0; v < n; ++v) sid->SetValue(v, piece.point_gid[v]);
  surface->GetPointData()->SetGlobalIds(sid);
  surface_out->ShallowCopy(surface);
  return Status::Success();
}

}  // namespace shellmaps

#endif
