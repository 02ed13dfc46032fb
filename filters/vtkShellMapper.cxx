// vtkShellMapper: a thin adapter from VTK data to core/shell_map.h and core/geometric_texture.h.
#include "vtkShellMapper.h"

#include <string>
#include <vector>

#include "field_data.h"
#include "core/geometric_texture.h"
#include "core/shell_map.h"
#include "core/texture_charts.h"
#include "shell_grid.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataObject.h"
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

}  // namespace

vtkShellMapper::vtkShellMapper() { this->SetNumberOfInputPorts(2); }

void vtkShellMapper::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TileSize: " << this->TileSize << "\n";
  os << indent << "EdgeTolerance: " << this->EdgeTolerance << "\n";
  os << indent << "SubdivideEdges: " << (this->SubdivideEdges ? "on" : "off") << "\n";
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
  shellmaps::Status st = shellmaps::grid_to_shell(grid, shell);
  if (!st.ok()) return fail("input 0 is not a shell grid: " + st.message);
  if (shell.num_tets() == 0) return fail("input 0 is not a shell grid: it has no tets");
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
  const shellmaps::GeometricTexture g = shellmaps::tile_geometric_texture(points_of(source), F, opts);
  if (!g.status.ok()) return fail("input 1: " + g.status.message);
  this->UpdateProgress(0.4);
  if (this->CheckAbort()) return 1;
  const shellmaps::MappedPoints m = map.to_shell(g.V, progress, this->NumberOfThreads);
  if (m.aborted) return 1;
  if (!m.status.ok()) return fail(m.status.message);

  // 4. Convert back: points, cells, carried data, mapping arrays.
  output->Initialize();
  output->SetPoints(to_points(m.points));
  const vtkIdType nv = g.V.rows();
  vtkPointData* in_pd = source->GetPointData();
  vtkPointData* out_pd = output->GetPointData();
  out_pd->InterpolateAllocate(in_pd, nv);
  vtkNew<vtkIdList> ids;
  std::vector<double> weights;
  for (vtkIdType i = 0; i < nv; ++i) {
    ids->Reset();
    weights.clear();
    for (int k = 0; k < 3; ++k)
      if (g.origin.ids(i, k) >= 0) {
        ids->InsertNextId(g.origin.ids(i, k));
        weights.push_back(g.origin.weights(i, k));
      }
    out_pd->InterpolatePoint(in_pd, i, ids, weights.data());
  }
  vtkNew<vtkIntArray> copy;
  copy->SetName("TileCopy");
  copy->SetNumberOfTuples(nv);
  for (vtkIdType i = 0; i < nv; ++i) copy->SetValue(i, g.copy[i]);
  out_pd->AddArray(copy);
  add_mapping_arrays(out_pd, m);

  const long long copies = g.copies();
  if (auto* out_poly = vtkPolyData::SafeDownCast(output)) {
    vtkNew<vtkCellArray> cells;
    if (g.F.rows() > 0) {
      for (Eigen::Index f = 0; f < g.F.rows(); ++f) {
        const vtkIdType tri_ids[3] = {g.F(f, 0), g.F(f, 1), g.F(f, 2)};
        cells->InsertNextCell(3, tri_ids);
      }
      out_poly->SetPolys(cells);
      vtkCellData* out_cd = out_poly->GetCellData();
      out_cd->CopyAllocate(source->GetCellData(), g.F.rows());
      for (Eigen::Index f = 0; f < g.F.rows(); ++f) out_cd->CopyData(source->GetCellData(), g.face_origin[f], f);
      // A triangle with a corner outside, or with corners in two texture charts (it crosses
      // the gap between charts, so its image is torn across the surface), is flagged.
      const Eigen::VectorXi chart = shellmaps::texture_charts(shell);
      vtkNew<vtkUnsignedCharArray> spans;
      spans->SetName("SpansCharts");
      spans->SetNumberOfTuples(g.F.rows());
      for (Eigen::Index f = 0; f < g.F.rows(); ++f) {
        int c[3];
        for (int k = 0; k < 3; ++k) {
          const int t = m.tet[g.F(f, k)];
          c[k] = t < 0 || chart.size() == 0 ? -1 : chart[(t / 3) % shell.base_faces];  // tet -> base face
        }
        spans->SetValue(f, c[0] < 0 || c[1] < 0 || c[2] < 0 || c[0] != c[1] || c[1] != c[2] ? 1 : 0);
      }
      out_cd->AddArray(spans);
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
  shellmaps::set_field_count(fd, "MappedPoints", nv - m.outside);
  shellmaps::set_field_count(fd, "OutsidePoints", m.outside);
  shellmaps::set_field_count(fd, "TileCopies", copies);
  output->SetFieldData(fd);
  this->UpdateProgress(1.0);
  return 1;
}
