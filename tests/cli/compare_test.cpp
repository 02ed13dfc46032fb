// shellmap compare: one row per method, prevention on by default (every row valid, zero
// self-intersections where the plain normal offset has some), --subdivide, bad usage.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

#include "support/run_command.h"
#include "support/test_paths.h"

namespace {

using shellmaps::test::quoted;
using shellmaps::test::run_command;
namespace fs = std::filesystem;
const std::string kExe = SHELLMAP_EXE;

// A U-shaped channel narrower than 2h: the plain normal offset must cross itself (spec §5).
std::string write_channel(const fs::path& dir) {
  const std::string mesh = (dir / "channel.off").string();
  EXPECT_EQ(run_command(kExe + " make-mesh u-channel -o " + quoted(mesh), dir).exit_code, 0);
  return mesh;
}

TEST(compare, PreventionMakesEveryRowValid) {
  const fs::path dir = shellmaps::test::scratch_dir("compare_prevention");
  const std::string mesh = write_channel(dir);
  const auto plain = run_command(kExe + " compare " + quoted(mesh) + " --methods normal --no-prevent-intersections --json", dir);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const auto p = nlohmann::json::parse(plain.out);
  ASSERT_EQ(p["methods"].size(), 1u);
  EXPECT_GT(p["methods"][0]["self_intersections"].get<long long>() + p["methods"][0]["base_intersections"].get<long long>(), 0);
  EXPECT_EQ(p["methods"][0]["valid"], false);
  EXPECT_NEAR(p["methods"][0]["mean_offset_over_h"].get<double>(), 1.0, 1e-12);
  EXPECT_EQ(p["methods"][0]["full_height_face_share"].get<double>(), 1.0);
  EXPECT_EQ(p["methods"][0]["iterations"].get<int>(), 0);  // no prevention loop

  const auto r = run_command(kExe + " compare " + quoted(mesh) + " --methods normal,poisson,distance-gradient --json", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["methods"].size(), 3u);
  const char* names[] = {"normal", "poisson", "distance-gradient"};
  for (int m = 0; m < 3; ++m) {
    const auto& row = j["methods"][m];
    EXPECT_EQ(row["method"], names[m]);
    EXPECT_EQ(row["self_intersections"], 0) << names[m];
    EXPECT_EQ(row["base_intersections"], 0) << names[m];
    EXPECT_EQ(row["valid"], true) << names[m];
    EXPECT_EQ(row["inverted"], 0) << names[m];
    const double offset = row["mean_offset_over_h"].get<double>();
    EXPECT_GT(offset, 0.0) << names[m];
    EXPECT_LT(offset, 1.0) << names[m];  // lowered where the channel is too narrow
    EXPECT_LT(row["full_height_face_share"].get<double>(), 1.0) << names[m];
    EXPECT_GT(row["iterations"].get<int>(), 1) << names[m];
  }
}

TEST(compare, SubdivideQuadruplesTheFacesPerRound) {
  const fs::path dir = shellmaps::test::scratch_dir("compare_subdivide");
  const std::string mesh = (dir / "ico.off").string();
  ASSERT_EQ(run_command(kExe + " make-mesh icosphere -o " + quoted(mesh), dir).exit_code, 0);
  const auto a = run_command(kExe + " compare " + quoted(mesh) + " --methods normal --json", dir);
  const auto b = run_command(kExe + " compare " + quoted(mesh) + " --methods normal --subdivide 1 --json", dir);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  EXPECT_EQ(jb["faces"].get<long long>(), 4 * ja["faces"].get<long long>());
  EXPECT_EQ(jb["methods"][0]["tets"].get<long long>(), 3 * jb["faces"].get<long long>());
}

TEST(compare, BadUsageExitsTwoNamingTheProblem) {
  const fs::path dir = shellmaps::test::scratch_dir("compare_usage");
  const std::string mesh = (dir / "ico.off").string();
  ASSERT_EQ(run_command(kExe + " make-mesh icosphere -o " + quoted(mesh), dir).exit_code, 0);
  const auto m = run_command(kExe + " compare " + quoted(mesh) + " --methods normal,nope", dir);
  EXPECT_EQ(m.exit_code, 2);
  EXPECT_NE(m.err.find("nope"), std::string::npos) << m.err;
  const auto s = run_command(kExe + " compare " + quoted(mesh) + " --subdivide 9", dir);
  EXPECT_EQ(s.exit_code, 2);
  EXPECT_NE(s.err.find("--subdivide"), std::string::npos) << s.err;
}

}  // namespace
