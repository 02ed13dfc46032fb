// shellmap atlas: the OBJ it writes is read back here by a small independent parser and
// checked from its UVs alone (positions and faces unchanged, charts = the JSON's count,
// every face positively oriented, no overlap decided exactly, UVs in [0, 1]^2, the JSON's
// stretch recomputed); bad input exits 2 and writes nothing.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "core/stretch/chart_stretch.h"
#include "core/mesh/procedural_meshes.h"
#include "core/mesh/uv_charts.h"
#include "core/mesh/uv_overlaps.h"
#include "core/texture/seam_residual.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace {

using shellmaps::test::quoted;
using shellmaps::test::run_command;
namespace fs = std::filesystem;

const std::string kExe = SHELLMAP_EXE;

// v / vt / f a/b c/d e/f lines only (what the project's OBJ writer emits for triangles).
shellmaps::TriMesh parse_obj(const fs::path& path, bool expect_uv) {
  std::ifstream in(path);
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector2d> vt;
  std::vector<std::array<int, 6>> f;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      Eigen::Vector3d p;
      ls >> p[0] >> p[1] >> p[2];
      v.push_back(p);
    } else if (tag == "vt") {
      Eigen::Vector2d t;
      ls >> t[0] >> t[1];
      vt.push_back(t);
    } else if (tag == "f") {
      std::array<int, 6> c{};
      for (int k = 0; k < 3; ++k) {
        std::string tok;
        ls >> tok;
        const size_t slash = tok.find('/');
        c[2 * k] = std::stoi(tok.substr(0, slash)) - 1;
        c[2 * k + 1] = slash == std::string::npos ? -1 : std::stoi(tok.substr(slash + 1)) - 1;
      }
      f.push_back(c);
    }
  }
  shellmaps::TriMesh m;
  m.V.resize(static_cast<int>(v.size()), 3);
  for (size_t i = 0; i < v.size(); ++i) m.V.row(static_cast<int>(i)) = v[i];
  m.F.resize(static_cast<int>(f.size()), 3);
  if (expect_uv) m.UV.resize(static_cast<int>(f.size()), 6);
  for (size_t i = 0; i < f.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      m.F(static_cast<int>(i), k) = f[i][2 * k];
      if (!expect_uv) continue;
      const int t = f[i][2 * k + 1];
      EXPECT_GE(t, 0) << "face " << i << " corner " << k << " has no vt";
      m.UV(static_cast<int>(i), 2 * k) = t >= 0 ? vt[t][0] : 0;
      m.UV(static_cast<int>(i), 2 * k + 1) = t >= 0 ? vt[t][1] : 0;
    }
  return m;
}

fs::path make_mesh(const std::string& name, const fs::path& dir) {
  const fs::path p = dir / (name + ".obj");
  const auto r = run_command(kExe + " make-mesh " + name + " -o " + quoted(p.string()), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return p;
}

TEST(atlas, TorusAtlasReadsBackValid) {
  const fs::path dir = shellmaps::test::scratch_dir("atlas_torus");
  const fs::path in = make_mesh("torus", dir), out = dir / "atlas.obj";
  const auto r = run_command(kExe + " atlas " + quoted(in.string()) + " -o " + quoted(out.string()) +
                                 " --max-stretch 1.1 --json",
                             dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"charts", "L2_stretch_2d", "Linf_stretch_2d", "packing_efficiency", "time_s"})
    EXPECT_TRUE(j.contains(k)) << k;
  const shellmaps::TriMesh base = parse_obj(in, false), m = parse_obj(out, true);
  ASSERT_EQ(m.num_faces(), base.num_faces());
  EXPECT_EQ(m.F, base.F);
  EXPECT_EQ(m.V, base.V);  // positions shared, untouched (%.17g round trips)
  ASSERT_TRUE(m.has_uv());
  const shellmaps::UVCharts c = shellmaps::compute_uv_charts(m);
  EXPECT_EQ(c.count, j["charts"].get<int>());
  EXPECT_GT(c.seam_edges, 0);  // a closed surface cannot be one flat chart
  for (int f = 0; f < m.num_faces(); ++f) EXPECT_GT(shellmaps::signed_uv_area(m, f), 0.0) << f;
  EXPECT_TRUE(shellmaps::find_uv_overlaps(m, 1).pairs.empty());
  EXPECT_GE(m.UV.minCoeff(), 0.0);
  EXPECT_LE(m.UV.maxCoeff(), 1.0);
  const shellmaps::ChartStretch s = shellmaps::compute_chart_stretch(m);
  EXPECT_NEAR(j["L2_stretch_2d"].get<double>(), s.l2, 1e-9);
  EXPECT_NEAR(j["Linf_stretch_2d"].get<double>(), s.linf, 1e-9);
  EXPECT_LE(s.l2, 1.1 + 1e-9);
  EXPECT_NEAR(j["packing_efficiency"].get<double>(), s.area_2d.sum(), 1e-9);
  EXPECT_GE(j["time_s"].get<double>(), 0.0);
}

