// shellmap generate on meshes oriented against themselves: k flipped faces, or the whole mesh
// inside out, give the same offset surface as the corrected mesh, with a one-line warning and
// JSON reoriented_faces; a Moebius strip is refused (exit 2) naming an edge.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "moebius_strip.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace {

using shellmaps::test::quoted;
using shellmaps::test::run_command;
using shellmaps::test::slurp;
namespace fs = std::filesystem;

const std::string kExe = SHELLMAP_EXE;

// The OBJ at `in` with faces f (0-based, among the "f" lines) written in the other winding.
std::string with_flipped_faces(const std::string& in, const fs::path& out, const std::vector<int>& faces, bool all) {
  std::istringstream is(slurp(in));
  std::ostringstream os;
  std::string line;
  int f = 0;
  size_t next = 0;
  while (std::getline(is, line)) {
    if (line.rfind("f ", 0) == 0) {
      const bool flip = all || (next < faces.size() && faces[next] == f);
      if (!all && flip) ++next;
      ++f;
      if (flip) {
        std::istringstream ls(line.substr(2));
        std::string a, b, c;
        ls >> a >> b >> c;
        line = "f " + a + " " + c + " " + b;
      }
    }
    os << line << "\n";
  }
  std::ofstream(out) << os.str();
  return out.string();
}

nlohmann::json generate(const std::string& mesh, const fs::path& dir, const std::string& name, std::string* err) {
  const auto r = run_command(kExe + " generate " + quoted(mesh) + " --method poisson -o " +
                                 quoted((dir / (name + ".vtu")).string()) + " --offset-surface " +
                                 quoted((dir / (name + ".vtp")).string()) + " --json",
                             dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (err) *err = r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json{};
}

}  // namespace

TEST(GenerateOrientation, FlippedFacesGiveTheCorrectedMeshsShell) {
  const fs::path dir = shellmaps::test::scratch_dir("GenerateOrientation.Flipped");
  const std::string good = (dir / "ico.obj").string();
  ASSERT_EQ(run_command(kExe + " make-mesh icosphere -o " + quoted(good), dir).exit_code, 0);
  const nlohmann::json ref = generate(good, dir, "good", nullptr);
  ASSERT_EQ(ref.value("reoriented_faces", -1), 0);
  const std::string ref_surface = slurp(dir / "good.vtp");
  ASSERT_FALSE(ref_surface.empty());

  std::string err;
  const nlohmann::json two = generate(with_flipped_faces(good, dir / "two.obj", {17, 600}, false), dir, "two", &err);
  EXPECT_EQ(two.value("reoriented_faces", -1), 2);
  EXPECT_EQ(slurp(dir / "two.vtp"), ref_surface);
  EXPECT_EQ(two["mean_offset"], ref["mean_offset"]);

  // Inside out: every face turned outward again; the same shell.
  const std::string inv = with_flipped_faces(good, dir / "inv.obj", {}, true);
  const auto r = run_command(kExe + " generate " + quoted(inv) + " --method poisson -o " +
                                 quoted((dir / "inv.vtu").string()) + " --offset-surface " +
                                 quoted((dir / "inv.vtp").string()),
                             dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: reoriented 1280 of 1280 faces"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1 closed component(s) turned outward"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(dir / "inv.vtp"), ref_surface);
}

TEST(GenerateOrientation, AMoebiusStripIsRefusedByAnEdge) {
  const fs::path dir = shellmaps::test::scratch_dir("GenerateOrientation.Moebius");
  const shellmaps::TriMesh m = shellmaps::test::moebius_strip(12);
  std::ofstream obj(dir / "strip.obj");
  for (int i = 0; i < m.num_vertices(); ++i) obj << "v " << m.V(i, 0) << " " << m.V(i, 1) << " " << m.V(i, 2) << "\n";
  for (int f = 0; f < m.num_faces(); ++f) obj << "f " << m.F(f, 0) + 1 << " " << m.F(f, 1) + 1 << " " << m.F(f, 2) + 1 << "\n";
  obj.close();
  const auto r = run_command(kExe + " generate " + quoted((dir / "strip.obj").string()) + " -o " +
                                 quoted((dir / "s.vtu").string()),
                             dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not orientable"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("edge ("), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "s.vtu"));
}
