#pragma once
// vtkOBJMeshReader: reads Wavefront OBJ files that keep one point per `v` line (no splitting at UV seams, unlike
// vtkOBJReader) and the per-corner texture coordinates as the 6-component cell array
// "CornerUV" (u0 v0 u1 v1 u2 v2), so a shell built on the output keeps its connectivity.
// The output is a vtkPolyData of triangles over shared double points; bad input
// (truncated file, non-finite coordinate, index out of range or repeated) is a
// vtkErrorMacro naming the file and line, and a failed RequestData.
#include "shellmapsReadersModule.h"
#include "vtkPolyDataAlgorithm.h"

class SHELLMAPSREADERS_EXPORT vtkOBJMeshReader : public vtkPolyDataAlgorithm {
 public:
  static vtkOBJMeshReader* New();
  vtkTypeMacro(vtkOBJMeshReader, vtkPolyDataAlgorithm)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // The file to read.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

  // 1 when the file name ends in .obj (any case) and the file exists.
  static int CanReadFile(const char* name);

 protected:
  vtkOBJMeshReader();
  ~vtkOBJMeshReader() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

 private:
  vtkOBJMeshReader(const vtkOBJMeshReader&) = delete;
  void operator=(const vtkOBJMeshReader&) = delete;
};
