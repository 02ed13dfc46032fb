// shellmap repair and generate --repair on a dirty OBJ (duplicated faces, flipped faces, a fin
// making an edge of 3 faces): counts as planted, `shellmap info` finds the result clean,
// generate refuses the dirty file naming the problem and --repair, and builds it with
// --repair; a Moebius strip cannot be repaired (exit 2, an edge named, nothing written).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>
#include <string>

#include "core/mesh/procedural_meshes.h"
#include "moebius_strip.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace {

using shellmaps::test::quoted;
using shellmaps::test::run_command;
namespace fs = std::filesystem;

const std::string kExe = SHELLMAP_EXE;

void write_obj(const shellmaps::TriMesh& m, const fs::path& path) {
  std::ofstream obj(path);
  obj.precision(17);
  for (int i = 0; i < m.num_vertices(); ++i) obj << "v " << m.V(i, 0) << " " << m.V(i, 1) << " " << m.V(i, 2) << "\n";
  for (int f = 0; f < m.num_faces(); ++f) obj << "f " << m.F(f, 0) + 1 << " " << m.F(f, 1) + 1 << " " << m.F(f, 2) + 1 << "\n";
}

// An icosphere with 3 faces duplicated, 2 flipped and (with_fin) a fin on one edge.
shellmaps::TriMesh dirty_sphere(bool with_fin = true) {
  shellmaps::TriMesh m = shellmaps::make_icosphere(1);
  const int n = m.num_vertices(), nf = m.num_faces();
  const int a = m.F(10, 0), b = m.F(10, 1);
  m.V.conservativeResize(n + 1, 3);
  m.V.row(n) = 2.0 * (m.V.row(a) + m.V.row(b));
  m.F.conservativeResize(nf + 4, 3);
  for (int k = 0; k < 3; ++k) m.F.row(nf + k) = m.F.row(20 + k);
  m.F.row(nf + 3) << a, b, n;
  for (int f : {50, 51}) std::swap(m.F(f, 1), m.F(f, 2));
  if (!with_fin) {
    m.F.conservativeResize(nf + 3, 3);
    m.V.conservativeResize(n, 3);
  }
  return m;
}

}  // namespace

TEST(Repair, CountsWhatWasPlantedAndInfoFindsItClean) {
  const fs::path dir = shellmaps::test::scratch_dir("Repair.Counts");
  write_obj(dirty_sphere(), dir / "dirty.obj");
  const auto r = run_command(kExe + " repair " + quoted((dir / "dirty.obj").string()) + " -o " +
                                 quoted((dir / "clean.obj").string()) + " --json",
                             dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["duplicate_faces"], 3);
  EXPECT_EQ(j["non_manifold_edges"], 1);
  EXPECT_EQ(j["split_vertices"], 2);
  EXPECT_EQ(j["reoriented_faces"], 2);
  EXPECT_EQ(j["merged_vertices"], 0);
  EXPECT_EQ(j["faces"]["after"], 80 + 1);  // icosphere(1) has 80 faces, plus the fin
  const auto info = run_command(kExe + " info " + quoted((dir / "clean.obj").string()) + " --json", dir);
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const auto ij = nlohmann::json::parse(info.out);
  EXPECT_EQ(ij["manifold"], true) << info.out;
  EXPECT_EQ(ij["oriented"], true) << info.out;
  EXPECT_EQ(ij["duplicate_faces"], 0) << info.out;
}

