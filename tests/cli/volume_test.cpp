// shellmap volume: a procedural texture sampled over a generated shell writes a .vti whose JSON
// counts agree (voxels = the grid's points, 0 < inside < voxels); a .vti texture is read;
// bad input (an unknown texture, a non-.vti output, a bad spacing) exits 2 with nothing written.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

#include "support/run_command.h"
#include "support/test_paths.h"

namespace {

using shellmaps::test::quoted;
using shellmaps::test::run_command;
namespace fs = std::filesystem;

TEST(VolumeCommand, ProceduralAndImageTexturesAndBadInput) {
  const fs::path dir = shellmaps::test::scratch_dir("volume");
  const std::string exe = std::string(SHELLMAP_EXE);
  const fs::path mesh = dir / "icosphere.obj", shell = dir / "shell.vtu", out = dir / "vol.vti";
  ASSERT_EQ(run_command(exe + " make-mesh icosphere -o " + quoted(mesh.string()), dir).exit_code, 0);
  auto r = run_command(exe + " generate -q --method normal " + quoted(mesh.string()) + " -o " + quoted(shell.string()), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_command(exe + " volume -q --json " + quoted(shell.string()) + " rings --dims 24 --tile-size 0.25 -o " +
                      quoted(out.string()),
                  dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto d = j["dims"];
  EXPECT_EQ(j["voxels"].get<long long>(), d[0].get<long long>() * d[1].get<long long>() * d[2].get<long long>());
  EXPECT_EQ(std::max({d[0].get<int>(), d[1].get<int>(), d[2].get<int>()}), 24);
  EXPECT_GT(j["inside"].get<long long>(), 0);
  EXPECT_LT(j["inside"].get<long long>(), j["voxels"].get<long long>());
  ASSERT_TRUE(fs::is_regular_file(out));
  // The written volume serves as a texture image in turn.
  const fs::path again = dir / "again.vti";
  r = run_command(exe + " volume -q " + quoted(shell.string()) + " " + quoted(out.string()) + " --dims 8 -o " +
                      quoted(again.string()),
                  dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(again));
  // Bad input.
  const fs::path bad = dir / "bad.vti";
  for (const std::string& args : {" marble -o " + quoted(bad.string()), " rings -o " + quoted((dir / "bad.vtp").string()),
                                  " rings --spacing -1 -o " + quoted(bad.string())}) {
    r = run_command(exe + " volume -q " + quoted(shell.string()) + args, dir);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_FALSE(r.err.empty());
  }
  EXPECT_FALSE(fs::exists(bad));
  EXPECT_FALSE(fs::exists(dir / "bad.vtp"));
}

}  // namespace
