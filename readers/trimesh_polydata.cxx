#include "trimesh_polydata.h"

#include <cmath>
#include <vector>

#include "core/geometry/polygon_triangulation.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

namespace shellmaps {

namespace {

struct Triangle {
  int v[3];
  double uv[6];
  vtkIdType cell;  // the polydata cell it comes from
};

// The input ids of `tris`: InputVertexId / InputFaceId when present, else the point ids and
// the polygon numbers (cell ids past the vertex and line cells); empty where the identity.
void input_numbering_of(vtkPolyData* poly, const std::vector<Triangle>& tris, vtkIdType poly_offset,
                        InputNumbering& numbering) {
  vtkDataArray* vid = poly->GetPointData()->GetArray(arrays::InputVertexId);
  if (vid && vid->GetNumberOfComponents() == 1 && vid->GetNumberOfTuples() == poly->GetNumberOfPoints()) {
    numbering.vertex.resize(poly->GetNumberOfPoints());
    for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i) numbering.vertex[i] = static_cast<int>(vid->GetTuple1(i));
  }
  vtkDataArray* fid = poly->GetCellData()->GetArray(arrays::InputFaceId);
  if (fid && (fid->GetNumberOfComponents() != 1 || fid->GetNumberOfTuples() != poly->GetNumberOfCells())) fid = nullptr;
  bool identity = true;
  Eigen::VectorXi face(static_cast<Eigen::Index>(tris.size()));
  for (size_t f = 0; f < tris.size(); ++f) {
    face[f] = static_cast<int>(fid ? fid->GetTuple1(tris[f].cell) : tris[f].cell - poly_offset);
    identity = identity && face[f] == static_cast<int>(f);
  }
  if (!identity) numbering.face = face;
}

}  // namespace

Status polydata_to_trimesh(vtkPolyData* poly, TriMesh& mesh, std::vector<std::string>* warnings,
                           InputNumbering* numbering) {
  mesh = TriMesh();
  if (numbering) *numbering = InputNumbering();
  if (!poly) return Status::Error(StatusCode::InvalidArgument, "no polydata given");
  const vtkIdType np = poly->GetNumberOfPoints();
  mesh.V.resize(np, 3);
  for (vtkIdType i = 0; i < np; ++i) {
    poly->GetPoint(i, &mesh.V(i, 0));
    if (!std::isfinite(mesh.V(i, 0)) || !std::isfinite(mesh.V(i, 1)) || !std::isfinite(mesh.V(i, 2)))
      return Status::Error(StatusCode::InvalidMesh, "vertex " + std::to_string(i) + " has a non-finite coordinate")
          .at_vertex(static_cast<int>(i));
  }
  if (warnings) {
    if (poly->GetNumberOfVerts() > 0)
      warnings->push_back(std::to_string(poly->GetNumberOfVerts()) + " vertex cells skipped");
    if (poly->GetNumberOfLines() > 0)
      warnings->push_back(std::to_string(poly->GetNumberOfLines()) + " line cells skipped");
  }

  // Per-corner UVs: the CornerUV cell array (indexed by cell id over verts, lines,
  // polys, strips in VTK's order), else point texture coordinates.
  vtkDataArray* corner_uv = poly->GetCellData()->GetArray(arrays::CornerUV);
  if (corner_uv && corner_uv->GetNumberOfComponents() != 6) corner_uv = nullptr;
  vtkDataArray* point_uv = poly->GetPointData()->GetTCoords();
  if (point_uv && point_uv->GetNumberOfComponents() < 2) point_uv = nullptr;
  const bool with_uv = corner_uv || point_uv;

  std::vector<Triangle> tris;
  tris.reserve(poly->GetNumberOfPolys() + poly->GetNumberOfStrips());
  const vtkIdType poly_offset = poly->GetNumberOfVerts() + poly->GetNumberOfLines();
  auto corner = [&](vtkIdType cell, int corner_in_cell, vtkIdType point, double* uv) {
    if (corner_uv && corner_in_cell < 3) {
      uv[0] = corner_uv->GetComponent(cell, 2 * corner_in_cell);
      uv[1] = corner_uv->GetComponent(cell, 2 * corner_in_cell + 1);
    } else if (point_uv) {
      uv[0] = point_uv->GetComponent(point, 0);
      uv[1] = point_uv->GetComponent(point, 1);
    } else {
      uv[0] = uv[1] = 0.0;
    }
  };

  vtkIdType npts;
  const vtkIdType* pts;
  std::vector<int> poly_ids, corners;
  vtkCellArray* polys = poly->GetPolys();
  vtkIdType cell = poly_offset;
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts); ++cell) {
    if (npts < 3)
      return Status::Error(StatusCode::InvalidMesh,
                           "polygon " + std::to_string(cell - poly_offset) + " has fewer than 3 points")
          .at_face(static_cast<int>(cell - poly_offset));
    poly_ids.resize(static_cast<size_t>(npts));
    for (vtkIdType j = 0; j < npts; ++j) {
      if (pts[j] < 0 || pts[j] >= np)
        return Status::Error(StatusCode::InvalidMesh, "polygon " + std::to_string(cell - poly_offset) +
                                                          ": point index " + std::to_string(pts[j]) +
                                                          " out of range (" + std::to_string(np) + " points)")
            .at_face(static_cast<int>(cell - poly_offset));
      poly_ids[static_cast<size_t>(j)] = static_cast<int>(pts[j]);
    }
    corners.clear();
    const Status st = triangulate_polygon(mesh.V.data(), poly_ids.data(), static_cast<int>(npts), corners);
    if (!st.ok())
      return Status::Error(StatusCode::InvalidMesh, "polygon " + std::to_string(cell - poly_offset) + ": " + st.message)
          .at_face(static_cast<int>(cell - poly_offset));
    for (size_t k = 0; k < corners.size(); k += 3) {
      Triangle t;
      for (int c = 0; c < 3; ++c) {
        const int local = corners[k + static_cast<size_t>(c)];
        t.v[c] = poly_ids[static_cast<size_t>(local)];
        corner(cell, npts == 3 ? c : 3, pts[local], t.uv + 2 * c);
      }
      t.cell = cell;
      tris.push_back(t);
    }
  }
  vtkCellArray* strips = poly->GetStrips();
  for (strips->InitTraversal(); strips->GetNextCell(npts, pts); ++cell) {
    for (vtkIdType j = 0; j < npts; ++j)
      if (pts[j] < 0 || pts[j] >= np)
        return Status::Error(StatusCode::InvalidMesh, "triangle strip " + std::to_string(cell - poly_offset) +
                                                          ": point index " + std::to_string(pts[j]) + " out of range");
    for (vtkIdType j = 0; j + 2 < npts; ++j) {
      Triangle t;
      const bool odd = j % 2;
      const vtkIdType ids[3] = {j, odd ? j + 2 : j + 1, odd ? j + 1 : j + 2};
      for (int c = 0; c < 3; ++c) {
        t.v[c] = static_cast<int>(pts[ids[c]]);
        corner(cell, 3, pts[ids[c]], t.uv + 2 * c);
      }
      t.cell = cell;
      tris.push_back(t);
    }
  }

  mesh.F.resize(static_cast<Eigen::Index>(tris.size()), 3);
  if (with_uv) mesh.UV.resize(static_cast<Eigen::Index>(tris.size()), 6);
  for (size_t f = 0; f < tris.size(); ++f) {
    for (int c = 0; c < 3; ++c) mesh.F(f, c) = tris[f].v[c];
    if (with_uv)
      for (int c = 0; c < 6; ++c) mesh.UV(f, c) = tris[f].uv[c];
  }
  if (numbering) input_numbering_of(poly, tris, poly_offset, *numbering);
  return Status::Success();
}

