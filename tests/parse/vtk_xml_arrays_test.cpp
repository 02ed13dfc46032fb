// The array checks that stand before VTK's XML readers (readers/parse/vtk_xml_arrays.h)
// and the extent counts of header_counts.h.
#include "readers/parse/vtk_xml_arrays.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "readers/parse/header_counts.h"
#include "readers/parse/vtk_xml_binary.h"

namespace shellmaps {
namespace {

// A one-piece .vtu with `cells` cells (the cell arrays are all this test looks at) and a cell
// data array of `comps` components holding `values`.
std::string vtu(int cells, int comps, const std::string& values, const std::string& type = "Float64",
                const std::string& format = "ascii") {
  return "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"4\" NumberOfCells=\"" +
         std::to_string(cells) +
         "\"><PointData><DataArray type=\"Int32\" Name=\"p\" format=\"ascii\">0 1 2 3</DataArray></PointData>"
         "<CellData><DataArray type=\"" + type + "\" Name=\"c\" NumberOfComponents=\"" + std::to_string(comps) +
         "\" format=\"" + format + "\">" + values + "</DataArray></CellData></Piece></UnstructuredGrid></VTKFile>";
}

TEST(VtkXmlArrays, AcceptsExactlyEnoughValuesAndMore) {
  EXPECT_TRUE(check_vtk_xml_arrays(vtu(2, 3, "1 2 3\n4 5 6")).ok());
  EXPECT_TRUE(check_vtk_xml_arrays(vtu(2, 3, " -1.5e3 +2 .5 4. 5E-2 6 7")).ok());  // one extra: VTK ignores it
  EXPECT_TRUE(check_vtk_xml_arrays(vtu(0, 3, "")).ok());
}

TEST(VtkXmlArrays, RefusesTooFewValuesNamingPieceArrayAndCounts) {
  const Status s = check_vtk_xml_arrays(vtu(2, 3, "1 2 3 4 5"));
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message, "piece 0: cell data array 'c' holds 5 values where 2 cells x 3 components need 6");
}

TEST(VtkXmlArrays, RefusesAValueTheArraysTypeCannotParse) {
  Status s = check_vtk_xml_arrays(vtu(1, 3, "0 . 1"));
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message, "piece 0: cell data array 'c': value 1 ('.') is not a number of type Float64");
  EXPECT_FALSE(check_vtk_xml_arrays(vtu(1, 2, "nan 1")).ok());       // an istream >> double refuses it
  EXPECT_FALSE(check_vtk_xml_arrays(vtu(1, 2, "1 1.5", "Int64")).ok());  // not an integer
  EXPECT_TRUE(check_vtk_xml_arrays(vtu(1, 2, "-7 12", "Int64")).ok());
}

TEST(VtkXmlArrays, BinaryCellDataIsDecodedAndCountedAndAppendedBytesAreNotReadAsTags) {
  const std::string one = "CAAAAAAAAAAAAPg/";  // base64 of a UInt32 header (8 bytes) and the Float64 1.5
  EXPECT_TRUE(check_vtk_xml_arrays(vtu(1, 1, one, "Float64", "binary")).ok());
  EXPECT_EQ(check_vtk_xml_arrays(vtu(5, 3, one, "Float64", "binary")).message,
            "piece 0: cell data array 'c' holds 1 values where 5 cells x 3 components need 15");
  // Not base64 from its fourth character on: VTK's read fails there, and so does the count.
  EXPECT_FALSE(check_vtk_xml_arrays(vtu(1, 1, "CAA~AAAAAAAAAPg/", "Float64", "binary")).ok());
  const std::string appended = vtu(1, 1, "7") + "<AppendedData encoding=\"raw\">_<Piece NumberOfCells=\"9\">"
                               "<CellData><DataArray format=\"ascii\" type=\"Float32\"></DataArray>";
  EXPECT_TRUE(check_vtk_xml_arrays(appended).ok());
}

