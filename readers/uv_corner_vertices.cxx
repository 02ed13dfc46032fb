#include "readers/uv_corner_vertices.h"

#include <array>
#include <map>
#include <vector>
#include <tuple>

#include "core/mesh/mesh_cleanup.h"
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

namespace shellmaps {

vtkSmartPointer<vtkPolyData> uv_split_polydata(const TriMesh& mesh) {
  std::map<std::tuple<int, double, double>, vtkIdType> index;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> tcoords;
  tcoords->SetName("TCoords");
  tcoords->SetNumberOfComponents(2);
  vtkNew<vtkCellArray> tris;
  const bool uv = mesh.has_uv();
  for (int f = 0; f < mesh.num_faces(); ++f) {
    vtkIdType ids[3];
    for (int c = 0; c < 3; ++c) {
      const int v = mesh.F(f, c);
      const double u = uv ? mesh.UV(f, 2 * c) : 0, w = uv ? mesh.UV(f, 2 * c + 1) : 0;
      auto it = index.emplace(std::make_tuple(v, u, w), points->GetNumberOfPoints()).first;
      if (it->second == points->GetNumberOfPoints()) {
        points->InsertNextPoint(mesh.V(v, 0), mesh.V(v, 1), mesh.V(v, 2));
        tcoords->InsertNextTuple2(u, w);
      }
      ids[c] = it->second;
    }
    tris->InsertNextCell(3, ids);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(tris);
  if (uv) poly->GetPointData()->SetTCoords(tcoords);
  return poly;
}

int weld_uv_split_vertices(TriMesh& mesh, InputNumbering& numbering) {
  if (!mesh.has_uv()) return 0;
  // Each vertex's UV (a split vertex has one; the first corner's).
  std::vector<std::array<double, 2>> uv(static_cast<size_t>(mesh.num_vertices()), {0.0, 0.0});
  std::vector<char> seen(static_cast<size_t>(mesh.num_vertices()), 0);
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int v = mesh.F(f, c);
      if (v < 0 || v >= mesh.num_vertices() || seen[static_cast<size_t>(v)]) continue;
      seen[static_cast<size_t>(v)] = 1;
      uv[static_cast<size_t>(v)] = {mesh.UV(f, 2 * c), mesh.UV(f, 2 * c + 1)};
    }
  // Per position, the vertices met there so far. v goes into the first of them, unless one has
  // v's own UV (two vertices at one place with one UV are two vertices of the file).
  std::map<std::array<double, 3>, std::vector<int>> at;
  Eigen::VectorXi to(mesh.num_vertices());
  int welded = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    std::vector<int>& here = at[{mesh.V(v, 0), mesh.V(v, 1), mesh.V(v, 2)}];
    bool same_uv = false;
    for (int w : here) same_uv = same_uv || uv[static_cast<size_t>(w)] == uv[static_cast<size_t>(v)];
    to[v] = here.empty() || same_uv ? v : here.front();
    here.push_back(v);
    welded += to[v] != v;
  }
  if (welded == 0) return 0;
  // A face never gets a vertex twice: corners of one face stay apart (a degenerate face stays as it was).
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int a = mesh.F(f, c), b = mesh.F(f, (c + 1) % 3);
      if (a != b && to[a] == to[b]) to[a] = a, to[b] = b;
    }
  welded = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (to[to[v]] != to[v]) to[v] = v;  // its target was kept apart: so is it
    welded += to[v] != v;
  }
  if (welded == 0) return 0;
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) mesh.F(f, c) = to[mesh.F(f, c)];
  numbering = after_dropping_vertices(numbering, remove_unreferenced_vertices(mesh));
  return welded;
}

}  // namespace shellmaps