TEST(atlas, SeamlessReportsTheSeamResidualOfWhatItWrites) {
  // --seamless S: the written UVs' seam residual (recomputed here from the file) is what the
  // JSON reports, over the same seam edges as before, ~0; charts do not overlap; a tile mapped
  // through a shell over them is whole across the seams.
  const fs::path dir = shellmaps::test::scratch_dir("atlas_seamless");
  const fs::path in = make_mesh("torus", dir), out = dir / "seamless.obj";
  const auto r = run_command(kExe + " atlas " + quoted(in.string()) + " -o " + quoted(out.string()) +
                                 " --seamless 0.1 --json -q",
                             dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // -q, as generate and map take it
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("seam_residual") && j.contains("seam_residual_before")) << r.out;
  EXPECT_GT(j["seamless"]["time_s"].get<double>(), 0.0);  // the re-solve's own time, apart from the atlas's
  const shellmaps::TriMesh m = parse_obj(out, true);
  const shellmaps::SeamResidual sr = shellmaps::seam_residual(m.F, m.UV, 0.1);
  EXPECT_GT(sr.seam_edges, 0);
  EXPECT_EQ(j["seam_residual"]["seam_edges"].get<int>(), sr.seam_edges);
  EXPECT_EQ(j["seam_residual_before"]["seam_edges"].get<int>(), sr.seam_edges);
  EXPECT_NEAR(j["seam_residual"]["max"].get<double>(), sr.max, 1e-9);
  EXPECT_NEAR(j["seam_residual"]["mean"].get<double>(), sr.mean, 1e-9);
  EXPECT_TRUE(shellmaps::find_uv_overlaps(m, 1).pairs.empty());
  // The re-solve made every seam a tiling symmetry (the LSCM atlas' seams are not isometric).
  EXPECT_TRUE(j["seamless"]["solved"].get<bool>()) << r.out;
  EXPECT_EQ(j["seamless"]["flipped_faces"].get<int>(), 0);
  EXPECT_GT(j["seam_residual_before"]["max"].get<double>(), 0.1);
  EXPECT_LT(sr.max, 1e-9);
  // So a tile mapped over it continues across every seam: nothing torn, no residual.
  const fs::path shell = dir / "shell.vtu", tile = make_mesh("tile-spikes", dir), mapped = dir / "mapped.vtp";
  auto g = run_command(kExe + " generate " + quoted(out.string()) + " -o " + quoted(shell.string()) +
                           " --texture uv --height-fraction 0.02 -q",
                       dir);
  ASSERT_EQ(g.exit_code, 0) << g.err;
  g = run_command(kExe + " map " + quoted(shell.string()) + " " + quoted(tile.string()) + " -o " + quoted(mapped.string()) +
                      " --tile-size 0.1 --json",
                  dir);
  ASSERT_EQ(g.exit_code, 0) << g.err;
  const auto jm = nlohmann::json::parse(g.out);
  EXPECT_GT(jm["mapped"].get<long long>(), 0);
  EXPECT_EQ(jm["torn_triangles"].get<long long>(), 0);
  EXPECT_LT(jm["seam_residual"]["max"].get<double>(), 1e-9);
}

