#pragma once
// vtkOFFMeshReader: reads OFF (Geomview) files: OFF/COFF/NOFF headers, polygons fan-triangulated.
// The output is a vtkPolyData of triangles over shared double points; bad input
// (truncated file, non-finite coordinate, index out of range or repeated) is a
// vtkErrorMacro naming the file and line, and a failed RequestData.
#include "shellmapsReadersModule.h"
#include "vtkPolyDataAlgorithm.h"

class SHELLMAPSREADERS_EXPORT vtkOFFMeshReader : public vtkPolyDataAlgorithm {
 public:
  static vtkOFFMeshReader* New();
  vtkTypeMacro(vtkOFFMeshReader, vtkPolyDataAlgorithm)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // The file to read.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

  // 1 when the file name ends in .off (any case) and the file exists.
  static int CanReadFile(const char* name);

 protected:
  vtkOFFMeshReader();
  ~vtkOFFMeshReader() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

 private:
  vtkOFFMeshReader(const vtkOFFMeshReader&) = delete;
  void operator=(const vtkOFFMeshReader&) = delete;
};
