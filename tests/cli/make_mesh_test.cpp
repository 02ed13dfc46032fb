// shellmap make-mesh: every named mesh is written, reads back closed/oriented as its
// documentation says, and --subdivide follows Loop's counts (V + E vertices, 4F faces).
#include <gtest/gtest.h>

#include <tuple>
#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "support/test_paths.h"

namespace {

using shellmaps::test::quoted;
using shellmaps::test::run_command;
namespace fs = std::filesystem;

const std::string kExe = SHELLMAP_EXE;

nlohmann::json info_of(const fs::path& mesh, const fs::path& dir) {
  const auto r = run_command(kExe + " info --json " + quoted(mesh.string()), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json();
}

TEST(make_mesh, WritesEveryNamedMeshInEveryFormat) {
  const fs::path dir = shellmaps::test::scratch_dir("make_mesh_all");
  struct Expect {
    const char* name;
    int boundary_loops;
    int genus;
    bool has_uv;
  };
  // As documented in core/mesh/procedural_meshes.h: closed spheres/torus/blob, an open plane
  // (one boundary loop, a disk) with UVs, an open U channel (one loop).
  const Expect all[] = {{"icosphere", 0, 0, false}, {"torus", 0, 1, false}, {"bumpy-sphere", 0, 0, false},
                        {"blob", 0, 0, false},      {"plane", 1, 0, true},  {"u-channel", 1, 0, false}};
  for (const Expect& e : all) {
    SCOPED_TRACE(e.name);
    const fs::path out = dir / (std::string(e.name) + ".obj");
    const auto r = run_command(kExe + " make-mesh " + e.name + " -o " + quoted(out.string()), dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = info_of(out, dir);
    EXPECT_EQ(j["boundary_loops"], e.boundary_loops);
    EXPECT_EQ(j["genus"], e.genus);
    EXPECT_EQ(j["manifold"], true);
    EXPECT_EQ(j["oriented"], true);
    EXPECT_EQ(j["has_uv"], e.has_uv);
    EXPECT_EQ(j["vertices"], j["referenced_vertices"]);
  }
  // Tile meshes (core/mesh/tile_meshes.h): components and boundaries as documented.
  const std::tuple<const char*, int, int> tiles[] = {
      {"tile-spikes", 4, 0}, {"tile-rings", 1, 0}, {"tile-scales", 4, 0}, {"tile-weave", 4, 8}};
  for (const auto& [name, components, loops] : tiles) {
    SCOPED_TRACE(name);
    const fs::path out = dir / (std::string(name) + ".obj");
    ASSERT_EQ(run_command(kExe + " make-mesh " + name + " -o " + quoted(out.string()), dir).exit_code, 0);
    const auto j = info_of(out, dir);
    EXPECT_EQ(j["components"], components);
    EXPECT_EQ(j["boundary_loops"], loops);
    EXPECT_EQ(j["manifold"], true);
    EXPECT_EQ(j["oriented"], true);
  }
  // The same mesh through each writable format gives the same counts.
  nlohmann::json first;
  for (const char* ext : {".obj", ".off", ".vtp", ".ply"}) {
    const fs::path out = dir / (std::string("torus") + ext);
    ASSERT_EQ(run_command(kExe + " make-mesh torus -o " + quoted(out.string()), dir).exit_code, 0) << ext;
    const auto j = info_of(out, dir);
    if (first.is_null()) first = j;
    EXPECT_EQ(j["vertices"], first["vertices"]) << ext;
    EXPECT_EQ(j["faces"], first["faces"]) << ext;
    EXPECT_EQ(j["genus"], 1) << ext;
  }
}

TEST(make_mesh, SubdivideFollowsLoopCounts) {
  const fs::path dir = shellmaps::test::scratch_dir("make_mesh_subdivide");
  const fs::path base = dir / "base.off", sub = dir / "sub2.off";
  ASSERT_EQ(run_command(kExe + " make-mesh icosphere -o " + quoted(base.string()), dir).exit_code, 0);
  ASSERT_EQ(run_command(kExe + " make-mesh icosphere --subdivide 2 -o " + quoted(sub.string()), dir).exit_code, 0);
  const auto b = info_of(base, dir), s = info_of(sub, dir);
  // Closed triangle mesh: E = 3F/2; each round V' = V + E, F' = 4F.
  long v = b["vertices"], f = b["faces"];
  for (int k = 0; k < 2; ++k) {
    v += 3 * f / 2;
    f *= 4;
  }
  EXPECT_EQ(s["vertices"], v);
  EXPECT_EQ(s["faces"], f);
  EXPECT_EQ(s["genus"], 0);
}

TEST(make_mesh, BadUsageExitsTwoAndWritesNothing) {
  const fs::path dir = shellmaps::test::scratch_dir("make_mesh_bad");
  const fs::path out = dir / "x.obj";
  const std::string cases[] = {
      kExe + " make-mesh no-such-mesh -o " + quoted(out.string()),
      kExe + " make-mesh icosphere",
      kExe + " make-mesh -o " + quoted(out.string()),
      kExe + " make-mesh icosphere --subdivide -1 -o " + quoted(out.string()),
      kExe + " make-mesh icosphere -o " + quoted((dir / "x.xyz").string()),
      kExe + " make-mesh icosphere -o " + quoted((dir / "missing" / "x.obj").string()),
      kExe + " make-mesh icosphere --frobnicate -o " + quoted(out.string()),
  };
  for (const auto& c : cases) {
    const auto r = run_command(c, dir);
    EXPECT_EQ(r.exit_code, 2) << c << "\n" << r.err;
    EXPECT_FALSE(r.err.empty()) << c;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c << ": not one line: " << r.err;
  }
  EXPECT_TRUE(fs::is_empty(dir));
  const auto help = run_command(kExe + " make-mesh --help", dir);
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("icosphere"), std::string::npos);
}

}  // namespace
