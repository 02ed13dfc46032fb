#pragma once
// The values of one integer DataArray of a VTK XML file, decoded without VTK: inline ASCII,
// inline binary (base64) and appended (raw or base64) data, with a UInt32 or UInt64 header,
// either byte order, uncompressed or in zlib, LZ4 or LZMA blocks — the layouts vtkXMLWriter
// writes. The decoder never allocates from a count the file states beyond what the file can
// hold: blocks are decompressed one at a time into at most a bounded multiple of their
// compressed size, and each value is handed to a visitor rather than stored.
// The guard of cell offsets (readers/parse/vtk_xml_arrays.h) stands on it: VTK 9.2 allocates
// the connectivity from the last offset and aborts when that allocation fails.
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "core/base/status.h"

namespace shellmaps {

// How the file stores its binary data: the <VTKFile> attributes and the <AppendedData> section.
struct VtkXmlEncoding {
  int header_bytes = 4;            // header_type UInt32 (4) or UInt64 (8)
  bool big_endian = false;         // byte_order
  std::string compressor;          // "", vtkZLibDataCompressor, vtkLZ4DataCompressor, vtkLZMADataCompressor
  std::string_view appended;       // the bytes after the '_' of <AppendedData>
  bool appended_base64 = false;    // encoding="base64" (else raw)
};

// The encoding of a whole file (its root element and appended section).
VtkXmlEncoding vtk_xml_encoding(std::string_view file);

// Decodes a binary or appended array (format="binary" | "appended") and hands its bytes, in
// order, to chunk(data, n) until chunk returns false; `bytes` receives how many were decoded —
// fewer than its header states when the data ends early or stops being base64 (as VTK's reader
// would fail there). Fails, naming what is wrong, on a header that is cut short, a block that
// cannot hold what it states, or a block that does not decompress. `stated`, when given,
// receives the byte count the header states (the sum of the blocks' sizes when compressed).
Status decode_vtk_xml_binary(std::string_view tag, std::string_view body, const VtkXmlEncoding& encoding,
                             uint64_t& bytes, const std::function<bool(const uint8_t*, size_t)>& chunk,
                             uint64_t* stated = nullptr);

// Calls visit(i, value) for values 0, 1, ... of the integer DataArray (Int8 ... UInt64, any
// format) whose start tag is `tag` and whose inline text (between the tag and </DataArray>) is
// `body`, until visit returns false or `limit` values were visited; `count` receives how many
// values the array holds.
Status visit_vtk_xml_integers(std::string_view tag, std::string_view body, const VtkXmlEncoding& encoding,
                              uint64_t limit, uint64_t& count,
                              const std::function<bool(uint64_t, int64_t)>& visit);

// The next whitespace-separated token of an ASCII array's text from `at` (advanced past it);
// false at the end.
bool next_vtk_xml_token(std::string_view body, size_t& at, std::string_view& token);

// Bytes per value of a VTK XML word type (Int8 ... Float64), 0 for String, Bit or an unknown word.
int vtk_xml_word_size(std::string_view type);

}  // namespace shellmaps
