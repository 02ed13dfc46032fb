#include "gather_pieces.h"

#include <algorithm>
#include <numeric>
#include <vector>

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCleanPolyData.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

namespace shellmaps {

namespace {

// The appended pieces renumbered by their global ids: point i of the result is the i-th
// smallest global point id (the numbering of the undistributed mesh when the ids came from
// it), cells in the order of their global cell ids when present.
vtkSmartPointer<vtkPolyData> merge_by_global_ids(vtkPolyData* all, vtkDataArray* point_gids) {
  const vtkIdType np = all->GetNumberOfPoints();
  std::vector<vtkIdType> gid(static_cast<size_t>(np));
  for (vtkIdType p = 0; p < np; ++p) gid[p] = static_cast<vtkIdType>(point_gids->GetTuple1(p));
  std::vector<vtkIdType> unique = gid;
  std::sort(unique.begin(), unique.end());
  unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
  auto index_of = [&unique](vtkIdType g) {
    return static_cast<vtkIdType>(std::lower_bound(unique.begin(), unique.end(), g) - unique.begin());
  };
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataType(all->GetPoints()->GetDataType());
  pts->SetNumberOfPoints(static_cast<vtkIdType>(unique.size()));
  out->GetPointData()->CopyAllocate(all->GetPointData(), static_cast<vtkIdType>(unique.size()));
  for (vtkIdType p = 0; p < np; ++p) {
    const vtkIdType q = index_of(gid[p]);
    pts->SetPoint(q, all->GetPoint(p));
    out->GetPointData()->CopyData(all->GetPointData(), p, q);
  }
  out->SetPoints(pts);

  const vtkIdType nc = all->GetNumberOfCells();
  std::vector<vtkIdType> order(static_cast<size_t>(nc));
  std::iota(order.begin(), order.end(), 0);
  if (vtkDataArray* cell_gids = all->GetCellData()->GetGlobalIds())
    std::stable_sort(order.begin(), order.end(),
                     [cell_gids](vtkIdType a, vtkIdType b) { return cell_gids->GetTuple1(a) < cell_gids->GetTuple1(b); });
  vtkNew<vtkCellArray> polys;
  out->GetCellData()->CopyAllocate(all->GetCellData(), nc);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c : order) {
    all->GetCellPoints(c, ids);
    for (vtkIdType j = 0; j < ids->GetNumberOfIds(); ++j) ids->SetId(j, index_of(gid[ids->GetId(j)]));
    const vtkIdType at = polys->InsertNextCell(ids);
    out->GetCellData()->CopyData(all->GetCellData(), c, at);
  }
  out->SetPolys(polys);
  return out;
}

}  // namespace

vtkSmartPointer<vtkPolyData> gather_pieces_on_root(vtkPolyData* piece, vtkMultiProcessController* controller) {
  vtkNew<vtkPolyData> local;
  if (piece) local->ShallowCopy(piece);
  std::vector<vtkSmartPointer<vtkDataObject>> received;
  controller->Gather(local, received, 0);
  if (controller->GetLocalProcessId() != 0) return nullptr;
  std::vector<vtkPolyData*> nonempty;
  for (const auto& d : received) {
    vtkPolyData* p = vtkPolyData::SafeDownCast(d);
    if (p && p->GetNumberOfCells() > 0) nonempty.push_back(p);
  }
  auto whole = vtkSmartPointer<vtkPolyData>::New();
  if (nonempty.empty()) return whole;
  if (nonempty.size() == 1) {
    whole->ShallowCopy(nonempty[0]);
    return whole;
  }
  vtkNew<vtkAppendPolyData> append;
  for (vtkPolyData* p : nonempty) append->AddInputData(p);
  append->Update();
  vtkPolyData* all = append->GetOutput();
  if (vtkDataArray* gids = all->GetPointData()->GetGlobalIds()) return merge_by_global_ids(all, gids);
  // Without global ids: merge the points the pieces repeat on their shared borders. Pieces
  // compute those independently (a sphere source's pieces differ there by round-off): merge
  // within 1e-10 of the bounding-box diagonal. The numbering is then the pieces' order, so
  // the consistent prism split (spec §2) may differ from a serial run's.
  vtkNew<vtkCleanPolyData> merge;
  merge->SetInputData(all);
  merge->PointMergingOn();
  merge->ToleranceIsAbsoluteOff();
  merge->SetTolerance(1e-10);
  merge->ConvertLinesToPointsOff();
  merge->ConvertPolysToLinesOff();
  merge->ConvertStripsToPolysOff();
  merge->Update();
  whole->ShallowCopy(merge->GetOutput());
  return whole;
}

}  // namespace shellmaps
