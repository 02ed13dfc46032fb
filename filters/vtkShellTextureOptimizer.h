#ifndef vtkShellTextureOptimizer_h
#define vtkShellTextureOptimizer_h
// vtkShellTextureOptimizer: texture-space optimization of a shell map (spec §7; core/texture/texture_optimizer.h).
// Input and output: a vtkUnstructuredGrid of the shell contract (filters/shell_array_names.h) in a
// layered texture space ('uv' or 'lscm'). The output is the input with the cell array TextureCorners
// replaced by the optimized corners (only upper-layer, non-chart-boundary texture vertices move, within
// their planes w = w_l), and field data L2Before, L2After, LinfBefore, LinfAfter (normalized, spec §6),
// InvertedBefore, InvertedAfter, OptimizerIterations, MovedVertices, MovableVertices, AcceptedMoves,
// OptimizerTime (seconds). Fails (vtkErrorMacro, RequestData returns 0) when the input is not a tet
// shell with TextureCorners, or its texture space is not layered (intrinsic).
#include "shellmapsFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class SHELLMAPSFILTERS_EXPORT vtkShellTextureOptimizer : public vtkUnstructuredGridAlgorithm {
 public:
  static vtkShellTextureOptimizer* New();
  vtkTypeMacro(vtkShellTextureOptimizer, vtkUnstructuredGridAlgorithm)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // Passes over the movable texture vertices (default 10).
  vtkSetClampMacro(Iterations, int, 0, 100000);
  vtkGetMacro(Iterations, int);

  // Seed of the random search directions (std::mt19937_64); same seed, same result.
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);

  // Move every layer above the base (k > 1), not only the top layer (default off).
  vtkSetMacro(AllLayers, bool);
  vtkGetMacro(AllLayers, bool);
  vtkBooleanMacro(AllLayers, bool);

  // Random directions per vertex and iteration (default 4).
  vtkSetClampMacro(Directions, int, 1, 64);
  vtkGetMacro(Directions, int);

 protected:
  vtkShellTextureOptimizer();
  ~vtkShellTextureOptimizer() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Iterations = 10;
  int Seed = 1;
  bool AllLayers = false;
  int Directions = 4;

 private:
  vtkShellTextureOptimizer(const vtkShellTextureOptimizer&) = delete;
  void operator=(const vtkShellTextureOptimizer&) = delete;
};

#endif
