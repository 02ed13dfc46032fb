// shellmap generate and shellmap demo: the JSON summary against closed forms (tets = 3kF,
// vertices = (k+1)n, a planar patch offsets by exactly h with no inverted tet), exit code 2
// with the element named and nothing written on bad usage or bad meshes, --help.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include "support/run_command.h"
#include "support/shell_check.h"
#include "support/test_paths.h"

namespace {

using shellmaps::test::quoted;
using shellmaps::test::run_command;
namespace fs = std::filesystem;

const std::string kExe = SHELLMAP_EXE;

// A planar nx x ny grid of unit/nx squares in z = 0 (normal +z), as OBJ without UVs.
std::string write_patch(const fs::path& dir, int nx, int ny) {
  std::ostringstream os;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) os << "v " << double(i) / nx << " " << double(j) / ny << " 0\n";
  auto id = [&](int i, int j) { return j * (nx + 1) + i + 1; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      os << "f " << id(i, j) << " " << id(i + 1, j) << " " << id(i + 1, j + 1) << "\n";
      os << "f " << id(i, j) << " " << id(i + 1, j + 1) << " " << id(i, j + 1) << "\n";
    }
  const std::string path = (dir / "patch.obj").string();
  std::ofstream(path) << os.str();
  return path;
}

// Files in `dir` other than the listed inputs (to see that nothing was left behind).
int files_besides(const fs::path& dir, const std::vector<std::string>& inputs) {
  int count = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (std::find(inputs.begin(), inputs.end(), name) == inputs.end()) ++count;
  }
  return count;
}

class GenerateMethods : public ::testing::TestWithParam<std::string> {};

TEST_P(GenerateMethods, JsonMatchesClosedFormsOnAPlanarPatch) {
  const fs::path dir = shellmaps::test::scratch_dir("generate_json_" + GetParam());
  const int nx = 6, ny = 4, k = 2, n = (nx + 1) * (ny + 1), F = 2 * nx * ny;
  const std::string mesh = write_patch(dir, nx, ny), out = (dir / "shell.vtu").string();
  const auto r = run_command(kExe + " generate " + quoted(mesh) + " -o " + quoted(out) + " --method " + GetParam() +
                                 " --height 0.05 --layers 2 --json --offset-surface " + quoted((dir / "top.vtp").string()),
                             dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"method", "vertices", "tets", "layers", "height", "mean_offset", "inverted_tets", "time_s"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"assemble", "factor", "solve", "total"}) {
    ASSERT_TRUE(j["time_s"].contains(key)) << key;
    EXPECT_GE(j["time_s"][key].get<double>(), 0.0) << key;
  }
  EXPECT_EQ(j["method"], GetParam());
  EXPECT_EQ(j["tets"], 3 * k * F);
  EXPECT_EQ(j["vertices"], (k + 1) * n);
  EXPECT_EQ(j["layers"], k);
  EXPECT_NEAR(j["height"].get<double>(), 0.05, 1e-15);
  EXPECT_NEAR(j["mean_offset"].get<double>(), 0.05, 1e-12);
  EXPECT_EQ(j["inverted_tets"], 0);
  EXPECT_EQ(j["valid"], true);
  if (GetParam() != "barrier")  // the prevention loop says why it stopped: here it had nothing to do
    EXPECT_EQ(j.value("prevention_stop", ""), "valid at full height");
  if (GetParam() == "barrier") {  // the descent's figures
    ASSERT_TRUE(j.contains("energy_start") && j.contains("energy_end"));
    EXPECT_LE(j["energy_end"].get<double>(), j["energy_start"].get<double>());
    EXPECT_GE(j["iterations"].get<int>(), 1);
  }
  EXPECT_TRUE(fs::file_size(out) > 0);
  EXPECT_TRUE(fs::file_size(dir / "top.vtp") > 0);
  EXPECT_EQ(files_besides(dir, {"patch.obj", "shell.vtu", "top.vtp"}), 0);  // no temp file left
}

INSTANTIATE_TEST_SUITE_P(AllMethods, GenerateMethods,
                         ::testing::Values("poisson", "poisson-lsq", "normal", "distance-gradient", "barrier"),
                         [](const auto& info) {
                           std::string s = info.param;
                           std::replace(s.begin(), s.end(), '-', '_');
                           return s;
                         });

