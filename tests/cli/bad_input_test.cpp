// Bad input files through `shellmap info` and `make-mesh`: exit code 2, one line on
// stderr naming the file and the problem, no crash, nothing written.
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

#include "support/run_command.h"
#include "support/test_paths.h"

namespace {

using shellmaps::test::quoted;
using shellmaps::test::run_command;
namespace fs = std::filesystem;

struct Case {
  std::string file;
  std::string content;
  std::string expect;  // a piece of the message
};

std::string garbage(size_t n) {
  std::string s(n, '\0');
  unsigned x = 12345;
  for (auto& c : s) {
    x = x * 1103515245u + 12345u;
    c = static_cast<char>(x >> 16);
  }
  return s;
}

TEST(bad_input, InfoRejectsEveryBadFileWithOneLine) {
  const fs::path dir = shellmaps::test::scratch_dir("bad_input_info");
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  const std::vector<Case> cases = {
      {"empty.obj", "", "empty file"},
      {"empty.off", "", "empty file"},
      {"blank.obj", "\n\n# only a comment\n", "no faces"},
      {"truncated.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1", "truncated"},
      {"truncated_header.off", "OFF\n40000", "vertex and face counts"},
      {"huge_counts.off", "OFF\n2000000000 2000000000 0\n0 0 0\n", "more than"},
      {"truncated.stl", "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n", "truncated.stl"},
      {"truncated.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                        "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n",
       "truncated.ply"},
      {"garbage.off", garbage(3000), "OFF"},
      {"garbage.obj", garbage(3000), "binary"},
      {"garbage.ply", garbage(3000), "PLY"},
      {"garbage.stl", garbage(3000), "garbage.stl"},
      {"garbage.vtp", garbage(3000), "PolyData"},
      {"garbage.vtk", garbage(3000), "garbage.vtk"},
      {"nan.obj", tri + "v nan 0 0\nf 1 2 3\n", "vertex 3"},
      {"inf.off", "OFF\n3 1 0\n0 0 0\n1 -inf 0\n0 1 0\n3 0 1 2\n", "vertex 1"},
      {"range.obj", tri + "f 1 2 7\n", "line 4: face index 7 out of range (3 vertices)"},
      {"range_negative.obj", tri + "f -1 -2 -4\n", "out of range"},
      {"range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "line 6: face index 3 out of range"},
      {"repeat.obj", tri + "f 1 2 1\n", "repeats vertex"},
      {"repeat.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1\n", "repeats vertex"},
      {"vt_range.obj", tri + "vt 0 0\nf 1/1 2/1 3/2\n", "texture index 2 out of range"},
      {"mesh.xyz", tri, "unknown extension"},
  };
  for (size_t k = 0; k < cases.size(); ++k) {
    const Case& c = cases[k];
    SCOPED_TRACE(c.file);
    const fs::path p = dir / c.file;
    std::ofstream(p, std::ios::binary) << c.content;
    // Text and JSON modes fail alike; JSON is checked on every fourth case to stay fast.
    for (const char* flags : {"", " --json"}) {
      if (*flags && k % 4 != 0) continue;
      const auto r = run_command(std::string(SHELLMAP_EXE) + " info" + flags + " " + quoted(p.string()), dir);
      EXPECT_EQ(r.exit_code, 2) << r.err;
      EXPECT_TRUE(r.out.empty()) << r.out;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "not one line: " << r.err;
      EXPECT_NE(r.err.find(c.file), std::string::npos) << "the file is not named: " << r.err;
      EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
    }
  }
  const auto missing = run_command(std::string(SHELLMAP_EXE) + " info " + quoted((dir / "nope.off").string()), dir);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("nope.off': no such file"), std::string::npos) << missing.err;
  const auto no_arg = run_command(std::string(SHELLMAP_EXE) + " info", dir);
  EXPECT_EQ(no_arg.exit_code, 2);
}

TEST(bad_input, NothingIsWrittenWhenTheOutputCannotBe) {
  // A folder that is a regular file cannot be written even by root (as CI runs).
  const fs::path dir = shellmaps::test::scratch_dir("bad_input_write");
  std::ofstream(dir / "plain") << "not a folder";
  const auto r = run_command(std::string(SHELLMAP_EXE) + " make-mesh icosphere -o " +
                                 quoted((dir / "plain" / "x.obj").string()),
                             dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("x.obj"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is not a folder"), std::string::npos) << r.err;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  EXPECT_EQ(shellmaps::test::slurp(dir / "plain"), "not a folder");
  // A read-only folder: refused, naming it, unless the user may write anyway (root).
  fs::create_directories(dir / "ro");
  fs::permissions(dir / "ro", fs::perms::owner_read | fs::perms::owner_exec);
  const bool root = ::geteuid() == 0;
  const auto ro = run_command(std::string(SHELLMAP_EXE) + " make-mesh icosphere -o " +
                                  quoted((dir / "ro" / "x.obj").string()),
                              dir);
  EXPECT_EQ(ro.exit_code, root ? 0 : 2) << ro.err;
  if (!root) {
    EXPECT_NE(ro.err.find("not writable"), std::string::npos) << ro.err;
    EXPECT_TRUE(fs::is_empty(dir / "ro"));
  }
  fs::permissions(dir / "ro", fs::perms::owner_all);
}

}  // namespace
