// vtkOBJMeshReader / vtkOFFMeshReader: shared points across UV seams (points == v lines),
// the CornerUV cell array, and a failed Update with a clear error on bad files.
#include "vtkOBJMeshReader.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "readers/trimesh_polydata.h"
#include "support/test_paths.h"
#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkOFFMeshReader.h"
#include "vtkPolyData.h"

namespace {

namespace fs = std::filesystem;

int count_lines_starting(const std::string& path, const std::string& prefix) {
  std::ifstream in(path);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) n += line.compare(0, prefix.size(), prefix) == 0;
  return n;
}

// A cube's 6 faces as quads, each with its own 4 vt: every edge is a UV seam.
std::string seam_cube(const fs::path& dir) {
  const std::string path = (dir / "cube.obj").string();
  std::ofstream out(path);
  for (int i = 0; i < 8; ++i) out << "v " << (i & 1) << " " << ((i >> 1) & 1) << " " << ((i >> 2) & 1) << "\n";
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (int f = 0; f < 6; ++f)
    out << "vt " << f << " 0\nvt " << f + 0.9 << " 0\nvt " << f + 0.9 << " 0.9\nvt " << f << " 0.9\n";
  for (int f = 0; f < 6; ++f) {
    out << "f";
    for (int c = 0; c < 4; ++c) out << " " << quads[f][c] + 1 << "/" << 4 * f + c + 1;
    out << "\n";
  }
  return path;
}

TEST(vtkOBJMeshReader, KeepsOnePointPerVLineAcrossSeams) {
  const fs::path dir = shellmaps::test::scratch_dir("obj_reader_cube");
  const std::string path = seam_cube(dir);
  vtkNew<vtkOBJMeshReader> r;
  r->SetFileName(path.c_str());
  r->Update();
  vtkPolyData* out = r->GetOutput();
  EXPECT_EQ(out->GetNumberOfPoints(), 8);
  EXPECT_EQ(out->GetNumberOfPolys(), 12);
  vtkDataArray* uv = out->GetCellData()->GetArray(shellmaps::arrays::CornerUV);
  ASSERT_NE(uv, nullptr);
  EXPECT_EQ(uv->GetNumberOfComponents(), 6);
  // Triangle 2 f is the first half of quad f: its corner 0 has u = f (integer part).
  for (int t = 0; t < 12; ++t) EXPECT_EQ(std::floor(uv->GetComponent(t, 0)), t / 2) << t;
  // VTK's own reader splits the points at the seams: the reason this reader exists.
  vtkNew<vtkOBJReader> vtk_reader;
  vtk_reader->SetFileName(path.c_str());
  vtk_reader->Update();
  EXPECT_GT(vtk_reader->GetOutput()->GetNumberOfPoints(), 8);
  // Back to the core mesh: shared vertices, per-corner UVs intact.
  shellmaps::TriMesh m;
  ASSERT_TRUE(shellmaps::polydata_to_trimesh(out, m).ok());
  EXPECT_EQ(m.num_vertices(), 8);
  ASSERT_TRUE(m.has_uv());
}

TEST(vtkOBJMeshReader, SpotHasAsManyPointsAsVLines) {
  const std::string spot = shellmaps::test::shared_mesh("spot_triangulated.obj");
  if (spot.empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  vtkNew<vtkOBJMeshReader> r;
  r->SetFileName(spot.c_str());
  r->Update();
  EXPECT_EQ(r->GetOutput()->GetNumberOfPoints(), count_lines_starting(spot, "v "));
  EXPECT_EQ(r->GetOutput()->GetNumberOfPolys(), count_lines_starting(spot, "f "));
  EXPECT_LT(count_lines_starting(spot, "v "), count_lines_starting(spot, "vt "));  // seams exist
  EXPECT_NE(r->GetOutput()->GetCellData()->GetArray(shellmaps::arrays::CornerUV), nullptr);
}

struct ErrorCatcher {
  std::string message;
  vtkNew<vtkCallbackCommand> cb;
  explicit ErrorCatcher(vtkObject* o) {
    cb->SetClientData(this);
    cb->SetCallback([](vtkObject*, unsigned long, void* self, void* data) {
      static_cast<ErrorCatcher*>(self)->message += static_cast<const char*>(data);
    });
    o->AddObserver(vtkCommand::ErrorEvent, cb);
  }
};

TEST(vtkOFFMeshReader, ReadsAndRejects) {
  const fs::path dir = shellmaps::test::scratch_dir("off_reader");
  const std::string good = (dir / "quad.off").string(), bad = (dir / "bad.off").string();
  std::ofstream(good) << "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
  std::ofstream(bad) << "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 4\n";
  vtkNew<vtkOFFMeshReader> r;
  r->SetFileName(good.c_str());
  r->Update();
  EXPECT_EQ(r->GetOutput()->GetNumberOfPoints(), 4);
  EXPECT_EQ(r->GetOutput()->GetNumberOfPolys(), 2);
  EXPECT_EQ(vtkOFFMeshReader::CanReadFile(good.c_str()), 1);
  EXPECT_EQ(vtkOFFMeshReader::CanReadFile((dir / "none.off").string().c_str()), 0);

  vtkNew<vtkOFFMeshReader> b;
  ErrorCatcher errors(b);
  b->SetFileName(bad.c_str());
  b->Update();
  EXPECT_NE(errors.message.find("line 7: face index 4 out of range (4 vertices)"), std::string::npos) << errors.message;
  EXPECT_EQ(b->GetOutput()->GetNumberOfPolys(), 0);

  vtkNew<vtkOBJMeshReader> missing;
  ErrorCatcher missing_errors(missing);
  missing->SetFileName((dir / "none.obj").string().c_str());
  missing->Update();
  EXPECT_NE(missing_errors.message.find("cannot open"), std::string::npos) << missing_errors.message;
}

}  // namespace