TEST(VtkXmlArrays, RefusesWordsVtkActsOnWithoutChecking) {
  const std::string good = vtu(1, 1, "CAAAAAAAAAAAAPg/", "Float64", "binary");
  EXPECT_TRUE(check_vtk_xml_arrays(good).ok());
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    return check_vtk_xml_arrays(t);
  };
  EXPECT_EQ(with("type=\"Float64\"", "type=\"Float28\"").message,
            "array 'c': type 'Float28' is not a VTK XML type (Int8 to UInt64, Float32, Float64, String, Bit)");
  EXPECT_EQ(with("format=\"binary\"", "format=\"binery\"").message,
            "array 'c': format 'binery' is not ascii, binary or appended");
  EXPECT_EQ(with("NumberOfComponents=\"1\"", "NumberOfComponents=\"0\"").message,
            "array 'c': NumberOfComponents '0' is not a positive integer");
  EXPECT_FALSE(with("NumberOfComponents=\"1\"", "NumberOfComponents=\"2x\"").ok());
  EXPECT_FALSE(with("type=\"Float64\" ", "").ok());  // no type at all
  const std::string root = "<VTKFile type=\"UnstructuredGrid\" header_type=\"UInt64\" byte_order=\"BigEndian\" "
                           "compressor=\"vtkLZ4DataCompressor\">";
  EXPECT_TRUE(check_vtk_xml_arrays(root).ok());
  EXPECT_NE(check_vtk_xml_arrays("<VTKFile header_type=\"UInt16\">").message.find("header_type 'UInt16'"),
            std::string::npos);
  EXPECT_NE(check_vtk_xml_arrays("<VTKFile byte_order=\"Middle\">").message.find("byte_order"), std::string::npos);
  EXPECT_NE(check_vtk_xml_arrays("<VTKFile compressor=\"vtkFoo\">").message.find("compressor 'vtkFoo'"),
            std::string::npos);
  // Tags that only begin like an array tag are not arrays.
  EXPECT_TRUE(check_vtk_xml_arrays("<ArrayOfThings type=\"x\"/>").ok());
}

// VTK makes an array of every child of <FieldData>, <PointData>, <CellData> and <Points>,
// whatever the child's name, and dereferences field data's without a check (SIGSEGV in
// ReadXMLInformation, found by the fuzzer from a mutated "<DataArray type=": "<DataArrayp tye=",
// "<Art rayype="). A child of any name needs a known type; the children of an array
// (<InformationKey>) are not arrays.
TEST(VtkXmlArrays, EveryChildOfADataSectionHasAKnownType) {
  auto field = [](const std::string& child) {
    return "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><FieldData>" + child +
           "<DataArray type=\"Float64\" Name=\"h\" NumberOfTuples=\"1\" format=\"ascii\">0.5 "
           "<InformationKey name=\"K\" location=\"vtkDataArray\"><Value index=\"0\">1</Value></InformationKey>"
           "</DataArray></FieldData></UnstructuredGrid></VTKFile>";
  };
  EXPECT_TRUE(check_vtk_xml_arrays(field("")).ok());
  EXPECT_EQ(check_vtk_xml_arrays(field("<DataArrayp tye=\"Float64\" Name=\"r\" NumberOfTuples=\"1\"/>")).message,
            "FieldData element 'DataArrayp': type '' is not a VTK XML type (Int8 to UInt64, Float32, Float64, String, Bit)");
  EXPECT_EQ(check_vtk_xml_arrays(field("<Art type=\"Strung\" Name=\"m\"/>")).message,
            "FieldData element 'Art': type 'Strung' is not a VTK XML type (Int8 to UInt64, Float32, Float64, String, Bit)");
  // Another name with a known type is an array to VTK, as it is here.
  EXPECT_TRUE(check_vtk_xml_arrays(field("<Art type=\"Float64\" Name=\"m\" NumberOfTuples=\"1\" format=\"ascii\">1</Art>")).ok());
  std::string point = vtu(1, 1, "1");
  point.replace(point.find("<DataArray type=\"Int32\""), 24, "<Foo type=\"Int33\"");
  EXPECT_NE(check_vtk_xml_arrays(point).message.find("PointData element 'Foo': type 'Int33'"), std::string::npos)
      << check_vtk_xml_arrays(point).message;
}

// Where the appended data begin, as VTK's reader finds them: past the tag's '>' and white space,
// a '_' is skipped, and any other byte is the data's first. A '_' further on is data (the
// fuzzer's case: 2 KB file whose header, read from the right byte, says 543M blocks).
TEST(VtkXmlArrays, AppendedDataBeginWhereVtkBeginsThem) {
  const std::string tag = "<VTKFile><AppendedData encoding=\"raw\">";
  EXPECT_EQ(vtk_xml_encoding(tag + "\n   _abc").appended, "abc");
  EXPECT_EQ(vtk_xml_encoding(tag + "_").appended, "");
  const std::string data("\x01\x00` _abc", 8);
  EXPECT_EQ(vtk_xml_encoding(tag + "\n " + data).appended, data);
  EXPECT_EQ(vtk_xml_encoding(tag + " \t\r\n").appended, "");
  EXPECT_FALSE(vtk_xml_encoding(tag + "_AAAA").appended_base64);
  EXPECT_TRUE(vtk_xml_encoding("<AppendedData encoding=\"base64\">_AAAA").appended_base64);
}

