// shellmap generate's height ceiling (spec §10) and output options: --max-height-ratio bounds
// the largest offset per h the JSON reports (recomputed here from the written shell),
// --compression picks the .vtu compressor (the shells read back equal), timings in the JSON.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/run_command.h"
#include "support/shell_check.h"
#include "support/test_paths.h"

#include "filters/shell_grid.h"
#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"

namespace {

using shellmaps::test::quoted;
using shellmaps::test::run_command;
namespace fs = std::filesystem;

const std::string kExe = SHELLMAP_EXE;

shellmaps::Shell read_shell(const std::string& path) {
  vtkNew<vtkXMLUnstructuredGridReader> r;
  r->SetFileName(path.c_str());
  r->Update();
  shellmaps::Shell s;
  EXPECT_TRUE(shellmaps::grid_to_shell(r->GetOutput(), s).ok()) << path;
  return s;
}

// Largest |p_(l,i) - p_(0,i)| / ((l / k) h) of a shell with a global height h.
double largest_offset_over_h(const shellmaps::Shell& s, double h) {
  double m = 0;
  for (int l = 1; l <= s.layers; ++l)
    for (int i = 0; i < s.base_vertices; ++i)
      m = std::max(m, (s.X.row(s.point_id(l, i)) - s.X.row(i)).norm() / (h * l / s.layers));
  return m;
}

}  // namespace

TEST(generate, MaxHeightRatioBoundsTheOffset) {
  const fs::path dir = shellmaps::test::scratch_dir("generate_ceiling");
  const std::string mesh = (dir / "bumpy.off").string();
  ASSERT_EQ(run_command(kExe + " make-mesh bumpy-sphere -o " + quoted(mesh), dir).exit_code, 0);
  for (const char* ratio : {"1", "1.5"}) {
    const std::string out = (dir / (std::string("shell-") + ratio + ".vtu")).string();
    const auto r = run_command(kExe + " generate " + quoted(mesh) + " -o " + quoted(out) +
                                   " --height-fraction 0.1 --iterations 20 --json -q --max-height-ratio " + ratio,
                               dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    const double R = std::stod(ratio), reported = j["max_offset_over_h"].get<double>();
    const double measured = largest_offset_over_h(read_shell(out), j["height"].get<double>());
    EXPECT_NEAR(reported, measured, 1e-9);
    EXPECT_LE(measured, R * (1 + 1e-6));
    if (R > 1) {
      EXPECT_GT(measured, 1.0);  // the free fluctuation is used where it is allowed
    }
    EXPECT_GT(j["mean_offset_over_h"].get<double>(), 0.5);
    for (const char* key : {"read", "compute", "write"}) EXPECT_GE(j["time_s"][key].get<double>(), 0.0) << key;
    shellmaps::test::expect_check_finds_nothing(kExe, out, dir);
  }
  const auto bad = run_command(kExe + " generate " + quoted(mesh) + " -o " + quoted((dir / "x.vtu").string()) +
                                   " --max-height-ratio 0.5",
                               dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir / "x.vtu"));
}

TEST(generate, EveryCompressionWritesTheSameShell) {
  const fs::path dir = shellmaps::test::scratch_dir("generate_compression");
  const std::string mesh = (dir / "blob.off").string();
  ASSERT_EQ(run_command(kExe + " make-mesh blob -o " + quoted(mesh), dir).exit_code, 0);
  shellmaps::Shell first;
  for (const char* c : {"lz4", "zlib", "none"}) {
    const std::string out = (dir / (std::string(c) + ".vtu")).string();
    const auto r = run_command(kExe + " generate " + quoted(mesh) + " -o " + quoted(out) +
                                   " --method poisson --json -q --compression " + c,
                               dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["compression"], c);
    std::ifstream f(out);
    const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    if (std::string(c) == "none") {
      EXPECT_EQ(text.find("compressor="), std::string::npos);
    } else {
      EXPECT_NE(text.find(std::string(c) == "lz4" ? "vtkLZ4DataCompressor" : "vtkZLibDataCompressor"),
                std::string::npos);
    }
    const shellmaps::Shell s = read_shell(out);
    if (first.X.rows() == 0) first = s;
    EXPECT_EQ(s.X, first.X) << c;
    EXPECT_EQ(s.T, first.T) << c;
  }
  const auto bad = run_command(kExe + " generate " + quoted(mesh) + " -o " + quoted((dir / "x.vtu").string()) +
                                   " --compression gzip",
                               dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("lz4"), std::string::npos);
}
