#ifndef vtkShellCheckerboard_h
#define vtkShellCheckerboard_h
// vtkShellCheckerboard: the volumetric checkerboard of the paper's Figures 8-9 on any dataset
// lying in a shell (the offset surface, a cut through the shell, the shell grid itself).
// Input 0: any vtkDataSet in shell space; input 1: the shell grid of the contract
// (filters/shell_array_names.h). Each point of input 0 is mapped to texture space by the
// inverse shell map (core/mapping/shell_map.h) and coloured by core/mapping/checkerboard.h with cubes of side
// CellSize (texture units; 0 = half the texture height, or a tenth of the smallest UV side
// when the height is 0), anchored at the texture domain's lower corner shifted down by half a
// cube in w so that the base (w = 0) and the offset surface (w = H) lie inside cubes.
// Output: input 0 plus point arrays Checkerboard (int: 0 or 1, -1 outside the shell) and
// TexturePoint (3 doubles, the texture-space image; the input point when outside), field data
// CheckerboardCellSize and OutsidePoints. Fails (vtkErrorMacro, RequestData returns 0) when
// input 1 is not a shell grid.
#include "shellmapsFiltersModule.h"
#include "vtkPassInputTypeAlgorithm.h"

class SHELLMAPSFILTERS_EXPORT vtkShellCheckerboard : public vtkPassInputTypeAlgorithm {
 public:
  static vtkShellCheckerboard* New();
  vtkTypeMacro(vtkShellCheckerboard, vtkPassInputTypeAlgorithm)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // The shell grid (input 1).
  void SetShellConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  // Side of one checkerboard cube in texture units; 0 = automatic (see above).
  vtkSetClampMacro(CellSize, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(CellSize, double);

  // Threads for point location (0 = SHELLMAPS_NUM_THREADS or all cores).
  vtkSetClampMacro(NumberOfThreads, int, 0, 256);
  vtkGetMacro(NumberOfThreads, int);

 protected:
  vtkShellCheckerboard();
  ~vtkShellCheckerboard() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double CellSize = 0.0;
  int NumberOfThreads = 0;

 private:
  vtkShellCheckerboard(const vtkShellCheckerboard&) = delete;
  void operator=(const vtkShellCheckerboard&) = delete;
};

#endif
