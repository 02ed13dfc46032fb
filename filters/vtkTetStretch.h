#ifndef vtkTetStretch_h
#define vtkTetStretch_h
// vtkTetStretch: per-tet and global tetrahedron stretch of a shell map (spec §6).
// Input and output: a vtkUnstructuredGrid of the shell contract (filters/shell_array_names.h)
// with the cell array TextureCorners (12 doubles per tet) and optionally TextureOrientation.
// Output = input plus cell arrays L2Stretch, LinfStretch, MinSingularValue,
// JacobianDeterminant (det J times the texture orientation), ShellVolume, TextureVolume,
// and field data GlobalL2Stretch (normalized L2n), GlobalL2StretchRaw, GlobalLinfStretch
// (normalized), GlobalLinfStretchRaw, InvertedTetCount, TetCount. When the global
// vtkMultiProcessController has more than one process, the sums are reduced across ranks
// (sum, max) so every rank reports the figures of the whole distributed shell.
// Fails (vtkErrorMacro, RequestData returns 0) when TextureCorners is missing or a cell is
// not a tetrahedron.
#include "shellmapsFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class SHELLMAPSFILTERS_EXPORT vtkTetStretch : public vtkUnstructuredGridAlgorithm {
 public:
  static vtkTetStretch* New();
  vtkTypeMacro(vtkTetStretch, vtkUnstructuredGridAlgorithm)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // Threads for the per-tet loop (0 = SHELLMAPS_NUM_THREADS or all cores). The results
  // do not depend on it.
  vtkSetClampMacro(NumberOfThreads, int, 0, 256);
  vtkGetMacro(NumberOfThreads, int);

  // Reduce the global sums across the ranks of the global controller (default on).
  vtkSetMacro(ReduceAcrossProcesses, bool);
  vtkGetMacro(ReduceAcrossProcesses, bool);
  vtkBooleanMacro(ReduceAcrossProcesses, bool);

 protected:
  vtkTetStretch();
  ~vtkTetStretch() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfThreads = 0;
  bool ReduceAcrossProcesses = true;

 private:
  vtkTetStretch(const vtkTetStretch&) = delete;
  void operator=(const vtkTetStretch&) = delete;
};

#endif