vtkSmartPointer<vtkPolyData> trimesh_to_polydata(const TriMesh& mesh, const InputNumbering* numbering) {
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh.num_vertices());
  for (int i = 0; i < mesh.num_vertices(); ++i) points->SetPoint(i, mesh.V(i, 0), mesh.V(i, 1), mesh.V(i, 2));
  poly->SetPoints(points);
  const vtkIdType nf = mesh.num_faces();
  vtkNew<vtkIdTypeArray> offsets, conn;
  offsets->SetNumberOfTuples(nf + 1);
  conn->SetNumberOfTuples(3 * nf);
  for (vtkIdType f = 0; f < nf; ++f) {
    offsets->SetValue(f, 3 * f);
    for (int c = 0; c < 3; ++c) conn->SetValue(3 * f + c, mesh.F(f, c));
  }
  offsets->SetValue(nf, 3 * nf);
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, conn);
  poly->SetPolys(polys);
  if (mesh.has_uv()) {
    vtkNew<vtkDoubleArray> uv;
    uv->SetName(arrays::CornerUV);
    uv->SetNumberOfComponents(6);
    uv->SetNumberOfTuples(nf);
    std::copy(mesh.UV.data(), mesh.UV.data() + 6 * nf, uv->GetPointer(0));
    poly->GetCellData()->AddArray(uv);
  }
  if (numbering && numbering->vertex.size() == mesh.num_vertices()) {
    vtkNew<vtkIdTypeArray> ids;
    ids->SetName(arrays::InputVertexId);
    ids->SetNumberOfTuples(mesh.num_vertices());
    for (int i = 0; i < mesh.num_vertices(); ++i) ids->SetValue(i, numbering->vertex[i]);
    poly->GetPointData()->AddArray(ids);
  }
  if (numbering && numbering->face.size() == nf) {
    vtkNew<vtkIdTypeArray> ids;
    ids->SetName(arrays::InputFaceId);
    ids->SetNumberOfTuples(nf);
    for (vtkIdType f = 0; f < nf; ++f) ids->SetValue(f, numbering->face[f]);
    poly->GetCellData()->AddArray(ids);
  }
  return poly;
}

}  // namespace shellmaps