TEST(generate, HeightFractionIsOfTheDiagonal) {
  const fs::path dir = shellmaps::test::scratch_dir("generate_fraction");
  const std::string mesh = write_patch(dir, 3, 3);
  const auto r = run_command(kExe + " generate " + quoted(mesh) + " -o " + quoted((dir / "s.vtu").string()) +
                                 " --method normal --height-fraction 0.2 --json",
                             dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["height"].get<double>(), 0.2 * std::sqrt(2.0), 1e-12);  // unit square: diagonal sqrt 2
  EXPECT_NEAR(j["mean_offset"].get<double>(), 0.2 * std::sqrt(2.0), 1e-12);
}

TEST(generate, HeightArrayGivesEachVertexItsHeight) {
  // A legacy-VTK planar patch with a point array `thickness` h_i = 0.02 + 0.03 x_i: on a
  // plane every method moves vertex i by exactly h_i, so mean_offset is the mean of h_i.
  const fs::path dir = shellmaps::test::scratch_dir("generate_height_array");
  const int nx = 4, ny = 3, n = (nx + 1) * (ny + 1), F = 2 * nx * ny;
  std::ostringstream os;
  os << "# vtk DataFile Version 3.0\npatch\nASCII\nDATASET POLYDATA\nPOINTS " << n << " double\n";
  double mean_h = 0;
  std::vector<double> h;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      os << double(i) / nx << " " << double(j) / ny << " 0\n";
      h.push_back(0.02 + 0.03 * double(i) / nx);
      mean_h += h.back() / n;
    }
  os << "POLYGONS " << F << " " << 4 * F << "\n";
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      os << "3 " << id(i, j) << " " << id(i + 1, j) << " " << id(i + 1, j + 1) << "\n3 " << id(i, j) << " "
         << id(i + 1, j + 1) << " " << id(i, j + 1) << "\n";
  os << "POINT_DATA " << n << "\nSCALARS thickness double 1\nLOOKUP_TABLE default\n";
  for (double v : h) os << v << "\n";
  const std::string mesh = (dir / "patch.vtk").string();
  std::ofstream(mesh) << os.str();
  for (const char* method : {"normal", "distance-gradient", "poisson"}) {
    const auto r = run_command(kExe + " generate " + quoted(mesh) + " -o " + quoted((dir / "s.vtu").string()) +
                                   " --method " + method + " --height 1 --height-array thickness --json",
                               dir);
    ASSERT_EQ(r.exit_code, 0) << method << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_NEAR(j["mean_offset"].get<double>(), mean_h, 1e-12) << method;
    EXPECT_EQ(j["inverted_tets"], 0) << method;
  }
  // One rule: the array in mesh units, times --height when given (no flag: as it is).
  for (const auto& [flag, factor] : std::vector<std::pair<std::string, double>>{{"", 1.0}, {" --height 0.5", 0.5}}) {
    const auto r = run_command(kExe + " generate " + quoted(mesh) + " -o " + quoted((dir / "s.vtu").string()) +
                                   " --method normal --height-array thickness --json" + flag,
                               dir);
    ASSERT_EQ(r.exit_code, 0) << flag << ": " << r.err;
    EXPECT_NEAR(nlohmann::json::parse(r.out)["mean_offset"].get<double>(), factor * mean_h, 1e-12) << flag;
  }
  const auto bad = run_command(kExe + " generate " + quoted(mesh) + " -o " + quoted((dir / "t.vtu").string()) +
                                   " --height-array no_such_array",
                               dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("no_such_array"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "t.vtu"));
}

TEST(generate, BadUsageExitsTwo) {
  const fs::path dir = shellmaps::test::scratch_dir("generate_usage");
  const std::string mesh = write_patch(dir, 2, 2), out = quoted((dir / "s.vtu").string());
  const std::vector<std::string> bad = {
      "generate",                                                        // no mesh
      "generate " + quoted(mesh),                                        // no -o
      "generate " + quoted(mesh) + " -o " + out + " --height 1 --height-fraction 0.1",
      "generate " + quoted(mesh) + " -o " + out + " --layers 0",
      "generate " + quoted(mesh) + " -o " + out + " --height -1",
      "generate " + quoted(mesh) + " -o " + out + " --texture cylindrical",
      "generate " + quoted(mesh) + " -o " + out + " --no-such-option",
  };
  for (const auto& args : bad) {
    const auto r = run_command(kExe + " " + args, dir);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_FALSE(r.err.empty()) << args;
  }
  EXPECT_EQ(files_besides(dir, {"patch.obj"}), 0);
}