// A piece nested inside another's <Cells> (the fuzzer's SIGSEGV in vtkXMLDataReader::ReadPieceData):
// the outer piece runs to its own </Piece>, and every <CellData> in it is checked, the one
// after the nested piece (the one VTK reads) too.
TEST(VtkXmlArrays, APieceEndsAtItsOwnCloseAndEverySectionInItIsChecked) {
  const std::string inner = vtu(1, 1, "1");
  const std::string nested = inner.substr(inner.find("<UnstructuredGrid>"), inner.find("</VTKFile>") - inner.find("<UnstructuredGrid>"));
  const std::string outer = "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"4\" NumberOfCells=\"1\">"
                            "<Cells>" + nested + "</Cells><CellData><DataArray type=\"Float64\" Name=\"late\" "
                            "format=\"ascii\">0\"0</DataArray></CellData></Piece></UnstructuredGrid></VTKFile>";
  EXPECT_EQ(check_vtk_xml_arrays(outer).message,
            "piece 0: cell data array 'late': value 0 ('0\"0') is not a number of type Float64");
  // Two sibling pieces still end each at its own close: the second's short array is its own.
  const std::string a = vtu(1, 1, "1"), b = vtu(2, 1, "1");
  const auto piece = [](const std::string& f) {
    return f.substr(f.find("<Piece"), f.find("</Piece>") + 8 - f.find("<Piece"));
  };
  const std::string two = "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid>" + piece(a) + piece(b) +
                          "</UnstructuredGrid></VTKFile>";
  EXPECT_EQ(check_vtk_xml_arrays(two).message,
            "piece 1: cell data array 'c' holds 1 values where 2 cells x 1 components need 2");
  EXPECT_TRUE(check_vtk_xml_arrays("<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid>" + piece(a) + piece(a) +
                                   "</UnstructuredGrid></VTKFile>").ok());
}

// VTK makes one array per name and reads a section's arrays by position: two arrays of one name
// in a section (the fuzzer's SIGSEGV in ReadArrayForCells) are refused; one name in point data
// and in cell data is two arrays, as VTK writes them.
TEST(VtkXmlArrays, ASectionHasOneArrayPerName) {
  std::string twice = vtu(1, 1, "1");
  const std::string c = "<DataArray type=\"Float64\" Name=\"c\" NumberOfComponents=\"1\" format=\"ascii\">1</DataArray>";
  twice.insert(twice.find("</CellData>"), c);
  EXPECT_EQ(check_vtk_xml_arrays(twice).message, "piece 0: cell data has two arrays named 'c'");
  std::string both = vtu(1, 1, "1");
  both.insert(both.find("</PointData>"), "<DataArray type=\"Float64\" Name=\"c\" format=\"ascii\">1 2 3 4</DataArray>");
  EXPECT_TRUE(check_vtk_xml_arrays(both).ok()) << check_vtk_xml_arrays(both).message;
}

TEST(VtkXmlArrays, AttributesAsXmlWritesThemAndStringArraysHoldExactlyTheirStrings) {
  // Space around '=' and single quotes are XML too: VTK reads them, so the counts must be read.
  EXPECT_EQ(check_vtk_xml_arrays(
                "<Piece NumberOfPoints = '4' NumberOfCells ='2'><CellData><DataArray type='Float32' Name='c' "
                "format='ascii'>1</DataArray></CellData></Piece>")
                .message,
            "piece 0: cell data array 'c' holds 1 values where 2 cells x 1 components need 2");
  // "ab", "c" as ASCII bytes, each ended by 0; VTK writes every string it finds, even past the end.
  const std::string two = "97 98 0 99 0";
  auto field = [](const std::string& tuples, const std::string& values) {
    return "<FieldData><Array type=\"String\" Name=\"s\" NumberOfTuples=\"" + tuples +
           "\" format=\"ascii\">" + values + "</Array></FieldData>";
  };
  EXPECT_TRUE(check_vtk_xml_arrays(field("2", two)).ok());
  EXPECT_EQ(check_vtk_xml_arrays(field("1", two)).message, "field data array 's' holds 2 strings where 1 are stated");
  EXPECT_EQ(check_vtk_xml_arrays(field("3", two)).message, "field data array 's' holds 2 strings where 3 are stated");
  // Binary: header (UInt32 LE) then "atlas\0". A header stating more bytes than follow made VTK
  // read past them (SIGSEGV in ReadArrayValues, found by the fuzzer): refused.
  auto binary = [](const std::string& base64) {
    return "<FieldData><Array type=\"String\" Name=\"t\" NumberOfTuples=\"1\" format=\"binary\">" + base64 +
           "</Array></FieldData>";
  };
  EXPECT_TRUE(check_vtk_xml_arrays(binary("BgAAAGF0bGFzAA==")).ok());  // 6 bytes stated, 6 there
  EXPECT_EQ(check_vtk_xml_arrays(binary("BoAAAGF0bGFzAA==")).message,   // 32774 stated
            "field data array 't': its header states 32774 bytes of strings, the data hold 6");
}

