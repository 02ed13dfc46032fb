// Regression of the stretch figures (issue 4): for a fixed set of meshes and every offset
// method, the volume-weighted L2 histogram and the global figures of the shell must match
// the stored baselines in tests/baselines/ (one JSON per case) within
//   EMD(histogram, baseline) <= 0.005 (a tenth of a bin) and |L2n / L2n_base - 1| <= 1e-3,
// same tet count and inverted count. Both histograms are printed on failure.
// Regenerate after an intended change (see tests/baselines/README.md):
//   SHELLMAPS_REGENERATE_BASELINES=1 build/bin/filters_tests --gtest_filter='StretchBaseline*'
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <tuple>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "analysis/histogram_distance.h"
#include "analysis/stretch_histogram.h"
#include "core/mesh/procedural_meshes.h"
#include "core/generation/shell_generation.h"
#include "core/stretch/tet_stretch.h"
#include "readers/read_mesh.h"
#include "support/test_paths.h"

namespace {

using namespace shellmaps;
namespace fs = std::filesystem;

constexpr double kEmdTolerance = 0.005;
constexpr double kL2Tolerance = 1e-3;

struct Case {
  std::string name;        // baseline file stem part
  std::string shared;      // shared mesh file name, or "" for a procedural mesh
  TriMesh (*make)() = nullptr;
};

TriMesh icosphere() { return make_icosphere(3); }
TriMesh torus() { return make_torus(1.0, 0.35, 40, 20); }
TriMesh bumpy() { return make_bumpy_sphere(3); }
TriMesh blob() { return make_implicit_blob(14); }

const std::vector<Case>& cases() {
  static const std::vector<Case> c = {{"icosphere", "", icosphere},
                                      {"torus", "", torus},
                                      {"bumpy_sphere", "", bumpy},
                                      {"blob", "", blob},
                                      {"tweety_192", "tweety_192.off", nullptr},
                                      {"bunny_npm_1839", "bunny_npm_1839.obj", nullptr}};
  return c;
}

// One way of building the shell: the paper's four methods as they are (prevention off,
// intrinsic), and what the CLI and the plugin run by default (barrier; prevention on) and
// a UV case (the texture atlas). File: <mesh>.<method><suffix>.json.
struct Variant {
  OffsetMethod method;
  bool prevent = false;
  TextureSpaceKind texture = TextureSpaceKind::Intrinsic;
  std::string suffix = {};
};
const std::vector<Variant> kVariants = {
    {OffsetMethod::Poisson},
    {OffsetMethod::PoissonLsq},
    {OffsetMethod::Normal},
    {OffsetMethod::DistanceGradient},
    {OffsetMethod::Barrier},
    {OffsetMethod::Poisson, true, TextureSpaceKind::Intrinsic, ".prevention"},
    {OffsetMethod::Poisson, false, TextureSpaceKind::Atlas, ".atlas"},
};

bool regenerate() {
  const char* e = std::getenv("SHELLMAPS_REGENERATE_BASELINES");
  return e && std::string(e) == "1";
}

std::string print_histograms(const StretchHistogram& now, const StretchHistogram& base) {
  std::ostringstream os;
  os << "slot          lo        now fraction   baseline fraction\n";
  const auto fn = now.fractions(), fb = base.fractions();
  for (size_t k = 0; k < fn.size() && k < fb.size(); ++k)
    os << std::setw(4) << k << std::setw(12) << now.lower_edge(static_cast<int>(k)) << std::setw(18) << fn[k]
       << std::setw(20) << fb[k] << "\n";
  return os.str();
}

void run_case(const Case& c, const Variant& v) {
  const OffsetMethod method = v.method;
  TriMesh mesh;
  if (!c.shared.empty()) {
    const std::string path = test::shared_mesh(c.shared);
    if (path.empty()) GTEST_SKIP() << "shared mesh " << c.shared << " absent";
    const Status s = read_mesh(path, mesh);
    ASSERT_TRUE(s.ok()) << s.message;
  } else {
    mesh = c.make();
  }
  ShellOptions o;
  o.method = method;
  o.height = 0.05;
  o.layers = 2;
  o.prevent_intersections = v.prevent;
  o.texture = v.texture;
  const ShellResult r = generate_shell(mesh, o);
  const fs::path file = fs::path(SHELLMAPS_BASELINES_DIR) / (c.name + "." + to_string(method) + v.suffix + ".json");
  if (r.status.code == StatusCode::Unsupported) GTEST_SKIP() << r.status.message;
  ASSERT_TRUE(r.status.ok()) << c.name << " " << to_string(method) << ": " << r.status.message;
  const TetStretch st = compute_tet_stretch(r.shell);
  const GlobalStretch g = finalize_stretch(stretch_sums(st));
  const StretchHistogram h = stretch_histogram(st);

  if (regenerate()) {
    nlohmann::json j;
    j["mesh"] = c.name;
    j["method"] = to_string(method);
    j["prevent_intersections"] = v.prevent;
    j["texture_space"] = to_string(v.texture);
    j["height_fraction"] = o.height;
    j["layers"] = o.layers;
    j["L2"] = g.l2;
    j["L2_raw"] = g.l2_raw;
    j["Linf"] = g.linf;
    j["inverted"] = g.inverted;
    j["tets"] = g.tets;
    j["histogram_lo"] = h.binning.lo;
    j["histogram_width"] = h.binning.width;
    j["histogram_volume"] = h.volume;  // slots: underflow, bins, overflow
    std::ofstream(file) << j.dump(1) << "\n";
    std::cout << "wrote " << file << "\n";
    return;
  }
  std::ifstream in(file);
  ASSERT_TRUE(in) << "no baseline " << file
                  << "; create it with SHELLMAPS_REGENERATE_BASELINES=1 (tests/baselines/README.md)";
  const nlohmann::json j = nlohmann::json::parse(in);
  StretchHistogram base;
  base.binning.lo = j["histogram_lo"].get<double>();
  base.binning.width = j["histogram_width"].get<double>();
  base.volume = j["histogram_volume"].get<std::vector<double>>();
  base.binning.bins = static_cast<int>(base.volume.size()) - 2;
  for (double v : base.volume) base.total_volume += v;

  const HistogramDistance d = histogram_distance(h, base);
  ASSERT_TRUE(d.status.ok()) << d.status.message;
  const double l2_base = j["L2"].get<double>();
  EXPECT_EQ(g.tets, j["tets"].get<long long>());
  EXPECT_EQ(g.inverted, j["inverted"].get<long long>());
  EXPECT_LE(std::abs(g.l2 / l2_base - 1.0), kL2Tolerance)
      << c.name << " " << to_string(method) << ": L2n " << g.l2 << " vs baseline " << l2_base << "\n"
      << print_histograms(h, base);
  for (const auto& [key, now] : {std::pair<const char*, double>{"Linf", g.linf}, {"L2_raw", g.l2_raw}})
    EXPECT_LE(std::abs(now / j[key].get<double>() - 1.0), kL2Tolerance)
        << c.name << " " << to_string(method) << v.suffix << ": " << key << " " << now << " vs baseline " << j[key];
  EXPECT_LE(d.emd, kEmdTolerance) << c.name << " " << to_string(method) << ": EMD " << d.emd << "\n"
                                  << print_histograms(h, base);
}

// Every (mesh, variant), but the barrier on blob and bunny_npm_1839 (about 10 s each on
// a loaded 2-core machine, for CI time).
std::vector<std::tuple<int, int>> instances() {
  std::vector<std::tuple<int, int>> all;
  for (int m = 0; m < static_cast<int>(cases().size()); ++m)
    for (int v = 0; v < static_cast<int>(kVariants.size()); ++v) {
      const std::string& name = cases()[static_cast<size_t>(m)].name;
      if (kVariants[static_cast<size_t>(v)].method == OffsetMethod::Barrier && (name == "blob" || name == "bunny_npm_1839"))
        continue;
      all.emplace_back(m, v);
    }
  return all;
}

class StretchBaseline : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(StretchBaseline, MatchesStoredHistogramAndFigures) {
  run_case(cases()[static_cast<size_t>(std::get<0>(GetParam()))], kVariants[static_cast<size_t>(std::get<1>(GetParam()))]);
}

INSTANTIATE_TEST_SUITE_P(
    All, StretchBaseline, ::testing::ValuesIn(instances()),
    [](const ::testing::TestParamInfo<StretchBaseline::ParamType>& info) {
      const Variant& v = kVariants[static_cast<size_t>(std::get<1>(info.param))];
      std::string m = to_string(v.method) + v.suffix;
      for (char& ch : m)
        if (ch == '-' || ch == '.') ch = '_';
      return cases()[static_cast<size_t>(std::get<0>(info.param))].name + "_" + m;
    });

// Spec §3.5's independent cross-check, an anchor no regeneration moves: the unit
// icosphere of 2562 vertices, Poisson offset, one layer, intrinsic: L2n 1.040 at h = 10% of
// the diagonal and 1.0020 at 2%. Ours is midpoint-subdivided (the spec's Loop-subdivided),
// hence the tolerances, set from the stated digits and that difference.
TEST(StretchAnchor, IcosphereL2nMatchesTheSpecsIndependentFigures) {
  const TriMesh mesh = make_icosphere(4);
  ASSERT_EQ(mesh.num_vertices(), 2562);
  for (const auto& [fraction, l2n, tolerance] : {std::tuple<double, double, double>{0.10, 1.040, 1e-3}, {0.02, 1.0020, 1e-4}}) {
    ShellOptions o;
    o.method = OffsetMethod::Poisson;
    o.height = fraction;
    const ShellResult r = generate_shell(mesh, o);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    const GlobalStretch g = global_stretch(r.shell);
    std::printf("[ icosphere(4) poisson h = %.0f%% ] L2n %.5f (spec %.4f)\n", 100 * fraction, g.l2, l2n);
    EXPECT_NEAR(g.l2, l2n, tolerance) << "h = " << fraction;
  }
}

}  // namespace
