// shellmap map: a flat tile tiled over the shell of a planar unit patch (UVs = x, y) gives the
// copies, points and outside counts of an independent recomputation; placing once maps every
// point; --inverse maps shell points back; bad input exits 2 and writes nothing.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/mesh/procedural_meshes.h"
#include "core/generation/shell_generation.h"
#include "readers/read_mesh.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace {

using shellmaps::test::quoted;
using shellmaps::test::run_command;
namespace fs = std::filesystem;

// ASCII .vtu of a shell of the contract: points, VTK_TETRA cells, TextureCorners, BaseVertices
// and BaseFaces.
void write_shell_vtu(const fs::path& path, const shellmaps::Shell& s) {
  std::ostringstream pts, conn, off, types, tc;
  pts.precision(17);
  tc.precision(17);
  for (int i = 0; i < s.num_points(); ++i) pts << s.X(i, 0) << ' ' << s.X(i, 1) << ' ' << s.X(i, 2) << ' ';
  for (int t = 0; t < s.num_tets(); ++t) {
    for (int c = 0; c < 4; ++c) conn << s.T(t, c) << ' ';
    off << 4 * (t + 1) << ' ';
    types << 10 << ' ';
    for (int c = 0; c < 12; ++c) tc << s.texture_corners(t, c) << ' ';
  }
  std::ofstream o(path);
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << "<UnstructuredGrid><FieldData>"
    << "<DataArray type=\"Float64\" Name=\"BaseVertices\" NumberOfTuples=\"1\" format=\"ascii\">" << s.base_vertices
    << "</DataArray><DataArray type=\"Float64\" Name=\"BaseFaces\" NumberOfTuples=\"1\" format=\"ascii\">"
    << s.base_faces << "</DataArray></FieldData><Piece NumberOfPoints=\"" << s.num_points() << "\" NumberOfCells=\"" << s.num_tets()
    << "\">\n<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">" << pts.str()
    << "</DataArray></Points>\n<Cells>"
    << "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">" << conn.str() << "</DataArray>"
    << "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">" << off.str() << "</DataArray>"
    << "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">" << types.str() << "</DataArray></Cells>\n"
    << "<CellData><DataArray type=\"Float64\" Name=\"TextureCorners\" NumberOfComponents=\"12\" format=\"ascii\">"
    << tc.str() << "</DataArray></CellData>\n"
    << "</Piece></UnstructuredGrid></VTKFile>\n";
}

// An OFF tile: the planar patch of nx x nx squares over [0,1]^2 lifted to height z.
shellmaps::TriMesh write_tile_off(const fs::path& path, int nx, double z) {
  shellmaps::TriMesh m = shellmaps::make_planar_patch(nx, nx);
  m.V.col(2).setConstant(z);
  std::ofstream o(path);
  o.precision(17);
  o << "OFF\n" << m.num_vertices() << ' ' << m.num_faces() << " 0\n";
  for (int i = 0; i < m.num_vertices(); ++i) o << m.V(i, 0) << ' ' << m.V(i, 1) << ' ' << m.V(i, 2) << '\n';
  for (int f = 0; f < m.num_faces(); ++f) o << "3 " << m.F(f, 0) << ' ' << m.F(f, 1) << ' ' << m.F(f, 2) << '\n';
  return m;
}

struct Fixture {
  fs::path dir, shell, tile;
  shellmaps::TriMesh tile_mesh;
};

Fixture make_fixture(const std::string& name) {
  Fixture f;
  f.dir = shellmaps::test::scratch_dir("map_" + name);
  shellmaps::ShellOptions o;
  o.method = shellmaps::OffsetMethod::Normal;
  o.height = 0.1;
  o.texture = shellmaps::TextureSpaceKind::UV;
  const shellmaps::ShellResult r = shellmaps::generate_shell(shellmaps::make_planar_patch(5, 5), o);
  EXPECT_TRUE(r.status.ok());
  f.shell = f.dir / "shell.vtu";
  write_shell_vtu(f.shell, r.shell);
  f.tile = f.dir / "tile.off";
  f.tile_mesh = write_tile_off(f.tile, 3, 0.5);
  return f;
}

