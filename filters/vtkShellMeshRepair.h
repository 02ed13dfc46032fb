#ifndef vtkShellMeshRepair_h
#define vtkShellMeshRepair_h
// vtkShellMeshRepair: a dirty triangle mesh made fit for vtkShellGenerator (core/mesh/mesh_repair.h):
// coincident vertices merged (MergeTolerance, a fraction of the bounding-box diagonal),
// collapsed, duplicate and zero-area faces removed, non-manifold edges and vertices split,
// faces reoriented (majority of their component, closed components outward), unreferenced
// vertices dropped. Output: the repaired vtkPolyData (triangles, CornerUV kept unless zero-area
// faces were rebuilt) with field data MergedVertices, CollapsedFaces, DuplicateFaces,
// NonManifoldEdges, NonManifoldVertices, SplitVertices, ReorientedFaces, ZeroAreaFaces,
// UnreferencedVertices; with SelfIntersections on, faces that cross others are repaired too
// (closed parts united, CGAL remeshing, else cut and filled: core/mesh/self_intersection_repair.h)
// and counted in SelfIntersectingFaces, UnitedParts, CutFaces, FillFaces, OpenHoles. Fails (vtkErrorMacro, RequestData returns 0, empty output) naming
// what cannot be repaired (a non-orientable band's edge, a non-finite point, ...).
#include "shellmapsFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class SHELLMAPSFILTERS_EXPORT vtkShellMeshRepair : public vtkPolyDataAlgorithm {
 public:
  static vtkShellMeshRepair* New();
  vtkTypeMacro(vtkShellMeshRepair, vtkPolyDataAlgorithm)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // Vertices closer than this fraction of the bounding-box diagonal are merged (0: none).
  vtkSetClampMacro(MergeTolerance, double, 0.0, 0.1);
  vtkGetMacro(MergeTolerance, double);

  // Also repair faces that cross other faces (off by default: it may change the surface there).
  vtkSetMacro(SelfIntersections, bool);
  vtkGetMacro(SelfIntersections, bool);
  vtkBooleanMacro(SelfIntersections, bool);

 protected:
  vtkShellMeshRepair() = default;
  ~vtkShellMeshRepair() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double MergeTolerance = 1e-9;
  bool SelfIntersections = false;

 private:
  vtkShellMeshRepair(const vtkShellMeshRepair&) = delete;
  void operator=(const vtkShellMeshRepair&) = delete;
};

#endif
