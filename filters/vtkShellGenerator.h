#ifndef vtkShellGenerator_h
#define vtkShellGenerator_h
// vtkShellGenerator: the shell of a triangle mesh (spec §1-§4), a thin adapter over
// core/generation/shell_generation.h (generate_shell).
// Input: vtkPolyData triangles (polygons fan-triangulated), optional per-corner UVs in the
// 6-component cell array "CornerUV" (or point texture coordinates), optional point array
// HeightArrayName as the per-vertex height.
// Output port 0: vtkUnstructuredGrid of VTK_TETRA cells in the contract of
// filters/shell_array_names.h (layer-major points, TextureCorners, PrismId, Layer,
// BaseVertexId, field data Method, Height, Layers, TextureSpace, ...), plus field data
// TimeAssemble, TimeFactor, TimeSolve, TimeTotal (seconds), HeightAbsolute, and MaxOffsetOverH /
// MeanOffsetOverH (spec §10: largest |p_(l,i) - p_(0,i)| / ((l / k) h_i), mean top-layer offset / h_i).
// Output port 1: the offset surface S' (layer k) as vtkPolyData with the base connectivity.
// Bad input (non-manifold, non-orientable, degenerate face, height <= 0, bad height array)
// fails RequestData with a vtkErrorMacro naming the face, edge or vertex; the message is
// also kept in GetLastErrorMessage().
// In MPI runs (pvbatch, pvserver) the generator gathers the input's pieces on rank 0 and
// builds the whole shell there (one global solve); ranks > 0 output empty pieces. Downstream
// figures reduced across ranks (vtkTetStretch) equal the serial ones; apply ParaView's
// Redistribute DataSet to spread the shell over the ranks.
#include <string>

#include "shellmapsFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class vtkPolyData;

