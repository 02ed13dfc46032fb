// vtkShellMapper: a thin adapter from VTK data to core/mapping/shell_map.h and core/mapping/geometric_texture.h.
#include "vtkShellMapper.h"

#include <Eigen/LU>

#include <string>
#include <vector>

#include "field_data.h"
#include "core/mapping/corner_uv_transfer.h"
#include "core/mapping/covered_share.h"
#include "core/mapping/geometric_texture.h"
#include "core/mapping/seam_mapping.h"
#include "core/mapping/seam_transitions.h"
#include "core/texture/seam_residual.h"
#include "core/mapping/shell_map.h"
#include "core/texture/texture_charts.h"
#include "core/mapping/tile_fit.h"
#include "core/shell/face_of_tet.h"
#include "shell_grid.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

vtkStandardNewMacro(vtkShellMapper);

namespace {

shellmaps::MatrixX3d points_of(vtkPointSet* ps) {
  shellmaps::MatrixX3d P(ps->GetNumberOfPoints(), 3);
  for (vtkIdType i = 0; i < ps->GetNumberOfPoints(); ++i) ps->GetPoint(i, &P(i, 0));
  return P;
}

vtkSmartPointer<vtkPoints> to_points(const shellmaps::MatrixX3d& P) {
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(P.rows());
  for (Eigen::Index i = 0; i < P.rows(); ++i) pts->SetPoint(i, P(i, 0), P(i, 1), P(i, 2));
  return pts;
}

// The tile's own per-corner UVs (cell array CornerUV, as the OBJ reader gives them) carried
// onto the output triangles at the corners' positions on their tile faces; copying the cell
// value would give a subdivided triangle its whole tile face's corners. Dropped if not carried.
void carry_corner_uvs(vtkCellData* tile_cd, const shellmaps::MatrixX3i& tile_F, const shellmaps::MatrixX3i& out_F,
                      const shellmaps::GeometricTexture& g, const Eigen::VectorXi& point_source, vtkCellData* out_cd) {
  vtkDataArray* in = tile_cd->GetArray("CornerUV");
  if (!in || in->GetNumberOfComponents() != 6 || in->GetNumberOfTuples() != tile_F.rows()) return;
  shellmaps::MatrixX6d tile_uv(tile_F.rows(), 6), uv;
  for (Eigen::Index f = 0; f < tile_F.rows(); ++f)
    for (int k = 0; k < 6; ++k) tile_uv(f, k) = in->GetComponent(f, k);
  out_cd->RemoveArray("CornerUV");
  if (!shellmaps::transfer_corner_uvs(tile_F, tile_uv, out_F, g.face_origin, g.origin, point_source, uv).ok()) return;
  vtkNew<vtkDoubleArray> out;
  out->SetName("CornerUV");
  out->SetNumberOfComponents(6);
  out->SetNumberOfTuples(uv.rows());
  for (Eigen::Index f = 0; f < uv.rows(); ++f)
    for (int k = 0; k < 6; ++k) out->SetComponent(f, k, uv(f, k));
  out_cd->AddArray(out);
}

// Outside and TetId point arrays of a mapping.
void add_mapping_arrays(vtkPointData* pd, const shellmaps::MappedPoints& m) {
  vtkNew<vtkUnsignedCharArray> outside;
  outside->SetName("Outside");
  outside->SetNumberOfTuples(m.tet.size());
  vtkNew<vtkIntArray> tet;
  tet->SetName("TetId");
  tet->SetNumberOfTuples(m.tet.size());
  for (Eigen::Index i = 0; i < m.tet.size(); ++i) {
    outside->SetValue(i, m.tet[i] < 0 ? 1 : 0);
    tet->SetValue(i, m.tet[i]);
  }
  pd->RemoveArray("Outside");
  pd->RemoveArray("TetId");
  pd->AddArray(outside);
  pd->AddArray(tet);
}

// True when every tet of the shell is inverted against its texture tet (det J <= 0, spec §6).
bool inverted_shell(const shellmaps::Shell& s) {
  for (int t = 0; t < s.num_tets(); ++t) {
    Eigen::Matrix3d P, Q;
    for (int k = 0; k < 3; ++k) {
      P.col(k) = (s.texture_corners.block<1, 3>(t, 3 * (k + 1)) - s.texture_corners.block<1, 3>(t, 0)).transpose();
      Q.col(k) = (s.X.row(s.T(t, k + 1)) - s.X.row(s.T(t, 0))).transpose();
    }
    const int sign = s.texture_orientation.size() == s.num_tets() ? s.texture_orientation[t] : 1;
    if (Q.determinant() * P.determinant() * sign > 0) return false;
  }
  return true;
}

}  // namespace

