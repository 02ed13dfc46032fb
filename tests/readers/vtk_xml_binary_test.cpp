// The VTK-free decoder of VTK XML integer arrays (readers/parse/vtk_xml_binary.h) against VTK's
// own writer and reader: every layout vtkXMLUnstructuredGridWriter writes (ascii, inline binary,
// appended raw and base64; no compressor, zlib, LZ4, LZMA; 32- and 64-bit headers; blocks
// smaller than the array) decodes to the offsets and connectivity VTK reads back, and the guard
// of readers/parse/vtk_xml_arrays.h accepts them all.
#include "readers/parse/vtk_xml_binary.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "readers/parse/vtk_xml_arrays.h"
#include "readers/read_vtk_xml.h"
#include "support/test_paths.h"
#include "vtkCellArray.h"
#include "vtkLZ4DataCompressor.h"
#include "vtkLZMADataCompressor.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtkXMLUnstructuredGridWriter.h"
#include "vtkZLibDataCompressor.h"

namespace shellmaps {
namespace {

// 40 tets over 60 points, with offsets 4, 8, ... and connectivity 0, 1, ..., 159 mod 60.
vtkNew<vtkUnstructuredGrid> tets() {
  vtkNew<vtkUnstructuredGrid> g;
  vtkNew<vtkPoints> pts;
  for (int i = 0; i < 60; ++i) pts->InsertNextPoint(i, i * i % 7, i % 5);
  g->SetPoints(pts);
  for (vtkIdType t = 0; t < 40; ++t) {
    const vtkIdType ids[4] = {(4 * t) % 60, (4 * t + 1) % 60, (4 * t + 2) % 60, (4 * t + 3) % 60};
    g->InsertNextCell(10, 4, ids);
  }
  return g;
}

std::string write(vtkUnstructuredGrid* g, int mode, bool base64, const char* compressor, bool header64) {
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetInputData(g);
  w->WriteToOutputStringOn();
  w->SetDataMode(mode);
  w->SetEncodeAppendedData(base64);
  w->SetHeaderTypeToUInt32();
  if (header64) w->SetHeaderTypeToUInt64();
  const std::string c = compressor;
  if (c == "none") w->SetCompressor(nullptr);
  else if (c == "zlib") w->SetCompressor(vtkNew<vtkZLibDataCompressor>());
  else if (c == "lz4") w->SetCompressor(vtkNew<vtkLZ4DataCompressor>());
  else w->SetCompressor(vtkNew<vtkLZMADataCompressor>());
  w->SetBlockSize(64);  // several blocks, and values that straddle none (64 is a multiple of 8)
  EXPECT_EQ(w->Write(), 1);
  return w->GetOutputString();
}

std::vector<int64_t> decode(const std::string& file, const std::string& name) {
  const VtkXmlEncoding e = vtk_xml_encoding(file);
  const size_t p = file.find("Name=\"" + name + "\"");
  EXPECT_NE(p, std::string::npos);
  const size_t open = file.rfind('<', p), close = file.find('>', p);
  const std::string_view tag(file.data() + open, close - open);
  const size_t end = file.find("</DataArray>", close);
  const std::string_view body(file.data() + close + 1, end - close - 1);
  std::vector<int64_t> values;
  uint64_t count = 0;
  const Status s = visit_vtk_xml_integers(tag, body, e, 1000, count, [&](uint64_t i, int64_t v) {
    EXPECT_EQ(i, values.size());
    values.push_back(v);
    return true;
  });
  EXPECT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(count, values.size());
  return values;
}

TEST(VtkXmlBinary, DecodesEveryLayoutVtkWrites) {
  auto g = tets();
  std::vector<int64_t> offsets, connectivity;
  for (vtkIdType t = 0; t < 40; ++t) offsets.push_back(4 * (t + 1));
  for (vtkIdType t = 0; t < 40; ++t)
    for (int k = 0; k < 4; ++k) connectivity.push_back((4 * t + k) % 60);
  int layouts = 0;
  for (int mode : {0, 1, 2})  // ascii, binary, appended
    for (bool base64 : {false, true})
      for (const char* c : {"none", "zlib", "lz4", "lzma"})
        for (bool h64 : {false, true}) {
          if (mode != 2 && base64) continue;  // the encoding flag only concerns appended data
          if (mode == 0 && (std::string(c) != "none" || h64)) continue;
          const std::string file = write(g, mode, base64, c, h64);
          SCOPED_TRACE("mode " + std::to_string(mode) + (base64 ? " base64 " : " raw ") + c + (h64 ? " UInt64" : " UInt32"));
          EXPECT_EQ(decode(file, "offsets"), offsets);
          EXPECT_EQ(decode(file, "connectivity"), connectivity);
          const Status s = check_vtk_xml_arrays(file);
          EXPECT_TRUE(s.ok()) << s.message;
          ++layouts;
        }
  EXPECT_EQ(layouts, 1 + 8 + 16);
}

TEST(VtkXmlBinary, TheGuardRefusesAnOffsetPastTheConnectivity) {
  auto g = tets();
  const std::string ascii = write(g, 0, false, "none", false);
  const size_t body = ascii.find('>', ascii.find("Name=\"offsets\"")) + 1;  // "4 8 12 ... 160"
  std::string past = ascii;
  past.replace(past.find("160", body), 3, "9000000000");
  const Status s = check_vtk_xml_arrays(past);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message, "piece 0: <Cells> offset 39 is 9000000000, past the 160 connectivity values");
  std::string down = ascii;
  down.replace(down.find("8", body), 1, "2");  // 4 2 12: the second offset goes back
  EXPECT_EQ(check_vtk_xml_arrays(down).message,
            "piece 0: <Cells> offset 1 is 2, below the offset before it (4)");
}

TEST(VtkXmlBinary, RefusesDataShorterThanItsHeaderAndBlocksThatCannotHoldWhatTheySay) {
  VtkXmlEncoding e;
  uint64_t count = 0;
  auto none = [](uint64_t, int64_t) { return true; };
  // Header 16 bytes (UInt32 little endian) but only 8 bytes of Int64 data: one value, no more.
  const std::string tag = "<DataArray type=\"Int64\" format=\"binary\"";
  EXPECT_TRUE(visit_vtk_xml_integers(tag, "EAAAAAEAAAAAAAAA", e, 10, count, none).ok());
  EXPECT_EQ(count, 1u);
  // A zlib array whose one block says 2^31 bytes from 3 compressed ones.
  e.compressor = "vtkZLibDataCompressor";
  // nblocks 1, blocksize 2^31, last 2^31, compressed 3 (UInt32 LE), base64 of those 16 bytes:
  const std::string header = "AQAAAAAAAIAAAACAAwAAAA==";
  const Status s = visit_vtk_xml_integers(tag, header + "AAAA", e, 10, count, none);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message.find("more than its 3 compressed bytes can hold"), std::string::npos) << s.message;
}