TEST(VtkXmlArrays, PolyDataCellsAreEveryKindOfCellAndPointDataIsChecked) {
  const std::string vtp =
      "<VTKFile type=\"PolyData\"><PolyData><Piece NumberOfPoints=\"3\" NumberOfVerts=\"1\" NumberOfPolys=\"2\">"
      "<CellData><DataArray type=\"Float32\" Name=\"a\" format=\"ascii\">1 2</DataArray></CellData></Piece>";
  const Status s = check_vtk_xml_arrays(vtp);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message.find("where 3 cells x 1 components need 3"), std::string::npos) << s.message;
  const std::string points =
      "<Piece NumberOfPoints=\"3\" NumberOfCells=\"0\"><PointData><DataArray type=\"UInt8\" Name=\"q\" "
      "NumberOfComponents=\"2\" format=\"ascii\">1 2 3 4 5</DataArray></PointData></Piece>";
  EXPECT_NE(check_vtk_xml_arrays(points).message.find("point data array 'q' holds 5 values where 3 points"),
            std::string::npos);
}

TEST(VtkXmlArrays, ImagePiecesCountPointsAndCellsFromTheirExtent) {
  // Extent 0..3 x 0..0 x 0..2: 4*1*3 = 12 points, 3*1*2 = 6 cells (a flat axis keeps one layer).
  uint64_t points = 0, cells = 0;
  vtk_xml_extent_counts("0 3 0 0 0 2", points, cells);
  EXPECT_EQ(points, 12u);
  EXPECT_EQ(cells, 6u);
  vtk_xml_extent_counts("-2 1 5 6 0 0", points, cells);
  EXPECT_EQ(points, 4u * 2u * 1u);
  EXPECT_EQ(cells, 3u * 1u * 1u);
  vtk_xml_extent_counts("0 1 0 x 0 1", points, cells);
  EXPECT_EQ(points, 0u);  // malformed: left to VTK
  vtk_xml_extent_counts("0 9000000000000 0 1 0 1", points, cells);
  EXPECT_EQ(points, UINT64_MAX);  // beyond any file
  const std::string vti = "<Piece Extent=\"0 3 0 0 0 2\"><CellData><DataArray type=\"Float32\" Name=\"c\" "
                          "format=\"ascii\">1 2 3 4 5</DataArray></CellData></Piece>";
  EXPECT_NE(check_vtk_xml_arrays(vti).message.find("holds 5 values where 6 cells"), std::string::npos);
}

TEST(VtkXmlCounts, RefusesAnExtentTheFileCannotHold) {
  const std::string vti = "<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 100000 0 100000 0 100000\">";
  const Status s = check_vtk_xml_counts(vti);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message.find("WholeExtent \"0 100000 0 100000 0 100000\" spans 1000030000300001 points"),
            std::string::npos)
      << s.message;
  EXPECT_TRUE(check_vtk_xml_counts("<ImageData WholeExtent=\"0 1 0 1 0 1\"><Piece Extent=\"0 1 0 1 0 1\">").ok());
}

// XML allows space around '=' and single quotes: the counts are read as VTK's parser reads them,
// and the bytes after <AppendedData> (raw data, no markup) are not read as tags.
TEST(VtkXmlCounts, ReadsCountsWrittenWithSpacesOrSingleQuotes) {
  for (const std::string piece : {"<Piece NumberOfPoints = '4000000000' NumberOfPolys='1'>",
                                  "<Piece NumberOfPolys=\"1\" NumberOfPoints\n=\t\"4000000000\">"}) {
    const Status s = check_vtk_xml_counts("<VTKFile type=\"PolyData\"><PolyData>" + piece);
    ASSERT_FALSE(s.ok()) << piece;
    EXPECT_NE(s.message.find("NumberOfPoints 4000000000 is more than"), std::string::npos) << s.message;
  }
  const std::string extent = "<ImageData WholeExtent = '0 100000 0 100000 0 100000'>";
  EXPECT_NE(check_vtk_xml_counts(extent).message.find("WholeExtent \"0 100000"), std::string::npos);
  EXPECT_TRUE(check_vtk_xml_counts("<Piece NumberOfPoints=\"4\"><AppendedData encoding=\"raw\">_"
                                   "<x NumberOfPoints=\"4000000000\">")
                  .ok());
}

}  // namespace
}  // namespace shellmaps
