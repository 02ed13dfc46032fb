// shellmap info: JSON counts on the project's own meshes (closed forms: Euler's
// formula, genus) and, when ../shared/data/meshes exists, on every mesh there against
// the values of that folder's README table (the independent oracle).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

#include "support/run_command.h"
#include "support/test_paths.h"

namespace {

using shellmaps::test::quoted;
using shellmaps::test::run_command;
namespace fs = std::filesystem;

nlohmann::json info_json(const std::string& mesh, const fs::path& dir) {
  const auto r = run_command(std::string(SHELLMAP_EXE) + " info --json " + quoted(mesh), dir);
  EXPECT_EQ(r.exit_code, 0) << mesh << ": " << r.err;
  if (r.exit_code != 0) return {};
  return nlohmann::json::parse(r.out);
}

TEST(info, JsonHasEveryDocumentedKey) {
  const fs::path dir = shellmaps::test::scratch_dir("info_keys");
  const std::string mesh = (dir / "tet.off").string();
  std::ofstream(mesh) << "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";
  const auto j = info_json(mesh, dir);
  for (const char* key : {"vertices", "faces", "boundary_loops", "genus", "components", "manifold", "oriented",
                          "degenerate_faces", "duplicate_faces", "has_uv", "uv_charts", "mirrored_uv_faces",
                          "referenced_vertices", "non_manifold_edges", "non_manifold_vertices",
                          "euler_characteristic"})
    EXPECT_TRUE(j.contains(key)) << key;
  // The tetrahedron: V - E + F = 4 - 6 + 4 = 2, a closed sphere.
  EXPECT_EQ(j["vertices"], 4);
  EXPECT_EQ(j["faces"], 4);
  EXPECT_EQ(j["euler_characteristic"], nlohmann::json::array({2}));
  EXPECT_EQ(j["genus"], 0);
  EXPECT_EQ(j["boundary_loops"], 0);
  EXPECT_EQ(j["oriented"], true);
  EXPECT_EQ(j["has_uv"], false);
}

TEST(info, ReportsUnreferencedVerticesAsInTheFile) {
  const fs::path dir = shellmaps::test::scratch_dir("info_unref");
  const std::string mesh = (dir / "one.obj").string();
  std::ofstream(mesh) << "v 0 0 0\nv 1 0 0\nv 5 5 5\nv 0 1 0\nf 1 2 4\n";
  const auto j = info_json(mesh, dir);
  EXPECT_EQ(j["vertices"], 4);
  EXPECT_EQ(j["referenced_vertices"], 3);
  EXPECT_EQ(j["boundary_loops"], 1);
}

TEST(info, TextOutputNamesTheFile) {
  const fs::path dir = shellmaps::test::scratch_dir("info_text");
  const std::string mesh = (dir / "tri.obj").string();
  std::ofstream(mesh) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const auto r = run_command(std::string(SHELLMAP_EXE) + " info " + quoted(mesh), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("tri.obj"), std::string::npos);
  EXPECT_NE(r.out.find("faces"), std::string::npos);
  const auto help = run_command(std::string(SHELLMAP_EXE) + " info --help", dir);
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--json"), std::string::npos);
}

// One row of /work/shared/data/meshes/README.md.
struct Row {
  const char* file;
  int vertices;             // V as in the file
  int referenced;           // vertices referenced by faces
  int faces;
  int boundary_loops;
  int genus;                // -1: not given (non-manifold)
  bool manifold;
  int non_manifold_edges;
  int duplicate_faces;
  bool has_uv;
  int uv_charts;
  int mirrored_uv_faces;
};

const Row kReadme[] = {
    {"bunny_stanford_res2.ply", 8171, 8146, 16301, 5, -1, false, 150, 87, false, 0, 0},
    {"bunny_closed_30k.obj", 29834, 29834, 59664, 0, 0, true, 0, 0, false, 0, 0},
    {"bunny_closed_10k_decimated.obj", 10000, 10000, 19996, 0, 0, true, 0, 0, false, 0, 0},
    {"bunny_npm_1839.obj", 1839, 1839, 3674, 0, 0, true, 0, 0, false, 0, 0},
    {"gargoyle_10k.off", 10002, 10002, 20000, 0, 0, true, 0, 0, false, 0, 0},
    {"tweety_192.off", 192, 192, 380, 0, 0, true, 0, 0, false, 0, 0},
    {"lion_8k.off", 8356, 8356, 16674, 1, 0, true, 0, 0, false, 0, 0},
    {"spot_triangulated.obj", 2930, 2930, 5856, 0, 0, true, 0, 0, true, 13, 176 + 1},
    {"torus_2k.obj", 2304, 2304, 4608, 0, 1, true, 0, 0, false, 0, 0},
    {"camelhead_11k.off", 11381, 11381, 22704, 1, 0, true, 0, 0, false, 0, 0},
};

TEST(info, AgreesWithTheSharedMeshesReadme) {
  if (shellmaps::test::shared_mesh("README.md").empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  const fs::path dir = shellmaps::test::scratch_dir("info_shared");
  // Every mesh file in the folder has a row (a new file needs its README values here).
  int files = 0;
  for (const auto& e : fs::directory_iterator(fs::path(SHELLMAPS_SHARED_MESHES))) {
    const std::string ext = e.path().extension().string();
    if (ext != ".obj" && ext != ".off" && ext != ".ply") continue;
    ++files;
    bool listed = false;
    for (const Row& row : kReadme) listed |= e.path().filename() == row.file;
    EXPECT_TRUE(listed) << e.path() << " has no README row in this test";
  }
  EXPECT_EQ(files, static_cast<int>(std::size(kReadme)));
  for (const Row& row : kReadme) {
    SCOPED_TRACE(row.file);
    const std::string path = shellmaps::test::shared_mesh(row.file);
    ASSERT_FALSE(path.empty());
    const auto j = info_json(path, dir);
    ASSERT_FALSE(j.is_null());
    EXPECT_EQ(j["vertices"], row.vertices);
    EXPECT_EQ(j["referenced_vertices"], row.referenced);
    EXPECT_EQ(j["faces"], row.faces);
    EXPECT_EQ(j["boundary_loops"], row.boundary_loops);
    EXPECT_EQ(j["components"], 1);  // "Every mesh here has a single connected component."
    EXPECT_EQ(j["manifold"], row.manifold);
    EXPECT_EQ(j["non_manifold_edges"], row.non_manifold_edges);
    EXPECT_EQ(j["duplicate_faces"], row.duplicate_faces);
    if (row.genus >= 0) {
      EXPECT_EQ(j["genus"], row.genus);
      EXPECT_EQ(j["oriented"], true);
      // chi = 2 - 2g - b for one component.
      EXPECT_EQ(j["euler_characteristic"], nlohmann::json::array({2 - 2 * row.genus - row.boundary_loops}));
    }
    EXPECT_EQ(j["has_uv"], row.has_uv);
    if (row.has_uv) {
      EXPECT_EQ(j["uv_charts"], row.uv_charts);
      EXPECT_EQ(j["mirrored_uv_faces"], row.mirrored_uv_faces);
    }
  }
}

}  // namespace
