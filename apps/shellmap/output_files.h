#pragma once
// The files a subcommand writes, checked before it computes and replaced only once all
// are written: each output is validated when declared (an extension its kind can take,
// an existing folder, not an input file, not an existing non-regular file, not read-only,
// a name the file system accepts), written to a temporary in its folder, and renamed
// into place by commit(). Temporaries not committed are removed on the way out, also on
// SIGINT / SIGTERM. Throws InputError / UsageError naming the path.
#include <string>
#include <sys/types.h>
#include <utility>
#include <vector>

#include "core/mesh/tri_mesh.h"
#include "readers/xml_writer_settings.h"

class vtkDataObject;

namespace shellmap {

// What an output holds; output_extensions() says which files each can be.
enum class OutputKind {
  Shell,         // the tet grid of the output contract
  Grid,          // a grid with extra arrays (stretch -o, check -o)
  Surface,       // a polydata (generate --offset-surface)
  MappedTexture, // shellmap map -o: a polydata or a grid
  UVMesh,        // a mesh with per-corner UVs (atlas -o)
  Mesh,          // a triangle mesh (make-mesh -o, demo)
  Image,         // a vtkImageData (volume -o)
  Text,          // JSON, CSV: any extension
};

// The compressor of .vtu / .vtp / .vti files (readers/xml_writer_settings.h).
using XmlCompression = shellmaps::XmlCompression;

// The one table of lower-case extensions each kind can be written as (empty: any).
const std::vector<std::string>& output_extensions(OutputKind kind);
// "'.vtu'" or "'.vtp', '.vtk'": for help texts and messages.
std::string extension_list(OutputKind kind);

class OutputFiles {
 public:
  // `inputs`: the files the command reads; no output may be one of them.
  explicit OutputFiles(const std::vector<std::string>& inputs);
  ~OutputFiles();  // removes temporaries not committed
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;

  // Validates `path` as an output of `kind` now, before anything is computed.
  void add(const std::string& path, OutputKind kind);
  // Write into the temporary of a declared output.
  void write_dataset(const std::string& path, vtkDataObject* data);
  // The compressor of the XML datasets written from now on (zlib unless set).
  void set_compression(XmlCompression c) { compression_ = c; }
  void write_text(const std::string& path, const std::string& text);
  void write_mesh(const std::string& path, const shellmaps::TriMesh& mesh);
  // Renames every written temporary into place (all outputs must have been written), as a
  // group: when one rename fails, the ones done are undone (previous files put back, new
  // ones removed) and InputError says none was written.
  void commit();

 private:
  struct Output {
    std::string path;         // as the user gave it
    std::string destination;  // where the file goes (the target of a symbolic link)
    std::string temp;
    OutputKind kind;
    bool written = false;
  };
  Output& find(const std::string& path);
  std::vector<std::pair<dev_t, ino_t>> inputs_;
  std::vector<Output> outputs_;
  XmlCompression compression_ = XmlCompression::ZLib;
};

}  // namespace shellmap
