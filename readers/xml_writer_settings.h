#pragma once
// How the project writes VTK XML datasets (.vtu, .vtp, .vti): compressed, as raw appended binary
// data; uncompressed, as inline binary. Raw appended data is not base64-encoded, so it is a
// quarter smaller and several times faster to write and to read than inline binary (164k-vertex
// shell, LZ4: 0.35 s and 63 MB against 2.1 s and 109 MB); every VTK XML reader reads it.
// Uncompressed files stay inline, each array in its own element, so that a file's bytes can be
// compared with some arrays left out (scripts/shell-checksums drops the timing arrays).
#include "shellmapsReadersModule.h"

class vtkXMLWriter;

namespace shellmaps {

// The compressor of the data blocks: vtkLZ4DataCompressor, vtkZLibDataCompressor or none.
enum class XmlCompression { LZ4, ZLib, None };

// Sets `writer` to raw appended data compressed by `compression`: LZ4 at acceleration 1 (VTK's
// level 9, LZ4's own default: a quarter smaller than VTK's level 5 at about the same speed),
// zlib at level 1 (within 3% of level 5's size in half the time); None: inline, uncompressed.
SHELLMAPSREADERS_EXPORT void configure_xml_writer(vtkXMLWriter* writer, XmlCompression compression);

}  // namespace shellmaps