TEST(generate, UnknownMethodExitsTwoListingTheMethods) {
  const fs::path dir = shellmaps::test::scratch_dir("generate_method");
  const std::string mesh = write_patch(dir, 2, 2);
  const auto r = run_command(kExe + " generate " + quoted(mesh) + " -o " + quoted((dir / "s.vtu").string()) +
                                 " --method marching",
                             dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("marching"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("distance-gradient"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "s.vtu"));
}

TEST(generate, OffsetSurfaceGoesToGraphicsFormats) {
  // A planar patch offsets by exactly h: the .obj holds n vertices at z = h and the F triangles.
  const fs::path dir = shellmaps::test::scratch_dir("generate_offset_formats");
  const int nx = 4, ny = 3, n = (nx + 1) * (ny + 1), F = 2 * nx * ny;
  const std::string mesh = write_patch(dir, nx, ny);
  for (const std::string ext : {".obj", ".off", ".ply", ".stl", ".glb"}) {
    const fs::path top = dir / ("top" + ext);
    const auto r = run_command(kExe + " generate -q --method normal --height 0.05 " + quoted(mesh) + " -o " +
                                   quoted((dir / "s.vtu").string()) + " --offset-surface " + quoted(top.string()),
                               dir);
    ASSERT_EQ(r.exit_code, 0) << ext << ": " << r.err;
    EXPECT_GT(fs::file_size(top), 0u) << ext;
  }
  std::ifstream in(dir / "top.obj");
  std::string line;
  int vertices = 0, faces = 0;
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    std::string tag;
    double x, y, z;
    ss >> tag;
    if (tag == "v" && (ss >> x >> y >> z)) {
      ++vertices;
      EXPECT_NEAR(z, 0.05, 1e-12) << line;
    }
    faces += tag == "f";
  }
  EXPECT_EQ(vertices, n);
  EXPECT_EQ(faces, F);
}

