// shellmap optimize: a perturbed planar shell written as an ASCII .vtu gets back close to L2n = 1,
// the JSON keys, the written shell re-measured by `shellmap stretch`, the same seed giving the same
// figures, and exit 2 with nothing written on bad input.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "core/mesh/procedural_meshes.h"
#include "core/generation/shell_generation.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace {

using shellmaps::test::quoted;
using shellmaps::test::run_command;
namespace fs = std::filesystem;

// The normal-offset shell of an 6 x 6 planar patch in its UV texture space; perturb > 0 moves
// the interior top-layer texture vertices by up to that many grid cells.
shellmaps::Shell planar_shell(shellmaps::TextureSpaceKind kind, double perturb) {
  const int nx = 6;
  shellmaps::ShellOptions o;
  o.method = shellmaps::OffsetMethod::Normal;
  o.height = 0.1;
  o.height_is_fraction = false;
  o.texture = kind;
  shellmaps::ShellResult r = shellmaps::generate_shell(shellmaps::make_planar_patch(nx, nx), o);
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  shellmaps::Shell s = r.shell;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-perturb / nx, perturb / nx);
  std::vector<double> d(2 * s.num_points());
  for (double& x : d) x = U(rng);
  const int n = s.base_vertices;
  for (int t = 0; t < s.num_tets(); ++t)
    for (int q = 0; q < 4; ++q) {
      const int g = s.T(t, q);
      const double x = s.X(g, 0), y = s.X(g, 1);
      if (g < n || x < 1e-9 || y < 1e-9 || x > 1 - 1e-9 || y > 1 - 1e-9) continue;
      s.texture_corners(t, 3 * q) += d[2 * g];
      s.texture_corners(t, 3 * q + 1) += d[2 * g + 1];
    }
  return s;
}

void write_vtu(const shellmaps::Shell& s, const fs::path& path) {
  std::ofstream o(path);
  o.precision(17);
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << "<UnstructuredGrid>\n<FieldData>";
  const std::pair<const char*, double> fields[] = {
      {"BaseVertices", s.base_vertices}, {"BaseFaces", s.base_faces}, {"Layers", s.layers}, {"Height", s.height}};
  for (const auto& f : fields)
    o << "<DataArray type=\"Float64\" Name=\"" << f.first << "\" NumberOfTuples=\"1\" format=\"ascii\">" << f.second
      << "</DataArray>";
  o << "</FieldData>\n<Piece NumberOfPoints=\"" << s.num_points() << "\" NumberOfCells=\"" << s.num_tets() << "\">\n"
    << "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">";
  for (int i = 0; i < s.num_points(); ++i) o << s.X(i, 0) << ' ' << s.X(i, 1) << ' ' << s.X(i, 2) << ' ';
  o << "</DataArray></Points>\n<Cells><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">";
  for (int t = 0; t < s.num_tets(); ++t)
    for (int q = 0; q < 4; ++q) o << s.T(t, q) << ' ';
  o << "</DataArray><DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">";
  for (int t = 0; t < s.num_tets(); ++t) o << 4 * (t + 1) << ' ';
  o << "</DataArray><DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">";
  for (int t = 0; t < s.num_tets(); ++t) o << "10 ";
  o << "</DataArray></Cells>\n<CellData><DataArray type=\"Float64\" Name=\"TextureCorners\" NumberOfComponents=\"12\" "
       "format=\"ascii\">";
  for (int t = 0; t < s.num_tets(); ++t)
    for (int j = 0; j < 12; ++j) o << s.texture_corners(t, j) << ' ';
  o << "</DataArray><DataArray type=\"Int32\" Name=\"PrismId\" format=\"ascii\">";
  for (int t = 0; t < s.num_tets(); ++t) o << s.prism_id[t] << ' ';
  o << "</DataArray></CellData>\n</Piece></UnstructuredGrid></VTKFile>\n";
}

nlohmann::json run_json(const std::string& args, const fs::path& dir) {
  const auto r = run_command(std::string(SHELLMAP_EXE) + " " + args, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json();
}

TEST(CliOptimize, LowersTheStretchOfAPerturbedPlanarShell) {
  const fs::path dir = shellmaps::test::scratch_dir("cli_optimize_lowers");
  const fs::path in = dir / "perturbed.vtu", out = dir / "optimized.vtu", out2 = dir / "again.vtu";
  write_vtu(planar_shell(shellmaps::TextureSpaceKind::UV, 0.3), in);
  const nlohmann::json j = run_json("optimize " + quoted(in.string()) + " -o " + quoted(out.string()) +
                                        " --iterations 8 --seed 3 --json",
                                    dir);
  ASSERT_FALSE(j.is_null());
  for (const char* key : {"L2_before", "L2_after", "Linf_before", "Linf_after", "iterations", "moved_vertices", "time_s"})
    EXPECT_TRUE(j.contains(key)) << key;
  const double before = j["L2_before"], after = j["L2_after"];
  EXPECT_GT(before, 1.02);
  EXPECT_LT(after - 1.0, 0.2 * (before - 1.0)) << before << " -> " << after;
  EXPECT_GE(after, 1.0 - 1e-12);  // the lower bound of spec §6
  EXPECT_EQ(j["iterations"], 8);
  EXPECT_GT(j["moved_vertices"].get<int>(), 0);
  EXPECT_LE(j["moved_vertices"].get<int>(), 25);  // the 5 x 5 interior top-layer vertices
  EXPECT_EQ(j["inverted_after"], 0);
  // The written shell, measured independently.
  const nlohmann::json s_in = run_json("stretch --json -q " + quoted(in.string()), dir);
  const nlohmann::json s_out = run_json("stretch --json -q " + quoted(out.string()), dir);
  EXPECT_NEAR(s_in["L2"].get<double>(), before, 1e-9);
  EXPECT_NEAR(s_out["L2"].get<double>(), after, 1e-9);
  EXPECT_EQ(s_out["inverted"], 0);
  // Same seed, same result.
  const nlohmann::json j2 = run_json("optimize " + quoted(in.string()) + " -o " + quoted(out2.string()) +
                                         " --iterations 8 --seed 3 --json",
                                     dir);
  EXPECT_EQ(j2["L2_after"], j["L2_after"]);
  EXPECT_EQ(j2["moved_vertices"], j["moved_vertices"]);
}

TEST(CliOptimize, BadInputExitsWithTwoAndWritesNothing) {
  const fs::path dir = shellmaps::test::scratch_dir("cli_optimize_bad");
  const fs::path intrinsic = dir / "intrinsic.vtu", out = dir / "never.vtu";
  shellmaps::Shell s = planar_shell(shellmaps::TextureSpaceKind::Intrinsic, 0.0);
  for (int t = 0; t < s.num_tets(); ++t) s.texture_corners(t, 2) += 0.01 * (t % 3);  // not layered
  write_vtu(s, intrinsic);
  const std::string exe = SHELLMAP_EXE;
  auto r = run_command(exe + " optimize " + quoted(intrinsic.string()) + " -o " + quoted(out.string()), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("layered"), std::string::npos) << r.err;
  r = run_command(exe + " optimize " + quoted((dir / "missing.vtu").string()) + " -o " + quoted(out.string()), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no such file"), std::string::npos) << r.err;
  r = run_command(exe + " optimize " + quoted(intrinsic.string()), dir);
  EXPECT_EQ(r.exit_code, 2);
  r = run_command(exe + " optimize " + quoted(intrinsic.string()) + " -o " + quoted(out.string()) + " --iterations -1",
                  dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