vtkShellMapper::vtkShellMapper() { this->SetNumberOfInputPorts(2); }

void vtkShellMapper::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TileSize: " << this->TileSize << "\n";
  os << indent << "EdgeTolerance: " << this->EdgeTolerance << "\n";
  os << indent << "SubdivideEdges: " << (this->SubdivideEdges ? "on" : "off") << "\n";
  os << indent << "Fit: " << shellmaps::to_string(static_cast<shellmaps::TileFit>(this->Fit)) << "\n";
  os << indent << "CrossSeams: " << (this->CrossSeams ? "on" : "off") << "\n";
  os << indent << "Inverse: " << (this->Inverse ? "on" : "off") << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "LastErrorMessage: " << this->LastErrorMessage << "\n";
}

int vtkShellMapper::FillInputPortInformation(int port, vtkInformation* info) {
  if (port == 0) {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  } else {
    info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  }
  return 1;
}

int vtkShellMapper::FillOutputPortInformation(int, vtkInformation* info) {
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkPointSet");
  return 1;
}

int vtkShellMapper::RequestDataObject(vtkInformation*, vtkInformationVector** inputVector,
                                      vtkInformationVector* outputVector) {
  vtkDataObject* in = this->GetNumberOfInputConnections(1) > 0 ? vtkDataObject::GetData(inputVector[1], 0) : nullptr;
  vtkInformation* out_info = outputVector->GetInformationObject(0);
  vtkDataObject* out = out_info->Get(vtkDataObject::DATA_OBJECT());
  const bool poly = !vtkUnstructuredGrid::SafeDownCast(in);  // a vtkPolyData output unless input 1 is a grid
  if (!out || (poly ? !vtkPolyData::SafeDownCast(out) : !vtkUnstructuredGrid::SafeDownCast(out))) {
    vtkSmartPointer<vtkDataObject> fresh;
    if (poly) fresh = vtkSmartPointer<vtkPolyData>::New();
    else fresh = vtkSmartPointer<vtkUnstructuredGrid>::New();
    out_info->Set(vtkDataObject::DATA_OBJECT(), fresh);
  }
  return 1;
}

