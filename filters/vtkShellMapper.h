#ifndef vtkShellMapper_h
#define vtkShellMapper_h
// vtkShellMapper: the shell map at work (spec §8; core/mapping/shell_map.h, core/mapping/geometric_texture.h).
// Input 0: the shell grid of the contract (filters/shell_array_names.h, TextureCorners needed).
// Input 1: geometry, a vtkPolyData or vtkUnstructuredGrid; the output is of the same type.
//   Forward (default): input 1 is a tile, fitted into [0,1]^2 x [0,1] as Fit says. It is laid out
//   over the texture domain (the box of the texture corners) — copies of side TileSize in UV,
//   or once over the whole domain when TileSize = 0 — with w scaled to the texture height;
//   triangles of a vtkPolyData (polygons are triangulated) get their edges longer than
//   EdgeTolerance split (0 = the median shortest texture-tet edge, the local tet size) when
//   SubdivideEdges is on; then every point is mapped texture -> shell. Point data is
//   interpolated from the tile's points, cell data copied from the tile's cells, except the
//   tile's own per-corner UVs (CornerUV), taken at each corner's place on its tile face. Cells of a
//   vtkUnstructuredGrid are copied per tile, not subdivided; lines and vertices of a
//   vtkPolyData are dropped (a warning says how many).
//   Inverse: input 1 lies in shell space; its points are mapped shell -> texture, its cells
//   and data are kept.
// Output point arrays: Outside (unsigned char, 1 where the point lies in no tet; it keeps its
// texture-space or shell-space position), TetId (the tet used, -1 outside), TileCopy (forward);
// forward, triangles: cell array SpansCharts (1 where the image is torn: a corner outside, or
// corners in different texture charts, core/texture/texture_charts.h; with CrossSeams only where the
// seam transitions could not make it whole); field data MappedPoints, OutsidePoints, TileCopies,
// CoveredShare (forward: area share of the base faces whose prisms receive mapped points),
// and for triangles TornTrianglesBefore / TornTriangles (partly mapped and torn, without / with
// the seams), SeamCrossings, OutsideTriangles (no corner in the shell), FarApartTriangles (of the
// torn and outside ones: those the seams would carry whole but whose corners land far apart on
// the surface, core/mapping/seam_mapping.h). Fails (vtkErrorMacro,
// RequestData returns 0) on a missing input, a grid that is not a shell, a bad tile, a forward
// map over an intrinsic texture space (no shared domain), or a map that places no point in the
// shell (the message says why).
#include <string>

#include "shellmapsFiltersModule.h"
#include "vtkPointSetAlgorithm.h"

class SHELLMAPSFILTERS_EXPORT vtkShellMapper : public vtkPointSetAlgorithm {
 public:
  static vtkShellMapper* New();
  vtkTypeMacro(vtkShellMapper, vtkPointSetAlgorithm)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // The shell grid (input 0) and the geometry to map (input 1).
  void SetShellConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  void SetGeometryConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  // UV side of one tile copy (texture units); 0 places the tile once over the whole domain.
  vtkSetClampMacro(TileSize, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TileSize, double);

  // Longest texture-space edge left after subdivision; 0 = the median shortest texture-tet edge.
  vtkSetClampMacro(EdgeTolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(EdgeTolerance, double);

  // Split long edges of triangles before mapping (forward, vtkPolyData; default on).
  vtkSetMacro(SubdivideEdges, bool);
  vtkGetMacro(SubdivideEdges, bool);
  vtkBooleanMacro(SubdivideEdges, bool);

  // Fitting the tile into the unit tile before it is laid out (core/mapping/tile_fit.h): 0 none (the
  // tile is already in [0,1]^3), 1 box (each axis of its bounding box onto [0,1]; default),
  // 2 uniform (proportions kept, largest extent 1, centred).
  vtkSetClampMacro(Fit, int, 0, 2);
  vtkGetMacro(Fit, int);

  // Carry triangles whole across chart seams (spec §10, core/mapping/seam_mapping.h; default on): a
  // triangle with corners in different charts, or partly outside its chart, is mapped through
  // the neighbouring chart by the seam's transition instead of being torn.
  vtkSetMacro(CrossSeams, bool);
  vtkGetMacro(CrossSeams, bool);
  vtkBooleanMacro(CrossSeams, bool);

  // Map shell space -> texture space instead (default off).
  vtkSetMacro(Inverse, bool);
  vtkGetMacro(Inverse, bool);
  vtkBooleanMacro(Inverse, bool);

  // Threads for point location (0 = SHELLMAPS_NUM_THREADS or all cores); results do not depend on it.
  vtkSetClampMacro(NumberOfThreads, int, 0, 256);
  vtkGetMacro(NumberOfThreads, int);

  // The message of the last failure ("" after a success), for callers without an error observer.
  const std::string& GetLastErrorMessage() const { return this->LastErrorMessage; }

 protected:
  vtkShellMapper();
  ~vtkShellMapper() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double TileSize = 0.0;
  double EdgeTolerance = 0.0;
  bool SubdivideEdges = true;
  bool Inverse = false;
  int Fit = 1;
  bool CrossSeams = true;
  int NumberOfThreads = 0;
  std::string LastErrorMessage;

 private:
  vtkShellMapper(const vtkShellMapper&) = delete;
  void operator=(const vtkShellMapper&) = delete;
};

#endif
