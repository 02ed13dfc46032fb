#pragma once
// Paths the tests use: the shared real meshes (optional), a scratch folder.
#include <cstdlib>
#include <filesystem>
#include <string>

namespace shellmaps::test {

// Path of a mesh in ../shared/data/meshes, or "" when the folder is absent (then GTEST_SKIP).
inline std::string shared_mesh(const std::string& name) {
  std::filesystem::path p = std::filesystem::path(SHELLMAPS_SHARED_MESHES) / name;
  return std::filesystem::exists(p) ? p.string() : std::string();
}

// A fresh scratch folder for one test.
inline std::filesystem::path scratch_dir(const std::string& test_name) {
  const char* env = std::getenv("SHELLMAPS_TEST_TMP");
  std::filesystem::path root = env ? env : std::filesystem::temp_directory_path() / "shellmaps_tests";
  std::filesystem::path dir = root / test_name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace shellmaps::test