int vtkShellMapper::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                vtkInformationVector* outputVector) {
  this->LastErrorMessage.clear();
  auto fail = [this](const std::string& message) {
    this->LastErrorMessage = message;
    vtkErrorMacro(<< message);
    return 0;
  };
  // 1. Validate the inputs.
  vtkUnstructuredGrid* grid = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkPointSet* geometry = vtkPointSet::GetData(inputVector[1], 0);
  vtkPointSet* output = vtkPointSet::GetData(outputVector, 0);
  if (!grid) return fail("input 0 must be the shell grid (vtkUnstructuredGrid)");
  if (!geometry || !output) return fail("input 1 must be a vtkPolyData or a vtkUnstructuredGrid");
  shellmaps::Shell shell;
  shellmaps::ShellGridLabels labels;
  shellmaps::Status st = shellmaps::grid_to_shell(grid, shell, &labels);
  if (!st.ok()) return fail("input 0 is not a shell grid: " + st.message);
  if (shell.num_tets() == 0) return fail("input 0 is not a shell grid: it has no tets");
  if (!this->Inverse && labels.texture_space == "intrinsic")
    return fail("input 0: the shell's texture space is intrinsic (every prism its own detached copy, no shared "
                "texture domain to lay a tile over): regenerate it with --texture uv or atlas (TextureSpace UV or Atlas)");
  // 2. Index the shell.
  shellmaps::ShellMap map;
  st = map.build(shell, !this->Inverse, this->Inverse);
  if (!st.ok()) return fail("input 0 is not a usable shell: " + st.message);
  this->UpdateProgress(0.2);
  if (this->CheckAbort()) return 1;
  shellmaps::Progress progress;
  progress.report = [this](double f, const std::string&) { this->UpdateProgress(0.4 + 0.55 * f); };
  progress.aborted = [this]() { return this->CheckAbort(); };

  vtkNew<vtkFieldData> fd;
  if (this->Inverse) {
    // 3-4. Inverse: the same cells, points mapped shell -> texture.
    const shellmaps::MappedPoints m = map.to_texture(points_of(geometry), progress, this->NumberOfThreads);
    if (m.aborted) return 1;
    if (!m.status.ok()) return fail(m.status.message);
    if (m.tet.size() > 0 && m.outside == m.tet.size())
      return fail("input 1: none of its " + std::to_string(m.tet.size()) +
                  " points lies in the shell (the inverse map takes points in shell space, the shell's world "
                  "coordinates" + std::string(inverted_shell(shell) ? "; and every tet of the shell is inverted" : "") +
                  ")");
    output->ShallowCopy(geometry);
    output->SetPoints(to_points(m.points));
    add_mapping_arrays(output->GetPointData(), m);
    shellmaps::set_field_count(fd, "MappedPoints", m.tet.size() - m.outside);
    shellmaps::set_field_count(fd, "OutsidePoints", m.outside);
    shellmaps::set_field_count(fd, "TileCopies", 0);
    output->SetFieldData(fd);
    this->UpdateProgress(1.0);
    return 1;
  }

  // 3. Forward: lay the tile out over the texture domain, subdivide, map.
  vtkSmartPointer<vtkPolyData> tile_poly;
  auto* in_poly = vtkPolyData::SafeDownCast(geometry);
  auto* in_grid = vtkUnstructuredGrid::SafeDownCast(geometry);
  shellmaps::MatrixX3i F(0, 3);
  vtkPointSet* source = geometry;  // whose points and point/cell data the output carries
  if (in_poly && in_poly->GetNumberOfPolys() > 0) {
    const vtkIdType dropped = in_poly->GetNumberOfVerts() + in_poly->GetNumberOfLines() + in_poly->GetNumberOfStrips();
    if (dropped > 0) vtkWarningMacro(<< dropped << " vertex, line or strip cells of input 1 are not mapped (only polygons)");
    vtkNew<vtkPolyData> polys_only;
    polys_only->SetPoints(in_poly->GetPoints());
    polys_only->SetPolys(in_poly->GetPolys());
    polys_only->GetPointData()->ShallowCopy(in_poly->GetPointData());
    // Cell data of polygons: the polygons come after the vertices and lines in VTK's cell order.
    const vtkIdType first_poly = in_poly->GetNumberOfVerts() + in_poly->GetNumberOfLines();
    vtkCellData* cd = polys_only->GetCellData();
    cd->CopyAllocate(in_poly->GetCellData(), in_poly->GetNumberOfPolys());
    for (vtkIdType c = 0; c < in_poly->GetNumberOfPolys(); ++c) cd->CopyData(in_poly->GetCellData(), first_poly + c, c);
    vtkNew<vtkTriangleFilter> tri;
    tri->SetInputData(polys_only);
    tri->PassVertsOff();
    tri->PassLinesOff();
    tri->Update();
    tile_poly = tri->GetOutput();
    source = tile_poly;
    F.resize(tile_poly->GetNumberOfPolys(), 3);
    vtkIdType c = 0, npts;
    const vtkIdType* pts;
    auto it = vtk::TakeSmartPointer(tile_poly->GetPolys()->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++c) {
      it->GetCurrentCell(npts, pts);
      if (npts != 3) return fail("input 1: polygon " + std::to_string(c) + " could not be triangulated");
      for (int k = 0; k < 3; ++k) F(c, k) = static_cast<int>(pts[k]);
    }
  }
  shellmaps::TilingOptions opts;
  opts.domain = shellmaps::texture_domain(shell.texture_corners);
  opts.tile_size = this->TileSize;
  if (this->SubdivideEdges && F.rows() > 0)
    opts.edge_tolerance = this->EdgeTolerance > 0 ? this->EdgeTolerance
                                                  : shellmaps::median_texture_edge(shell.texture_corners);
  const shellmaps::MatrixX3d tile =
      shellmaps::fit_tile(points_of(source), static_cast<shellmaps::TileFit>(this->Fit));
  const shellmaps::GeometricTexture g = shellmaps::tile_geometric_texture(tile, F, opts);
  if (!g.status.ok()) return fail("input 1: " + g.status.message);
  this->UpdateProgress(0.4);
  if (this->CheckAbort()) return 1;
  const shellmaps::MappedPoints plain = map.to_shell(g.V, progress.sub(0.0, 0.6), this->NumberOfThreads);
  if (plain.aborted) return 1;
  if (!plain.status.ok()) return fail(plain.status.message);
  if (plain.tet.size() > 0 && plain.outside == plain.tet.size()) {
    std::string why;
    if (this->Fit == 0 && !shellmaps::in_unit_box(tile))
      why = "the tile does not lie in the unit box [0,1]^3 and Fit is none (--fit none): fit it with box or uniform";
    else if (inverted_shell(shell))
      why = "every tet of the shell is inverted";
    else
      why = "the tile's copies fall outside every texture tet";
    return fail("input 1: none of the " + std::to_string(plain.tet.size()) + " mapped points lies in the shell: " + why);
  }
  // Triangles are carried whole across chart seams (spec §10); points alone map plainly.
  shellmaps::SeamMappedTriangles whole;
  const bool cross = this->CrossSeams && g.F.rows() > 0;
  if (cross) {
    whole = shellmaps::map_across_seams(map, shellmaps::seam_transitions(shell), g.V, g.F, plain, 8,
                                        progress.sub(0.6, 1.0), this->NumberOfThreads);
    if (whole.aborted) return 1;
    if (!whole.status.ok()) return fail(whole.status.message);
  }
  shellmaps::MappedPoints m;
  m.points = cross ? whole.points : plain.points;
  m.tet = cross ? whole.tet : plain.tet;
  m.outside = (m.tet.array() < 0).count();
  const shellmaps::MatrixX3i& out_F = cross ? whole.F : g.F;
  auto source_of = [&](Eigen::Index i) { return cross ? whole.source[i] : static_cast<int>(i); };

  // 4. Convert back: points, cells, carried data, mapping arrays.
  output->Initialize();
  output->SetPoints(to_points(m.points));
  const vtkIdType nv = m.points.rows();
  vtkPointData* in_pd = source->GetPointData();
  vtkPointData* out_pd = output->GetPointData();
  out_pd->InterpolateAllocate(in_pd, nv);
  vtkNew<vtkIdList> ids;
  std::vector<double> weights;
  for (vtkIdType i = 0; i < nv; ++i) {
    ids->Reset();
    weights.clear();
    const int o = source_of(i);
    for (int k = 0; k < 3; ++k)
      if (g.origin.ids(o, k) >= 0) {
        ids->InsertNextId(g.origin.ids(o, k));
        weights.push_back(g.origin.weights(o, k));
      }
    out_pd->InterpolatePoint(in_pd, i, ids, weights.data());
  }
  vtkNew<vtkIntArray> copy;
  copy->SetName("TileCopy");
  copy->SetNumberOfTuples(nv);
  for (vtkIdType i = 0; i < nv; ++i) copy->SetValue(i, g.copy[source_of(i)]);
  out_pd->AddArray(copy);
  add_mapping_arrays(out_pd, m);

  const long long copies = g.copies();
  if (auto* out_poly = vtkPolyData::SafeDownCast(output)) {
    vtkNew<vtkCellArray> cells;
    if (out_F.rows() > 0) {
      for (Eigen::Index f = 0; f < out_F.rows(); ++f) {
        const vtkIdType tri_ids[3] = {out_F(f, 0), out_F(f, 1), out_F(f, 2)};
        cells->InsertNextCell(3, tri_ids);
      }
      out_poly->SetPolys(cells);
      vtkCellData* out_cd = out_poly->GetCellData();
      out_cd->CopyAllocate(source->GetCellData(), out_F.rows());
      for (Eigen::Index f = 0; f < out_F.rows(); ++f) out_cd->CopyData(source->GetCellData(), g.face_origin[f], f);
      carry_corner_uvs(source->GetCellData(), F, out_F, g, cross ? whole.source : Eigen::VectorXi(), out_cd);
      // A triangle with a corner outside, or with corners in two texture charts (it crosses
      // the gap between charts, so its image is torn across the surface), is flagged; with
      // CrossSeams only those the seam transitions could not make whole.
      const Eigen::VectorXi chart = shellmaps::texture_charts(shell);
      vtkNew<vtkUnsignedCharArray> spans;
      spans->SetName("SpansCharts");
      spans->SetNumberOfTuples(out_F.rows());
      long long torn_before = 0, outside = 0;  // partly mapped and torn; no corner mapped
      for (Eigen::Index f = 0; f < g.F.rows(); ++f) {
        int c[3];
        for (int k = 0; k < 3; ++k) {
          const int t = plain.tet[g.F(f, k)];
          c[k] = t < 0 || chart.size() == 0 ? -1 : chart[shellmaps::face_of_tet(shell, t)];
        }
        const bool torn = c[0] < 0 || c[1] < 0 || c[2] < 0 || c[0] != c[1] || c[1] != c[2];
        const bool none = c[0] < 0 && c[1] < 0 && c[2] < 0;
        torn_before += torn && !none;
        outside += none;
        spans->SetValue(f, cross ? static_cast<unsigned char>(whole.torn[f]) : torn ? 1 : 0);
      }
      out_cd->AddArray(spans);
      shellmaps::set_field_count(fd, "TornTrianglesBefore", torn_before);
      shellmaps::set_field_count(fd, "TornTriangles", cross ? whole.torn_after : torn_before);
      shellmaps::set_field_count(fd, "SeamCrossings", whole.crossed);
      shellmaps::set_field_count(fd, "FarApartTriangles", cross ? whole.far_apart : 0);
      shellmaps::set_field_count(fd, "OutsideTriangles", cross ? whole.outside_triangles : outside);
    } else {
      for (vtkIdType i = 0; i < nv; ++i) cells->InsertNextCell(1, &i);  // a point cloud: one vertex per point
      out_poly->SetVerts(cells);
    }
  } else if (auto* out_grid = vtkUnstructuredGrid::SafeDownCast(output)) {
    const vtkIdType n = geometry->GetNumberOfPoints(), nc = in_grid ? in_grid->GetNumberOfCells() : 0;
    out_grid->Allocate(copies * nc);
    vtkCellData* out_cd = out_grid->GetCellData();
    out_cd->CopyAllocate(geometry->GetCellData(), copies * nc);
    vtkNew<vtkIdList> cell_ids;
    for (long long c = 0; c < copies; ++c)
      for (vtkIdType cell = 0; cell < nc; ++cell) {
        in_grid->GetCellPoints(cell, cell_ids);
        for (vtkIdType k = 0; k < cell_ids->GetNumberOfIds(); ++k) cell_ids->SetId(k, cell_ids->GetId(k) + c * n);
        const vtkIdType id = out_grid->InsertNextCell(in_grid->GetCellType(cell), cell_ids);
        out_cd->CopyData(geometry->GetCellData(), cell, id);
      }
  }
  shellmaps::set_field_value(fd, "CoveredShare", shellmaps::covered_share(shell, m.tet));
  if (this->TileSize > 0) {  // how far the seams are from symmetries of the tiling (spec §10)
    const shellmaps::BaseFaceUVs fuv = shellmaps::base_face_uvs(shell);
    shellmaps::MatrixX3i BF(static_cast<Eigen::Index>(fuv.verts.size()), 3);
    shellmaps::MatrixX6d BUV(BF.rows(), 6);
    for (Eigen::Index f = 0; f < BF.rows(); ++f)
      for (int k = 0; k < 3; ++k) {
        BF(f, k) = fuv.verts[static_cast<size_t>(f)][static_cast<size_t>(k)];
        BUV(f, 2 * k) = fuv.uv[static_cast<size_t>(f)][static_cast<size_t>(k)].x();
        BUV(f, 2 * k + 1) = fuv.uv[static_cast<size_t>(f)][static_cast<size_t>(k)].y();
      }
    const shellmaps::SeamResidual sr = shellmaps::seam_residual(BF, BUV, this->TileSize);
    shellmaps::set_field_value(fd, "SeamResidualMax", sr.max);
    shellmaps::set_field_value(fd, "SeamResidualMean", sr.mean);
  }
  shellmaps::set_field_count(fd, "MappedPoints", nv - m.outside);
  shellmaps::set_field_count(fd, "OutsidePoints", m.outside);
  shellmaps::set_field_count(fd, "TileCopies", copies);
  output->SetFieldData(fd);
  this->UpdateProgress(1.0);
  return 1;
}
