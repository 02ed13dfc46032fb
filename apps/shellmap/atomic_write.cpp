#include "atomic_write.h"

#include "output_files.h"
#include "vtkPolyData.h"

namespace shellmap {

void write_dataset_atomically(vtkDataObject* data, const std::string& path) {
  OutputFiles files({});
  files.add(path, vtkPolyData::SafeDownCast(data) ? OutputKind::Surface : OutputKind::MappedTexture);
  files.write_dataset(path, data);
  files.commit();
}

void write_mesh_atomically(const shellmaps::TriMesh& mesh, const std::string& path) {
  OutputFiles files({});
  files.add(path, OutputKind::Mesh);
  files.write_mesh(path, mesh);
  files.commit();
}

void write_text_atomically(const std::string& text, const std::string& path) {
  OutputFiles files({});
  files.add(path, OutputKind::Text);
  files.write_text(path, text);
  files.commit();
}

}  // namespace shellmap
