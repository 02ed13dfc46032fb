// shellmap check: a hand-written .vtu of a valid shell is valid, the same shell with an
// offset vertex pushed below the base is not (exit 0 both times, counts in the JSON),
// and bad input exits 2.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "core/mesh/procedural_meshes.h"
#include "hand_shell.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace {

using shellmaps::test::quoted;
using shellmaps::test::run_command;
namespace fs = std::filesystem;

// ASCII .vtu of a shell (points, VTK_TETRA cells, zero TextureCorners, BaseVertices/BaseFaces).
void write_shell_vtu(const fs::path& path, const shellmaps::Shell& s, bool field_data = true) {
  std::ostringstream pts, conn, off, types, tc;
  pts.precision(17);
  for (int i = 0; i < s.num_points(); ++i) pts << s.X(i, 0) << ' ' << s.X(i, 1) << ' ' << s.X(i, 2) << ' ';
  for (int t = 0; t < s.num_tets(); ++t) {
    for (int c = 0; c < 4; ++c) conn << s.T(t, c) << ' ';
    off << 4 * (t + 1) << ' ';
    types << 10 << ' ';
    for (int c = 0; c < 12; ++c) tc << "0 ";
  }
  std::ofstream o(path);
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << "<UnstructuredGrid>";
  if (field_data)
    o << "<FieldData><DataArray type=\"Int32\" Name=\"BaseVertices\" NumberOfTuples=\"1\" format=\"ascii\">"
      << s.base_vertices << "</DataArray><DataArray type=\"Int32\" Name=\"BaseFaces\" NumberOfTuples=\"1\" "
      << "format=\"ascii\">" << s.base_faces << "</DataArray></FieldData>\n";
  o << "<Piece NumberOfPoints=\"" << s.num_points() << "\" NumberOfCells=\"" << s.num_tets() << "\">\n"
    << "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">" << pts.str()
    << "</DataArray></Points>\n<Cells>"
    << "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">" << conn.str() << "</DataArray>"
    << "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">" << off.str() << "</DataArray>"
    << "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">" << types.str() << "</DataArray></Cells>\n"
    << "<CellData><DataArray type=\"Float64\" Name=\"TextureCorners\" NumberOfComponents=\"12\" format=\"ascii\">"
    << tc.str() << "</DataArray></CellData>\n"
    << "</Piece></UnstructuredGrid></VTKFile>\n";
}

shellmaps::Shell sphere_shell(bool dent) {
  const shellmaps::TriMesh m = shellmaps::make_icosphere(1);
  shellmaps::MatrixX3d top = m.V * 1.25;
  if (dent) top.row(3) = m.V.row(3) * 0.5;
  return shellmaps::test::hand_shell(m, {top});
}

nlohmann::json check_json(const fs::path& vtu, const fs::path& dir) {
  const auto r = run_command(std::string(SHELLMAP_EXE) + " check --json -q " + quoted(vtu.string()), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (r.exit_code != 0) return {};
  return nlohmann::json::parse(r.out);
}

}  // namespace

TEST(check, ValidShellIsValid) {
  const fs::path dir = shellmaps::test::scratch_dir("check_valid");
  write_shell_vtu(dir / "s.vtu", sphere_shell(false));
  const auto j = check_json(dir / "s.vtu", dir);
  ASSERT_FALSE(j.is_null());
  for (const char* key : {"offset_self_intersections", "offset_base_intersections", "inverted_tets", "valid"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["valid"], true);
  EXPECT_EQ(j["inverted_tets"], 0);
  EXPECT_EQ(j["offset_self_intersections"], 0);
  EXPECT_EQ(j["offset_base_intersections"], 0);
}

TEST(check, DentedShellIsInvalidWithExitZero) {
  const fs::path dir = shellmaps::test::scratch_dir("check_dent");
  write_shell_vtu(dir / "s.vtu", sphere_shell(true), /*field_data=*/false);  // layout inferred
  const auto j = check_json(dir / "s.vtu", dir);
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["valid"], false);
  EXPECT_GT(j["inverted_tets"].get<long long>(), 0);
  EXPECT_GT(j["offset_base_intersections"].get<long long>(), 0);
  // Text output says so too.
  const auto r = run_command(std::string(SHELLMAP_EXE) + " check -q " + quoted((dir / "s.vtu").string()), dir);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("valid                      no"), std::string::npos) << r.out;
}

TEST(check, BadInputExitsTwo) {
  const fs::path dir = shellmaps::test::scratch_dir("check_bad");
  auto r = run_command(std::string(SHELLMAP_EXE) + " check " + quoted((dir / "missing.vtu").string()), dir);
  EXPECT_EQ(r.exit_code, 2);
  std::ofstream(dir / "junk.vtu") << "not a vtu file\n";
  r = run_command(std::string(SHELLMAP_EXE) + " check " + quoted((dir / "junk.vtu").string()), dir);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  r = run_command(std::string(SHELLMAP_EXE) + " check", dir);
  EXPECT_EQ(r.exit_code, 2);
}