TEST(atlas, MaxChartsAndMaxStretchSteerTheSplitting) {
  const fs::path dir = shellmaps::test::scratch_dir("atlas_options");
  const fs::path in = make_mesh("icosphere", dir);
  auto charts = [&](const std::string& opts) {
    const fs::path out = dir / "a.obj";
    const auto r = run_command(kExe + " atlas " + quoted(in.string()) + " -o " + quoted(out.string()) + " --json " + opts, dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.exit_code == 0 ? nlohmann::json::parse(r.out)["charts"].get<int>() : -1;
  };
  const int loose = charts("--max-stretch 2 --max-normal-deviation 90");
  const int tight = charts("--max-stretch 1.002 --max-normal-deviation 90");
  const int capped = charts("--max-stretch 1.002 --max-normal-deviation 90 --max-charts 8");
  EXPECT_GT(tight, loose);
  EXPECT_LE(capped, 8);
  EXPECT_GE(capped, loose);
}

TEST(atlas, BadInputFilesExitTwoAndWriteNothing) {
  const fs::path dir = shellmaps::test::scratch_dir("atlas_bad");
  const fs::path out = dir / "out.obj";
  // A non-manifold mesh: three triangles on one edge.
  const fs::path nm = dir / "nonmanifold.off";
  {
    std::ofstream o(nm);
    o << "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n";
  }
  auto r = run_command(kExe + " atlas " + quoted(nm.string()) + " -o " + quoted(out.string()), dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("edge (0, 1)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  r = run_command(kExe + " atlas " + quoted((dir / "missing.obj").string()) + " -o " + quoted(out.string()), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.obj"), std::string::npos) << r.err;
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(atlas, BadOptionsExitTwoAndWriteNothing) {
  const fs::path dir = shellmaps::test::scratch_dir("atlas_bad_options");
  const fs::path out = dir / "out.obj";
  const fs::path in = make_mesh("icosphere", dir);
  shellmaps::test::CommandResult r;
  for (const std::string bad : {"--max-stretch 0.5", "--max-charts -3", "--gutter 0.5", "--max-normal-deviation 0",
                                "--seamless 0", "--seamless -0.1", "--seamless 0.1 --cone-spacing -1"}) {
    r = run_command(kExe + " atlas " + quoted(in.string()) + " -o " + quoted(out.string()) + " " + bad, dir);
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_FALSE(fs::exists(out)) << bad;
  }
  r = run_command(kExe + " atlas " + quoted(in.string()) + " -o " + quoted((dir / "out.off").string()), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(".obj"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out.off"));
  r = run_command(kExe + " atlas " + quoted(in.string()), dir);
  EXPECT_EQ(r.exit_code, 2);
  // Nothing half-written anywhere in the folder.
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(atlas, GenerateWithTextureAtlasGivesAClosedMeshAUVTextureSpace) {
  const fs::path dir = shellmaps::test::scratch_dir("atlas_generate");
  const fs::path in = make_mesh("torus", dir), shell = dir / "shell.vtu";
  auto r = run_command(kExe + " generate " + quoted(in.string()) + " -o " + quoted(shell.string()) +
                           " --texture atlas --method poisson --height-fraction 0.02 --json -q",
                       dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["texture_space"], "atlas");
  EXPECT_EQ(j["inverted_tets"], 0);
  EXPECT_TRUE(fs::exists(shell));
  // 'lscm' refuses the same closed mesh; 'atlas' is what makes it work.
  r = run_command(kExe + " generate " + quoted(in.string()) + " -o " + quoted((dir / "lscm.vtu").string()) +
                      " --texture lscm -q",
                  dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir / "lscm.vtu"));
}

}  // namespace