TEST(generate, NonManifoldMeshExitsTwoNamingTheEdgeAndWritesNothing) {
  const fs::path dir = shellmaps::test::scratch_dir("generate_nonmanifold");
  // Two tetrahedra's surfaces sharing the edge (0, 1): four faces on it.
  const std::string mesh = (dir / "two_tets.off").string();
  std::ofstream(mesh) << "OFF\n6 8 0\n0 0 0\n1 0 0\n0.5 1 0\n0.5 0.3 1\n0.5 -1 0\n0.5 -0.3 -1\n"
                         "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 3\n3 0 1 4\n3 0 5 1\n3 1 5 4\n3 4 5 0\n";
  const auto r = run_command(kExe + " generate " + quoted(mesh) + " -o " + quoted((dir / "s.vtu").string()) +
                                 " --offset-surface " + quoted((dir / "top.vtp").string()),
                             dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("edge"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("two_tets.off"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;  // one line
  EXPECT_EQ(files_besides(dir, {"two_tets.off"}), 0);
}

TEST(generate, DegenerateFaceExitsTwoNamingTheFace) {
  const fs::path dir = shellmaps::test::scratch_dir("generate_degenerate");
  // A tetrahedron whose face 2 (1, 2, 4) is collinear... built as a square pyramid with a
  // zero-area sliver: vertex 4 on the segment (1, 2).
  const std::string mesh = (dir / "sliver.off").string();
  std::ofstream(mesh) << "OFF\n5 6 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0.5 0.5 0\n"
                         "3 0 4 1\n3 0 2 4\n3 1 4 2\n3 0 1 3\n3 1 2 3\n3 2 0 3\n";
  const auto r = run_command(kExe + " generate " + quoted(mesh) + " -o " + quoted((dir / "s.vtu").string()), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("face 2"), std::string::npos) << r.err;  // (1, 4, 2): 4 lies on edge 1-2
  EXPECT_FALSE(fs::exists(dir / "s.vtu"));
}

TEST(generate, MissingMeshExitsTwo) {
  const fs::path dir = shellmaps::test::scratch_dir("generate_missing");
  const auto r = run_command(kExe + " generate " + quoted((dir / "none.obj").string()) + " -o " +
                                 quoted((dir / "s.vtu").string()),
                             dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("none.obj"), std::string::npos) << r.err;
}

TEST(generate, HelpExitsZero) {
  const fs::path dir = shellmaps::test::scratch_dir("generate_help");
  const auto r = run_command(kExe + " generate --help", dir);
  EXPECT_EQ(r.exit_code, 0);
  for (const char* opt : {"--method", "--height", "--height-fraction", "--layers", "--height-array", "--texture",
                          "--offset-surface", "--json"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
}

TEST(generate, TheDefaultMethodIsBarrierAndItsShellPassesCheck) {
  // Issue 9: the barrier method is the default; `shellmap check` recomputes its validity.
  const fs::path dir = shellmaps::test::scratch_dir("generate_default_method");
  const std::string mesh = (dir / "blob.off").string(), out = (dir / "blob.vtu").string();
  ASSERT_EQ(run_command(kExe + " make-mesh blob -o " + quoted(mesh), dir).exit_code, 0);
  const auto r = run_command(kExe + " generate " + quoted(mesh) + " -o " + quoted(out) + " --json -q", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["method"], "barrier");
  ASSERT_TRUE(j.contains("energy_start") && j.contains("energy_end"));
  shellmaps::test::expect_check_finds_nothing(kExe, out, dir);
}

TEST(demo, WritesTheBaseMeshAndEveryMethodsShell) {
  const fs::path dir = shellmaps::test::scratch_dir("demo");
  const auto r = run_command(kExe + " demo --quiet --out " + quoted((dir / "out").string()), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int vtu = 0, vtp = 0, obj = 0;
  for (const auto& e : fs::directory_iterator(dir / "out")) {
    const std::string ext = e.path().extension().string();
    EXPECT_GT(fs::file_size(e.path()), 0u) << e.path();
    vtu += ext == ".vtu";
    vtp += ext == ".vtp";
    obj += ext == ".obj";
    EXPECT_NE(r.out.find(e.path().filename().string()), std::string::npos) << "not reported: " << e.path();
  }
  EXPECT_EQ(vtu, 5);  // barrier, poisson, poisson-lsq, normal, distance-gradient
  EXPECT_EQ(vtp, 5);
  EXPECT_EQ(obj, 1);
  // The table describes the files: each row's L2n and inverted tets are what `stretch`
  // measures on the written shell, its intersections what `check` finds there.
  EXPECT_NE(r.out.find("settings: h = 10% of the bounding-box diagonal"), std::string::npos) << r.out;
  for (const char* m : {"barrier", "poisson", "poisson-lsq", "normal", "distance-gradient"}) {
    SCOPED_TRACE(m);
    const std::string shell = quoted((dir / "out" / (std::string("bumpy-sphere_") + m + ".vtu")).string());
    const auto s = run_command(kExe + " stretch --json " + shell, dir);
    const auto c = run_command(kExe + " check --json " + shell, dir);
    ASSERT_EQ(s.exit_code, 0) << s.err;
    ASSERT_EQ(c.exit_code, 0) << c.err;
    const auto js = nlohmann::json::parse(s.out), jc = nlohmann::json::parse(c.out);
    const size_t at = r.out.find("\n" + std::string(m) + " ", r.out.find("settings:"));
    ASSERT_NE(at, std::string::npos) << r.out;
    std::istringstream row(r.out.substr(at + 1, r.out.find('\n', at + 1) - at - 1));
    std::string name;
    double l2n, l2raw, linf;
    long long inverted, intersections;
    row >> name >> l2n >> l2raw >> linf >> inverted >> intersections;
    EXPECT_NEAR(l2n, js["L2"].get<double>(), 1e-4);
    EXPECT_EQ(inverted, js["inverted"].get<long long>());
    EXPECT_EQ(intersections, jc["offset_self_intersections"].get<long long>() +
                                 jc["offset_base_intersections"].get<long long>());
  }
  const auto h = run_command(kExe + " demo --help", dir);
  EXPECT_EQ(h.exit_code, 0);
}

}  // namespace

namespace {

TEST(generate, FoldedVerticesAreRedirectedAndTheShellIsValid) {
  // The decimated bunny has vertices where the Poisson displacement points away from an
  // incident face (folds): no height makes those corners' tets positive. Prevention moves
  // them along a valid extrusion direction; `shellmap check` confirms the result independently.
  const std::string mesh = shellmaps::test::shared_mesh("bunny_closed_10k_decimated.obj");
  if (mesh.empty()) GTEST_SKIP() << "shared meshes not present";
  const fs::path dir = shellmaps::test::scratch_dir("generate_folds");
  const std::string out = (dir / "bunny.vtu").string();
  const auto r =
      run_command(kExe + " generate " + quoted(mesh) + " -o " + quoted(out) + " --method poisson --json -q", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["redirected_vertices"].get<int>(), 0);
  EXPECT_EQ(j["valid"], true);
  shellmaps::test::expect_check_finds_nothing(kExe, out, dir);
}

}  // namespace