nlohmann::json run_json(const std::string& args, const fs::path& dir) {
  const auto r = run_command(std::string(SHELLMAP_EXE) + " map --json -q " + args, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (r.exit_code != 0) return {};
  return nlohmann::json::parse(r.out);
}

TEST(MapCommand, TiledCountsMatchAnIndependentRecomputation) {
  const Fixture f = make_fixture("tiled");
  const fs::path out = f.dir / "out.vtp";
  const double S = 0.4;
  const auto j = run_json(quoted(f.shell.string()) + " " + quoted(f.tile.string()) + " -o " + quoted(out.string()) +
                              " --tile-size 0.4 --no-subdivide",
                          f.dir);
  ASSERT_FALSE(j.is_null());
  // Copies over the UV square [0,1]^2: i, j in 0..ceil(1/S)-1; point (i, j, x, y) at S (i + x, j + y),
  // outside the shell exactly when beyond the square.
  const int per_axis = static_cast<int>(std::ceil(1.0 / S));
  long long points = 0, outside = 0;
  for (int ci = 0; ci < per_axis; ++ci)
    for (int cj = 0; cj < per_axis; ++cj)
      for (int v = 0; v < f.tile_mesh.num_vertices(); ++v) {
        ++points;
        outside += S * (ci + f.tile_mesh.V(v, 0)) > 1 + 1e-9 || S * (cj + f.tile_mesh.V(v, 1)) > 1 + 1e-9;
      }
  EXPECT_EQ(j["tile_copies"].get<long long>(), per_axis * per_axis);
  EXPECT_EQ(j["points"].get<long long>(), points);
  EXPECT_EQ(j["outside"].get<long long>(), outside);
  EXPECT_EQ(j["mapped"].get<long long>(), points - outside);
  EXPECT_EQ(j["cells"].get<long long>(), per_axis * per_axis * f.tile_mesh.num_faces());
  EXPECT_GE(j["time_s"].get<double>(), 0.0);
  EXPECT_TRUE(fs::is_regular_file(out));
}

TEST(MapCommand, PlacedOnceEveryPointMapsAndInverseMapsBack) {
  const Fixture f = make_fixture("once");
  const fs::path out = f.dir / "out.vtp", back = f.dir / "back.vtp";
  const auto j = run_json(quoted(f.shell.string()) + " " + quoted(f.tile.string()) + " -o " + quoted(out.string()) +
                              " --edge-tolerance 0.1",
                          f.dir);
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["outside"].get<long long>(), 0);
  EXPECT_EQ(j["tile_copies"].get<long long>(), 1);
  // Subdivision to 0.1 of the 1/3 grid: more points than the tile, all mapped.
  EXPECT_GT(j["points"].get<long long>(), f.tile_mesh.num_vertices());
  EXPECT_EQ(j["mapped"].get<long long>(), j["points"].get<long long>());
  const auto b = run_json(quoted(f.shell.string()) + " " + quoted(out.string()) + " -o " + quoted(back.string()) +
                              " --inverse",
                          f.dir);
  ASSERT_FALSE(b.is_null());
  EXPECT_EQ(b["mode"], "inverse");
  EXPECT_EQ(b["points"], j["points"]);
  EXPECT_EQ(b["outside"].get<long long>(), 0);
  EXPECT_TRUE(fs::is_regular_file(back));
}

// A minimal OBJ reader for the tests: v, vt, and f a/t corners (1-based).
struct Obj {
  std::vector<std::array<double, 3>> v;
  std::vector<std::array<double, 2>> vt;
  std::vector<std::array<std::array<int, 2>, 3>> f;
};

Obj read_obj(const fs::path& path) {
  Obj o;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    std::string tag;
    ss >> tag;
    if (tag == "v") {
      std::array<double, 3> p{};
      ss >> p[0] >> p[1] >> p[2];
      o.v.push_back(p);
    } else if (tag == "vt") {
      std::array<double, 2> t{};
      ss >> t[0] >> t[1];
      o.vt.push_back(t);
    } else if (tag == "f") {
      std::array<std::array<int, 2>, 3> c{};
      for (auto& k : c) {
        std::string w;
        ss >> w;
        const size_t slash = w.find('/');
        k[0] = std::stoi(w.substr(0, slash)) - 1;
        k[1] = slash == std::string::npos ? -1 : std::stoi(w.substr(slash + 1)) - 1;
      }
      o.f.push_back(c);
    }
  }
  return o;
}

