#ifndef vtkShellValidity_h
#define vtkShellValidity_h
// vtkShellValidity: exact validity check of a shell (spec §5, core/validity/shell_intersections.h).
// Input: a vtkUnstructuredGrid of the shell contract (filters/shell_array_names.h). Output:
// the same grid plus cell arrays (unsigned char 0/1 per tet)
//   InvertedTet           the tet's volume is not positive (exact orient3d),
//   SelfIntersectingFace  the top face of the tet's prism meets another offset face improperly,
//   BaseIntersectingFace  the top face of the tet's prism meets the base surface,
//   DegenerateFace        the top face of the tet's prism has zero area,
//   Offending             any of the above,
// and field data OffsetSelfIntersections, OffsetBaseIntersections (pairs), InvertedTets,
// DegenerateFaces (counts), Valid (1/0), DetectionSeconds. Fails (vtkErrorMacro,
// RequestData returns 0) when the grid is not a shell of the contract.
#include "shellmapsFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class SHELLMAPSFILTERS_EXPORT vtkShellValidity : public vtkUnstructuredGridAlgorithm {
 public:
  static vtkShellValidity* New();
  vtkTypeMacro(vtkShellValidity, vtkUnstructuredGridAlgorithm)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // Threads for the pair and tet tests (0 = 2). The results do not depend on it.
  vtkSetClampMacro(NumberOfThreads, int, 0, 256);
  vtkGetMacro(NumberOfThreads, int);

 protected:
  vtkShellValidity();
  ~vtkShellValidity() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfThreads = 0;

 private:
  vtkShellValidity(const vtkShellValidity&) = delete;
  void operator=(const vtkShellValidity&) = delete;
};

#endif
