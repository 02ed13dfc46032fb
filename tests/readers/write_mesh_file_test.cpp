// write_mesh_file: a refused write (missing folder, unknown format, face index out of
// range) names the cause and leaves no file; a written file reads back as it was.
#include "readers/write_mesh_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/mesh/procedural_meshes.h"
#include "readers/read_mesh.h"
#include "support/test_paths.h"

namespace shellmaps {
namespace {

namespace fs = std::filesystem;

TEST(write_mesh_file, RefusesBeforeWritingAndLeavesNothingBehind) {
  const fs::path dir = test::scratch_dir("write_mesh_file_fail");
  const TriMesh sphere = make_icosphere(0);
  EXPECT_FALSE(write_mesh_file((dir / "no_folder" / "a.obj").string(), sphere).ok());
  EXPECT_FALSE(write_mesh_file((dir / "a.xyz").string(), sphere).ok());  // no such format
  TriMesh bad = sphere;
  bad.F(3, 1) = 99;
  const Status s = write_mesh_file((dir / "bad.obj").string(), bad);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message.find("face 3"), std::string::npos) << s.message;
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(write_mesh_file, FormatArgumentOverridesTheExtension) {
  // OutputFiles writes into temporaries whose names need not end in the format's extension.
  const fs::path dir = test::scratch_dir("write_mesh_file_format");
  const TriMesh sphere = make_icosphere(1);
  const std::string tmp = (dir / "sphere.obj.part").string();
  ASSERT_TRUE(write_mesh_file(tmp, sphere, ".off").ok());
  const std::string off = (dir / "sphere.off").string();
  fs::rename(tmp, off);
  TriMesh back;
  ASSERT_TRUE(read_mesh(off, back).ok());
  EXPECT_TRUE(back.F == sphere.F);
  EXPECT_TRUE(back.V == sphere.V);
}

}  // namespace
}  // namespace shellmaps