TEST(MapCommand, GraphicsFormatsCarryTheMappedTileWithItsOwnUVs) {
  // A tile with its own UVs (0.3 + 0.5 x, 0.7 y) placed once over the patch (UVs = x, y, so a
  // mapped point's (x, y) is its tile (x, y)): every OBJ corner's vt is recomputed from its position.
  const Fixture f = make_fixture("formats");
  const fs::path tile = f.dir / "uv_tile.obj";
  {
    std::ofstream o(tile);
    o.precision(17);
    for (int i = 0; i < f.tile_mesh.num_vertices(); ++i)
      o << "v " << f.tile_mesh.V(i, 0) << ' ' << f.tile_mesh.V(i, 1) << " 0.5\nvt " << 0.3 + 0.5 * f.tile_mesh.V(i, 0)
        << ' ' << 0.7 * f.tile_mesh.V(i, 1) << '\n';
    for (int t = 0; t < f.tile_mesh.num_faces(); ++t) {
      o << 'f';
      for (int c = 0; c < 3; ++c) o << ' ' << f.tile_mesh.F(t, c) + 1 << '/' << f.tile_mesh.F(t, c) + 1;
      o << '\n';
    }
  }
  const fs::path obj = f.dir / "mapped.obj";
  const auto j = run_json(quoted(f.shell.string()) + " " + quoted(tile.string()) + " -o " + quoted(obj.string()) +
                              " --edge-tolerance 0.1",
                          f.dir);
  ASSERT_FALSE(j.is_null());
  EXPECT_NEAR(j["covered_share"].get<double>(), 1.0, 1e-12);  // placed once over the whole square
  const Obj m = read_obj(obj);
  EXPECT_EQ(static_cast<long long>(m.v.size()), j["points"].get<long long>());
  EXPECT_EQ(static_cast<long long>(m.f.size()), j["cells"].get<long long>());
  ASSERT_FALSE(m.vt.empty());
  for (const auto& face : m.f)
    for (const auto& c : face) {
      ASSERT_GE(c[1], 0);
      const auto& p = m.v[static_cast<size_t>(c[0])];
      const auto& t = m.vt[static_cast<size_t>(c[1])];
      EXPECT_NEAR(t[0], 0.3 + 0.5 * p[0], 1e-9);
      EXPECT_NEAR(t[1], 0.7 * p[1], 1e-9);
    }
  for (const std::string ext : {".ply", ".stl", ".off", ".glb", ".vtk"}) {
    const fs::path out = f.dir / ("mapped" + ext);
    const auto r = run_command(std::string(SHELLMAP_EXE) + " map -q " + quoted(f.shell.string()) + " " +
                                   quoted(tile.string()) + " -o " + quoted(out.string()),
                               f.dir);
    EXPECT_EQ(r.exit_code, 0) << ext << ": " << r.err;
    EXPECT_GT(fs::file_size(out), 0u) << ext;
    // STL has no texture coordinates: said once, and only there.
    const size_t at = r.err.find("STL cannot hold texture coordinates");
    EXPECT_EQ(at != std::string::npos, ext == ".stl") << ext << ": " << r.err;
    if (at != std::string::npos) EXPECT_EQ(r.err.find("STL cannot", at + 1), std::string::npos);
  }
  // The PLY carries the tile's UVs too (vertex properties u v, read back per corner).
  shellmaps::TriMesh ply;
  ASSERT_TRUE(shellmaps::read_mesh((f.dir / "mapped.ply").string(), ply).ok());
  ASSERT_TRUE(ply.has_uv());
  for (int t = 0; t < ply.num_faces(); ++t)
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(ply.UV(t, 2 * c), 0.3 + 0.5 * ply.V(ply.F(t, c), 0), 1e-6);
      EXPECT_NEAR(ply.UV(t, 2 * c + 1), 0.7 * ply.V(ply.F(t, c), 1), 1e-6);
    }
  const auto r = run_command(std::string(SHELLMAP_EXE) + " map -q " + quoted(f.shell.string()) + " " +
                                 quoted(tile.string()) + " -o " + quoted((f.dir / "m.vtu").string()),
                             f.dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(".obj"), std::string::npos) << r.err;  // says where a surface can go
}

