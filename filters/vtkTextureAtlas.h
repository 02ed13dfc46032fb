#ifndef vtkTextureAtlas_h
#define vtkTextureAtlas_h
// vtkTextureAtlas: a texture atlas for any triangle mesh (spec §1 texture space, core/texture/texture_atlas.h):
// disk charts flattened by LSCM, split while their normalized 2D L2 stretch (Sander 2001)
// exceeds MaxStretch (up to MaxCharts), scaled to one texel density and packed into [0, 1]^2.
// Input: vtkPolyData of triangles (polygons are fan-triangulated). Output: the same points
// and triangles with the cell arrays CornerUV (6 doubles per triangle, as the OBJ reader
// produces: seams kept with shared points), ChartId and L2Stretch2D, and field data Charts,
// GlobalL2Stretch2D, GlobalLinfStretch2D, PackingEfficiency. Fails (vtkErrorMacro, RequestData
// returns 0) on a mesh that is not manifold and oriented, naming the edge, face or vertex.
#include "shellmapsFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class SHELLMAPSFILTERS_EXPORT vtkTextureAtlas : public vtkPolyDataAlgorithm {
 public:
  static vtkTextureAtlas* New();
  vtkTypeMacro(vtkTextureAtlas, vtkPolyDataAlgorithm)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // Split charts whose normalized 2D L2 stretch exceeds this (1 = isometric; default 1.15).
  vtkSetClampMacro(MaxStretch, double, 1.0, 1000.0);
  vtkGetMacro(MaxStretch, double);

  // Stop splitting for stretch at this many charts (0 = no limit).
  vtkSetClampMacro(MaxCharts, int, 0, 1000000);
  vtkGetMacro(MaxCharts, int);

  // Degrees: the initial charts grow while a face's normal is this close to their mean normal.
  vtkSetClampMacro(MaxNormalDeviation, double, 1.0, 180.0);
  vtkGetMacro(MaxNormalDeviation, double);

  // Gap between charts and at the border, as a fraction of the unit square's side.
  vtkSetClampMacro(Gutter, double, 0.0, 0.099);
  vtkGetMacro(Gutter, double);

  // Rotate each chart to its minimal-area bounding box before packing (default on).
  vtkSetMacro(RotateCharts, bool);
  vtkGetMacro(RotateCharts, bool);
  vtkBooleanMacro(RotateCharts, bool);

 protected:
  vtkTextureAtlas();
  ~vtkTextureAtlas() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double MaxStretch = 1.15;
  int MaxCharts = 0;
  double MaxNormalDeviation = 50.0;
  double Gutter = 1.0 / 512;
  bool RotateCharts = true;

 private:
  vtkTextureAtlas(const vtkTextureAtlas&) = delete;
  void operator=(const vtkTextureAtlas&) = delete;
};

#endif
