#ifndef vtkShellVolumeTexture_h
#define vtkShellVolumeTexture_h
// vtkShellVolumeTexture: a volume texture sampled in world space through the inverse shell map
// (spec §10; core/mapping/volume_sampling.h, core/mapping/volume_texture.h).
// Input 0: the shell grid of the contract (TextureCorners needed). Input 1 (optional): a
//   vtkImageData over the unit tile (its extent is stretched onto [0,1]^3 whatever its spacing;
//   component 0 of its active point scalars, or of its first point array); without it, the
//   procedural texture ProceduralTexture (0 checker, 1 noise, 2 rings).
// The texture is repeated over texture space like a geometric tile: copies of side TileSize in
// UV (0: once over the UV domain), w from 0 to the texture height.
// Output 0: vtkImageData of SamplingDimensions points spanning the shell's bounds, point array VolumeTexture (float, 0 outside) and vtkGhostType (HIDDENPOINT
//   where the point lies in no shell tet, so volume rendering skips it); field data Voxels,
//   InsideVoxels. Output 1: the shell grid with the point array VolumeTexture at its points.
// Fails (vtkErrorMacro, RequestData returns 0) on a grid that is not a shell, an image without
// point scalars, a dimension below 2, or a grid of more than 2^28 points.
#include <string>

#include "shellmapsFiltersModule.h"
#include "vtkDataObjectAlgorithm.h"

class SHELLMAPSFILTERS_EXPORT vtkShellVolumeTexture : public vtkDataObjectAlgorithm {
 public:
  static vtkShellVolumeTexture* New();
  vtkTypeMacro(vtkShellVolumeTexture, vtkDataObjectAlgorithm)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetShellConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  void SetTextureConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  enum ProceduralTextures { CHECKER = 0, NOISE = 1, RINGS = 2 };
  vtkSetClampMacro(ProceduralTexture, int, 0, 2);
  vtkGetMacro(ProceduralTexture, int);

  // UV side of one texture copy; 0 places it once over the UV domain.
  vtkSetClampMacro(TileSize, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TileSize, double);

  // Grid points along x, y, z over the shell's bounds (each >= 2; default 64 x 64 x 64). Known
  // before the shell is, so the image's whole extent is published in RequestInformation.
  vtkSetVector3Macro(SamplingDimensions, int);
  vtkGetVector3Macro(SamplingDimensions, int);

  const std::string& GetLastErrorMessage() const { return this->LastErrorMessage; }

 protected:
  vtkShellVolumeTexture();
  ~vtkShellVolumeTexture() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int ProceduralTexture = CHECKER;
  double TileSize = 0.0;
  int SamplingDimensions[3] = {64, 64, 64};
  std::string LastErrorMessage;

 private:
  vtkShellVolumeTexture(const vtkShellVolumeTexture&) = delete;
  void operator=(const vtkShellVolumeTexture&) = delete;
};

#endif