TEST(MapCommand, BadInputExitsTwoAndWritesNothing) {
  const Fixture f = make_fixture("bad");
  const fs::path out = f.dir / "out.vtp";
  const std::string exe = std::string(SHELLMAP_EXE) + " map -q ";
  // Missing shell file.
  auto r = run_command(exe + quoted((f.dir / "none.vtu").string()) + " " + quoted(f.tile.string()) + " -o " +
                           quoted(out.string()),
                       f.dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("none.vtu"), std::string::npos) << r.err;
  // A texture that is not a mesh.
  const fs::path junk = f.dir / "junk.off";
  std::ofstream(junk) << "OFF\n3 1 0\n0 0 0\n1 0 0\n";
  r = run_command(exe + quoted(f.shell.string()) + " " + quoted(junk.string()) + " -o " + quoted(out.string()), f.dir);
  EXPECT_EQ(r.exit_code, 2);
  // A .vtu that is not a shell (the tile's grid has no TextureCorners): use a shell without them.
  const fs::path plain = f.dir / "plain.vtu";
  {
    std::ifstream in(f.shell);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    text.replace(text.find("Name=\"TextureCorners\""), 21, "Name=\"SomethingElse\"");
    std::ofstream(plain) << text;
  }
  r = run_command(exe + quoted(plain.string()) + " " + quoted(f.tile.string()) + " -o " + quoted(out.string()), f.dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("TextureCorners"), std::string::npos) << r.err;
  // A tile size that needs millions of copies; a negative one; no output given.
  r = run_command(exe + quoted(f.shell.string()) + " " + quoted(f.tile.string()) + " -o " + quoted(out.string()) +
                      " --tile-size 0.00001",
                  f.dir);
  EXPECT_EQ(r.exit_code, 2);
  r = run_command(exe + quoted(f.shell.string()) + " " + quoted(f.tile.string()) + " -o " + quoted(out.string()) +
                      " --tile-size -1",
                  f.dir);
  EXPECT_EQ(r.exit_code, 2);
  r = run_command(exe + quoted(f.shell.string()) + " " + quoted(f.tile.string()), f.dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(f.dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(MapCommand, NothingPlacedInTheShellExitsTwoAndSaysWhy) {
  const Fixture f = make_fixture("nothing");
  const fs::path out = f.dir / "out.vtp";
  const std::string exe = std::string(SHELLMAP_EXE) + " map -q ";
  // A tile in its own coordinates, far from the unit box: --fit none places nothing.
  const fs::path moved = f.dir / "moved.off";
  shellmaps::TriMesh m = write_tile_off(moved, 3, 0.5);
  {
    std::ofstream o(moved);
    o << "OFF\n" << m.num_vertices() << ' ' << m.num_faces() << " 0\n";
    for (int i = 0; i < m.num_vertices(); ++i) o << 7 + 3 * m.V(i, 0) << ' ' << -2 + 3 * m.V(i, 1) << " 40\n";
    for (int t = 0; t < m.num_faces(); ++t) o << "3 " << m.F(t, 0) << ' ' << m.F(t, 1) << ' ' << m.F(t, 2) << '\n';
  }
  auto r = run_command(exe + quoted(f.shell.string()) + " " + quoted(moved.string()) + " -o " + quoted(out.string()) +
                           " --fit none",
                       f.dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unit box"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // The default fit (box) maps it whole, and the JSON counts torn triangles.
  const auto j = run_json(quoted(f.shell.string()) + " " + quoted(moved.string()) + " -o " + quoted(out.string()), f.dir);
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["fit"], "box");
  EXPECT_EQ(j["outside"].get<long long>(), 0);
  EXPECT_EQ(j["torn_triangles"].get<long long>(), 0);
  fs::remove(out);
  // An unknown fit.
  r = run_command(exe + quoted(f.shell.string()) + " " + quoted(moved.string()) + " -o " + quoted(out.string()) +
                      " --fit stretch",
                  f.dir);
  EXPECT_EQ(r.exit_code, 2);
  // --inverse with geometry that is not in shell space.
  r = run_command(exe + quoted(f.shell.string()) + " " + quoted(moved.string()) + " -o " + quoted(out.string()) +
                      " --inverse",
                  f.dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("none of its"), std::string::npos) << r.err;
  // A shell over the intrinsic texture space has no shared domain to lay a tile over.
  const fs::path intrinsic = f.dir / "intrinsic.vtu";
  r = run_command(std::string(SHELLMAP_EXE) + " generate -q --method normal --texture intrinsic " +
                      quoted(f.tile.string()) + " -o " + quoted(intrinsic.string()),
                  f.dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_command(exe + quoted(intrinsic.string()) + " " + quoted(f.tile.string()) + " -o " + quoted(out.string()),
                  f.dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("intrinsic"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--texture uv or atlas"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
