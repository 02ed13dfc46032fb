// Issue 9 on the shared meshes: `shellmap generate` with its default method (barrier) at 2%,
// 5% and 10% of the diagonal, then `shellmap check` on the written shell, which recomputes
// validity on its own: zero inverted tets, zero self-intersections of the offset, zero
// offset-base intersections. A mesh that folds back onto itself (camelhead: two faces at one
// vertex whose normals are 176 degrees apart) has no valid extrusion direction there: it is
// refused with exit 2, the vertex named (and the faces where its base crosses itself), and
// nothing written; repair --self-intersections remeshes those faces. Skipped without the meshes.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cctype>
#include <filesystem>
#include <string>

#include "support/run_command.h"
#include "support/shell_check.h"
#include "support/test_paths.h"

namespace {

using shellmaps::test::quoted;
using shellmaps::test::run_command;
namespace fs = std::filesystem;

const std::string kExe = SHELLMAP_EXE;

class BarrierSharedMesh : public ::testing::TestWithParam<const char*> {};

TEST_P(BarrierSharedMesh, EveryHeightPassesCheck) {
  const std::string mesh = shellmaps::test::shared_mesh(GetParam());
  if (mesh.empty()) GTEST_SKIP() << "shared meshes not present";
  const fs::path dir = shellmaps::test::scratch_dir(std::string("barrier_shared_") + GetParam());
  for (const char* f : {"0.02", "0.05", "0.1"}) {
    SCOPED_TRACE(std::string(GetParam()) + " at " + f);
    const std::string out = (dir / (std::string("shell_") + f + ".vtu")).string();
    const auto r = run_command(kExe + " generate " + quoted(mesh) + " -o " + quoted(out) + " --height-fraction " +
                                   f + " --texture intrinsic --json -q",
                               dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["method"], "barrier");
    EXPECT_LE(j["energy_end"].get<double>(), j["energy_start"].get<double>());
    shellmaps::test::expect_check_finds_nothing(kExe, out, dir);
  }
}

INSTANTIATE_TEST_SUITE_P(Shared, BarrierSharedMesh,
                         ::testing::Values("bunny_closed_10k_decimated.obj", "bunny_closed_30k.obj", "gargoyle_10k.off",
                                           "tweety_192.off", "lion_8k.off", "spot_triangulated.obj", "torus_2k.obj",
                                           "bunny_npm_1839.obj"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           std::string name = info.param;
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

TEST(BarrierSharedMesh, AFoldIsRefusedByVertexAndNothingIsWritten) {
  const std::string mesh = shellmaps::test::shared_mesh("camelhead_11k.off");
  if (mesh.empty()) GTEST_SKIP() << "shared meshes not present";
  const fs::path dir = shellmaps::test::scratch_dir("barrier_shared_fold");
  const std::string out = (dir / "camelhead.vtu").string();
  const auto r = run_command(kExe + " generate " + quoted(mesh) + " -o " + quoted(out) + " -q", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("vertex 901"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("faces 1689 and 1690"), std::string::npos) << r.err;
  // Pinning cannot help there: the base crosses itself at the fold (spec §10), and says how to fix it.
  EXPECT_NE(r.err.find("the base surface crosses itself there (faces 1690 and 10752)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("shellmap repair --self-intersections"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  const std::string fixed = (dir / "camelhead_repaired.off").string();
  const auto rep = run_command(kExe + " repair " + quoted(mesh) + " -o " + quoted(fixed) + " --self-intersections --json", dir);
  ASSERT_EQ(rep.exit_code, 0) << rep.err;
  EXPECT_EQ(nlohmann::json::parse(rep.out)["self_intersecting_faces"], 6);
}

}  // namespace