TEST(Repair, GenerateNamesTheProblemAndRepairs) {
  // (Without the fin: split off, it still touches the sphere along its edge, and no shell can.)
  const fs::path dir = shellmaps::test::scratch_dir("Repair.Generate");
  write_obj(dirty_sphere(false), dir / "dirty.obj");
  const std::string in = quoted((dir / "dirty.obj").string()), out = quoted((dir / "s.vtu").string());
  const auto refused = run_command(kExe + " generate " + in + " --method normal -o " + out, dir);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("duplicates face"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("--repair"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(dir / "s.vtu"));
  const auto built = run_command(kExe + " generate " + in + " --method normal --repair -o " + out + " --json", dir);
  ASSERT_EQ(built.exit_code, 0) << built.err;
  const auto j = nlohmann::json::parse(built.out);
  EXPECT_EQ(j["repair"]["duplicate_faces"], 3);
  EXPECT_EQ(j["base_faces"], 80);
  EXPECT_TRUE(fs::exists(dir / "s.vtu"));
}

TEST(Repair, AMoebiusStripIsNamedAsNotRepairable) {
  const fs::path dir = shellmaps::test::scratch_dir("Repair.Moebius");
  write_obj(shellmaps::test::moebius_strip(10), dir / "strip.obj");
  const auto r = run_command(kExe + " repair " + quoted((dir / "strip.obj").string()) + " -o " +
                                 quoted((dir / "out.obj").string()),
                             dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot repair the mesh: the mesh is not orientable"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("edge ("), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out.obj"));
}

TEST(Repair, FacesThatRepeatAVertexAreRemovedAndCounted) {
  // `f a a b` twice and a quad `f a b b c` (one of its two fan triangles collapsed), and two faces
  // with the vertices of an existing face in another order (rotated, reversed): OBJ and OFF.
  const fs::path dir = shellmaps::test::scratch_dir("Repair.RepeatedCorners");
  const shellmaps::TriMesh m = shellmaps::make_icosphere(1);
  std::ostringstream faces_obj, faces_off;
  const int a = m.F(0, 0), b = m.F(0, 1), c = m.F(0, 2);
  for (int f = 0; f < m.num_faces(); ++f) faces_off << "3 " << m.F(f, 0) << " " << m.F(f, 1) << " " << m.F(f, 2) << "\n";
  faces_off << "3 " << a << " " << a << " " << b << "\n3 " << b << " " << c << " " << c << "\n";
  faces_off << "4 " << a << " " << b << " " << b << " " << c << "\n";
  faces_off << "3 " << b << " " << c << " " << a << "\n3 " << c << " " << b << " " << a << "\n";
  const int extra = 5;
  {
    std::ofstream off(dir / "dirty.off");
    off.precision(17);
    off << "OFF\n" << m.num_vertices() << " " << m.num_faces() + extra << " 0\n";
    for (int i = 0; i < m.num_vertices(); ++i) off << m.V(i, 0) << " " << m.V(i, 1) << " " << m.V(i, 2) << "\n";
    off << faces_off.str();
  }
  {
    std::ofstream obj(dir / "dirty.obj");
    obj.precision(17);
    for (int i = 0; i < m.num_vertices(); ++i) obj << "v " << m.V(i, 0) << " " << m.V(i, 1) << " " << m.V(i, 2) << "\n";
    std::istringstream in(faces_off.str());
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream ls(line);
      int count = 0, v = 0;
      ls >> count;
      obj << "f";
      while (ls >> v) obj << " " << v + 1;
      obj << "\n";
    }
  }
  for (const char* name : {"dirty.off", "dirty.obj"}) {
    SCOPED_TRACE(name);
    const std::string in = quoted((dir / name).string()), clean = quoted((dir / "clean.obj").string());
    const auto r = run_command(kExe + " repair " + in + " -o " + clean + " --json", dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["collapsed_faces"], 3);   // the two triangles and the quad's collapsed half
    EXPECT_EQ(j["duplicate_faces"], 3);   // the quad's other half, the rotated and the reversed face
    EXPECT_EQ(j["faces"]["after"], 80);
    const auto info = run_command(kExe + " info " + clean + " --json", dir);
    ASSERT_EQ(info.exit_code, 0) << info.err;
    const auto ij = nlohmann::json::parse(info.out);
    EXPECT_EQ(ij["manifold"], true) << info.out;
    EXPECT_EQ(ij["oriented"], true) << info.out;
    EXPECT_EQ(ij["duplicate_faces"], 0) << info.out;
    if (std::string(name) == "dirty.off") continue;  // generate reads both through read_mesh: once is enough
    const std::string out = quoted((dir / "s.vtu").string());
    const auto refused = run_command(kExe + " generate " + in + " --method normal -o " + out, dir);
    EXPECT_EQ(refused.exit_code, 2);
    EXPECT_NE(refused.err.find("repeats vertex"), std::string::npos) << refused.err;
    EXPECT_NE(refused.err.find("--repair"), std::string::npos) << refused.err;
    EXPECT_FALSE(fs::exists(dir / "s.vtu"));
    const auto built = run_command(kExe + " generate " + in + " --method normal --repair -o " + out + " --json", dir);
    ASSERT_EQ(built.exit_code, 0) << built.err;
    const auto bj = nlohmann::json::parse(built.out);
    EXPECT_EQ(bj["repair"]["collapsed_faces"], 3);
    EXPECT_EQ(bj["base_faces"], 80);
    fs::remove(dir / "s.vtu");
  }
}

TEST(Repair, GenerateRepairRemovesSelfIntersections) {
  // An icosphere with one vertex pushed through to the far side: its faces cross the sphere.
  const fs::path dir = shellmaps::test::scratch_dir("Repair.GenerateSelfIntersections");
  shellmaps::TriMesh m = shellmaps::make_icosphere(2);
  m.V.row(0) *= -1.5;
  write_obj(m, dir / "crossed.obj");
  const std::string in = quoted((dir / "crossed.obj").string()), out = quoted((dir / "s.vtu").string());
  const auto built = run_command(kExe + " generate " + in + " --method normal --repair -o " + out + " --json", dir);
  ASSERT_EQ(built.exit_code, 0) << built.err;
  const auto j = nlohmann::json::parse(built.out);
  EXPECT_GT(j["repair"]["self_intersecting_faces"].get<int>(), 0);
  EXPECT_EQ(j["valid"], true);
  const auto rep = run_command(kExe + " repair " + in + " -o " + quoted((dir / "r.obj").string()) +
                                   " --self-intersections --json", dir);
  ASSERT_EQ(rep.exit_code, 0) << rep.err;
  EXPECT_EQ(nlohmann::json::parse(rep.out)["self_intersecting_faces"], j["repair"]["self_intersecting_faces"]);
}