// VTK's reader divides by a compressed header's block size and indexes its blocks by offset /
// block size: a zero block size (SIGFPE in vtkXMLDataParser::ReadCompressedData, found by the
// fuzzer), a last block larger than the block size, or a last block without blocks must each be
// refused by the guard, for every array of an appended raw zlib file, and read_vtk_xml must say
// so instead of handing the file to VTK.
TEST(VtkXmlBinary, RefusesCompressedHeadersVtkWouldDivideByZeroOn) {
  auto g = tets();
  const std::string good = write(g, 2, false, "zlib", false);
  ASSERT_TRUE(check_vtk_xml_arrays(good).ok());
  const size_t appended = good.find('_', good.find("<AppendedData")) + 1;
  const auto dir = test::scratch_dir("RefusesCompressedHeadersVtkWouldDivideByZeroOn");
  int cases = 0;
  for (const char* name : {"Points", "connectivity", "offsets", "types"}) {
    const size_t at = good.find(std::string("Name=\"") + name + "\"");
    ASSERT_NE(at, std::string::npos) << name;
    const size_t open = good.rfind('<', at), close = good.find('>', at);
    const std::string tag = good.substr(open, close - open);
    const size_t o = tag.find("offset=\"");
    ASSERT_NE(o, std::string::npos);
    const size_t header = appended + std::stoull(tag.substr(o + 8));
    uint32_t words[3];
    std::memcpy(words, good.data() + header, sizeof words);  // blocks, block size, last block (LE)
    ASSERT_GT(words[0], 0u);
    ASSERT_GT(words[1], 0u);
    struct Patch {
      uint32_t blocks, block_size, last;
      const char* says;
    };
    const uint32_t last = words[2] ? words[2] : words[1];
    for (const Patch& p : {Patch{words[0], 0, 0, " of 0 bytes"},
                           Patch{words[0], last - 1, last, "is larger than its block size"},
                           Patch{0, last, last, "says no blocks but a last block"}}) {
      std::string bad = good;
      const uint32_t w[3] = {p.blocks, p.block_size, p.last};
      std::memcpy(&bad[header], w, sizeof w);
      SCOPED_TRACE(std::string(name) + ": " + p.says);
      const Status s = check_vtk_xml_arrays(bad);
      ASSERT_FALSE(s.ok());
      EXPECT_NE(s.message.find(name), std::string::npos) << s.message;
      EXPECT_NE(s.message.find(p.says), std::string::npos) << s.message;
      const std::string path = (dir / (std::string(name) + std::to_string(cases) + ".vtu")).string();
      std::ofstream(path, std::ios::binary) << bad;
      vtkNew<vtkXMLUnstructuredGridReader> reader;
      const Status r = read_vtk_xml(path, reader, "VTK XML unstructured grid (.vtu)");
      ASSERT_FALSE(r.ok());
      EXPECT_NE(r.message.find(p.says), std::string::npos) << r.message;
      ++cases;
    }
  }
  EXPECT_EQ(cases, 12);
}

}  // namespace
}  // namespace shellmaps
