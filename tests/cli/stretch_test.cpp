// shellmap stretch: closed forms on hand-written .vtu shells (uniform scale, a diagonal
// map, a reflection), the JSON keys, the histogram CSV and -o output, and exit 2 on bad input.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include "support/run_command.h"
#include "support/test_paths.h"

namespace {

using shellmaps::test::quoted;
using shellmaps::test::run_command;
namespace fs = std::filesystem;

// An ASCII .vtu of `t` tets: texture corners the unit corner tet shifted by 2i along x,
// shell corners diag(d) applied to them. cell_type 10 = VTK_TETRA.
void write_vtu(const fs::path& path, int t, const double d[3], bool with_tc = true, int cell_type = 10) {
  std::ostringstream pts, tc, conn, off, types;
  const double P[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int i = 0; i < t; ++i) {
    for (int k = 0; k < 4; ++k) {
      const double p[3] = {P[k][0] + 2.0 * i, P[k][1], P[k][2]};
      pts << d[0] * p[0] << ' ' << d[1] * p[1] << ' ' << d[2] * p[2] << ' ';
      tc << p[0] << ' ' << p[1] << ' ' << p[2] << ' ';
      conn << 4 * i + k << ' ';
    }
    off << 4 * (i + 1) << ' ';
    types << cell_type << ' ';
  }
  std::ofstream o(path);
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << "<UnstructuredGrid><Piece NumberOfPoints=\"" << 4 * t << "\" NumberOfCells=\"" << t << "\">\n"
    << "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">" << pts.str()
    << "</DataArray></Points>\n<Cells>"
    << "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">" << conn.str() << "</DataArray>"
    << "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">" << off.str() << "</DataArray>"
    << "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">" << types.str() << "</DataArray></Cells>\n";
  if (with_tc)
    o << "<CellData><DataArray type=\"Float64\" Name=\"TextureCorners\" NumberOfComponents=\"12\" format=\"ascii\">"
      << tc.str() << "</DataArray></CellData>\n";
  o << "</Piece></UnstructuredGrid></VTKFile>\n";
}

nlohmann::json stretch_json(const fs::path& vtu, const fs::path& dir, const std::string& extra = "") {
  const auto r = run_command(std::string(SHELLMAP_EXE) + " stretch --json -q " + quoted(vtu.string()) + extra, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (r.exit_code != 0) return {};
  return nlohmann::json::parse(r.out);
}

TEST(stretch, UniformScaleRawIsScaleNormalizedIsOne) {
  const fs::path dir = shellmaps::test::scratch_dir("stretch_scale");
  const double d[3] = {2.5, 2.5, 2.5};
  write_vtu(dir / "s.vtu", 3, d);
  const auto j = stretch_json(dir / "s.vtu", dir);
  for (const char* key : {"L2", "L2_raw", "Linf", "Linf_raw", "inverted", "tets", "histogram"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_NEAR(j["L2_raw"].get<double>(), 2.5, 1e-12);
  EXPECT_NEAR(j["L2"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(j["Linf"].get<double>(), 1.0, 1e-12);
  EXPECT_EQ(j["tets"], 3);
  EXPECT_EQ(j["inverted"], 0);
}

TEST(stretch, DiagonalMapHistogramAndOutput) {
  const fs::path dir = shellmaps::test::scratch_dir("stretch_diag");
  const double d[3] = {2.0, 1.0, 1.0};  // L2 = sqrt(2), normalized by 2^(-1/3): 1.1225
  write_vtu(dir / "s.vtu", 4, d);
  const auto j = stretch_json(dir / "s.vtu", dir,
                              " --histogram " + quoted((dir / "h.csv").string()) + " -o " + quoted((dir / "o.vtu").string()));
  const double l2n = std::sqrt(2.0) / std::cbrt(2.0);
  EXPECT_NEAR(j["L2"].get<double>(), l2n, 1e-12);
  EXPECT_NEAR(j["Linf_raw"].get<double>(), 2.0, 1e-12);
  // The histogram: all the shell volume (4 tets of 2/6) in the bin holding l2n.
  const auto& h = j["histogram"];
  const int bin = static_cast<int>(std::floor((l2n - 1.0) / 0.05));
  EXPECT_NEAR(h["volume"][bin].get<double>(), 4 * 2.0 / 6.0, 1e-12);
  EXPECT_NEAR(h["total_volume"].get<double>(), 4 * 2.0 / 6.0, 1e-12);
  ASSERT_TRUE(fs::exists(dir / "h.csv"));
  ASSERT_TRUE(fs::exists(dir / "o.vtu"));
  std::ifstream csv(dir / "h.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "lo,hi,volume,fraction");
  // The written grid holds the per-tet arrays: measuring it again gives the same figures.
  const auto j2 = stretch_json(dir / "o.vtu", dir);
  EXPECT_EQ(j2["L2"], j["L2"]);
}

TEST(stretch, ReflectionIsReportedInverted) {
  const fs::path dir = shellmaps::test::scratch_dir("stretch_refl");
  const double d[3] = {1.0, -1.0, 1.0};
  write_vtu(dir / "s.vtu", 2, d);
  EXPECT_EQ(stretch_json(dir / "s.vtu", dir)["inverted"], 2);
  const auto r = run_command(std::string(SHELLMAP_EXE) + " stretch -q " + quoted((dir / "s.vtu").string()), dir);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("inverted"), std::string::npos);
}

TEST(stretch, BadInputExitsTwoWithOneLine) {
  const fs::path dir = shellmaps::test::scratch_dir("stretch_bad");
  const double d[3] = {1.0, 1.0, 1.0};
  write_vtu(dir / "notc.vtu", 2, d, false);
  write_vtu(dir / "quad.vtu", 2, d, true, 9);  // VTK_QUAD cells
  std::ofstream(dir / "junk.vtu") << "not xml\n";
  for (const char* name : {"notc.vtu", "quad.vtu", "junk.vtu", "missing.vtu"}) {
    const auto r = run_command(std::string(SHELLMAP_EXE) + " stretch -q " + quoted((dir / name).string()) + " -o " +
                                   quoted((dir / "out.vtu").string()),
                               dir);
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.err;
    EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out.vtu")) << name;
  }
  const auto r = run_command(std::string(SHELLMAP_EXE) + " stretch", dir);
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