class SHELLMAPSFILTERS_EXPORT vtkShellGenerator : public vtkUnstructuredGridAlgorithm {
 public:
  static vtkShellGenerator* New();
  vtkTypeMacro(vtkShellGenerator, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MethodType { POISSON = 0, POISSON_LSQ = 1, NORMAL = 2, DISTANCE_GRADIENT = 3, BARRIER = 4 };
  enum TextureSpaceType { TEXTURE_AUTO = -1, TEXTURE_INTRINSIC = 0, TEXTURE_UV = 1, TEXTURE_LSCM = 2,
                          TEXTURE_ATLAS = 3 };

  // The offset method (spec §3-§4): 0 poisson, 1 poisson-lsq, 2 normal, 3 distance-gradient,
  // 4 barrier (inversion-free descent, certified valid). Default: core's ShellOptions.
  // The range leaves room for more methods later; unknown ones fail in RequestData.
  vtkSetClampMacro(Method, int, 0, 15);
  vtkGetMacro(Method, int);

  // Global height h: a fraction of the bounding-box diagonal when HeightIsFraction is on
  // (default; value: core's ShellOptions), else absolute (units of the input points). Must be > 0 at RequestData.
  vtkSetClampMacro(Height, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Height, double);
  vtkSetMacro(HeightIsFraction, bool);
  vtkGetMacro(HeightIsFraction, bool);
  vtkBooleanMacro(HeightIsFraction, bool);

  // Name of a 1-component point array of the input holding h_i per vertex (read like
  // Height: a fraction or absolute). Empty (default) or "None" (the plugin's choice for no
  // array): the global Height.
  vtkSetStdStringFromCharMacro(HeightArrayName);
  vtkGetCharFromStdStringMacro(HeightArrayName);

  // Number of layers k >= 1 (spec §2.4).
  vtkSetClampMacro(Layers, int, 1, 1024);
  vtkGetMacro(Layers, int);

  // Texture space: -1 auto (uv when the input has UVs, else atlas; default),
  // 0 intrinsic (detached right prisms), 1 uv (fails when the input has none), 2 lscm (a
  // least-squares conformal chart computed from the geometry, core/texture/lscm.h; disk-shaped inputs only),
  // 3 atlas (a multi-chart texture atlas computed from the geometry, core/texture/texture_atlas.h; any mesh).
  vtkSetClampMacro(TextureSpace, int, -1, 3);
  vtkGetMacro(TextureSpace, int);

  // Spec §5: detect self-intersections and inverted tets exactly and lower the height only
  // where needed (core/generation/intersection_prevention.h); default on. The output then carries the
  // point array AchievedHeight (absolute, of each point's base vertex), the cell array
  // AchievedHeight (its prism's base face: mean of the vertices'), and field data
  // MinAchievedHeightFraction, PreventionIterations and RedirectedVertices (vertices whose
  // method direction no height could fix, moved along a valid extrusion direction).
  // Method barrier certifies its shell by the same detection whatever this flag; its
  // AchievedHeight arrays hold the heights its energy was certified at, PreventionIterations
  // its detection rounds.
  // Method barrier (4, core/offset/barrier/barrier_offset.h): descent iterations in all (>= 1) and the
  // relative energy drop per step below which the descent stops.
  vtkSetClampMacro(BarrierIterations, int, 1, 100000);
  vtkGetMacro(BarrierIterations, int);
  vtkSetClampMacro(BarrierTolerance, double, 0.0, 1.0);
  vtkGetMacro(BarrierTolerance, double);

  // The height ceiling R (spec §10, >= 1, default 1): every shell vertex within (l / k) R h_i of
  // its base vertex. The barrier method holds it in its descent, Poisson is clamped to it; the
  // distance-gradient baseline is left as published (MaxOffsetOverH shows where it exceeds h).
  vtkSetClampMacro(MaxHeightRatio, double, 1.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaxHeightRatio, double);

  vtkSetMacro(PreventIntersections, bool);
  vtkGetMacro(PreventIntersections, bool);
  vtkBooleanMacro(PreventIntersections, bool);

  // Where the Poisson system is solved: 0 direct (default: the pieces are gathered
  // on rank 0 and CHOLMOD solves there, as described above), 1 distributed (each rank keeps
  // its piece: point GlobalIds needed on more than one rank, triangles only; one global CG +
  // algebraic multigrid solve by PETSc, filters/distributed_shell.h; each rank outputs the tets
  // of its own faces with point and cell GlobalIds numbering the serial shell; field data
  // Solver, SolverRanks, CGIterations, GhostValuesPerMatVec, GlobalBaseVertices/Faces, and the
  // exact validity of the whole shell across ranks: OffsetSelfIntersections, OffsetBaseIntersections,
  // InvertedTets, DegenerateFaces, Valid, CrossRankPairs).
  // With PreventIntersections the serial loop of spec §5 runs across the ranks
  // (distributed/distributed_prevention.h: the same rounds and lowered vertices, AchievedHeight
  // arrays and field data as above, plus PreventionStop and LoweredVertices); a vertex without
  // a valid extrusion direction, which the direct path pins on a refined mesh (spec §10), is
  // refused. Distributed serves Method poisson with the intrinsic texture space (refused
  // otherwise, naming the setting); the other methods stay
  // gathered on rank 0 (field data Solver "direct (gathered on rank 0)"), refused above
  // MaxGatheredFaces base faces times layers. Unavailable (an error) in builds without PETSc.
  enum SolverType { SOLVER_DIRECT = 0, SOLVER_DISTRIBUTED = 1 };
  vtkSetClampMacro(Solver, int, 0, 1);
  vtkGetMacro(Solver, int);
  vtkSetClampMacro(MaxGatheredFaces, vtkIdType, 1, VTK_ID_MAX);
  vtkGetMacro(MaxGatheredFaces, vtkIdType);

  // The message of the last failed RequestData ("" after a success).
  const char* GetLastErrorMessage() const { return this->LastErrorMessage.c_str(); }

  // Output port 1: the offset surface.
  vtkPolyData* GetOffsetSurface();

 protected:
  vtkShellGenerator();
  ~vtkShellGenerator() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  // Solver distributed, Method poisson: this rank's piece of the shell (collective).
  int RequestDistributed(vtkPolyData* input, vtkUnstructuredGrid* grid_out, vtkPolyData* surface_out);

  // Method, Height, HeightIsFraction, Layers, BarrierIterations, BarrierTolerance and
  // MaxHeightRatio default to core's ShellOptions (set in the constructor); the others are
  // the filter's own choices.
  int Method;
  double Height;
  bool HeightIsFraction;
  std::string HeightArrayName;
  int Layers;
  int TextureSpace = TEXTURE_AUTO;
  bool PreventIntersections = true;
  int BarrierIterations;
  double BarrierTolerance;
  int Solver = SOLVER_DIRECT;
  vtkIdType MaxGatheredFaces = 4000000;  // about 20 GB for the barrier method on one node
  double MaxHeightRatio;
  std::string LastErrorMessage;

 private:
  vtkShellGenerator(const vtkShellGenerator&) = delete;
  void operator=(const vtkShellGenerator&) = delete;
};

#endif
