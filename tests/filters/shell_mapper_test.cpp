// Tests for filters/vtkShellMapper: on a planar unit patch (normal offset, UVs = x, y, so the
// shell map is the identity in x, y and w = z) a flat tile lands on its plane, point data is
// interpolated (a linear field stays linear), cell data follows its cells (areas add up per
// tile face), outside points are flagged and counted, the inverse undoes the forward map,
// a grid input is copied per tile, and bad input fails with a message.
#include "filters/vtkShellMapper.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include <Eigen/Geometry>

#include "core/mesh/procedural_meshes.h"
#include "core/generation/shell_generation.h"
#include "filters/shell_grid.h"
#include "readers/trimesh_polydata.h"
#include "support/two_chart_patch.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

using namespace shellmaps;

namespace {

struct PlaneShell {
  vtkSmartPointer<vtkUnstructuredGrid> grid;
  double h = 0;  // shell height = texture height H (sigma = 1 on the unit patch)
};

PlaneShell plane_shell() {
  ShellOptions o;
  o.method = OffsetMethod::Normal;
  o.height = 0.1;
  o.texture = TextureSpaceKind::UV;
  const ShellResult r = generate_shell(make_planar_patch(6, 6), o);
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  return {shell_to_grid(r.shell, {"normal", "uv"}), r.height};
}

// A flat cells x cells tile at height z (tile units) with point array Linear = 2x + 3y and cell
// array FaceId.
vtkSmartPointer<vtkPolyData> flat_tile(double z, int cells = 4) {
  TriMesh m = make_planar_patch(cells, cells);
  m.V.col(2).setConstant(z);
  m.UV.resize(0, 6);
  vtkSmartPointer<vtkPolyData> pd = trimesh_to_polydata(m);
  vtkNew<vtkDoubleArray> lin;
  lin->SetName("Linear");
  lin->SetNumberOfTuples(pd->GetNumberOfPoints());
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i) lin->SetValue(i, 2 * m.V(i, 0) + 3 * m.V(i, 1));
  pd->GetPointData()->AddArray(lin);
  vtkNew<vtkIntArray> face;
  face->SetName("FaceId");
  face->SetNumberOfTuples(pd->GetNumberOfCells());
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c) face->SetValue(c, static_cast<int>(c));
  pd->GetCellData()->AddArray(face);
  return pd;
}

// The unit patch cut in UV at x = 0.5, its right half moved by +0.2 in u: two charts with a gap
// u in (0.5, 0.7) between them; normal offset, so each chart's map is an isometry.
ShellResult shifted_halves_shell() {
  ShellOptions o;
  o.method = OffsetMethod::Normal;
  o.height = 0.1;
  o.texture = TextureSpaceKind::UV;
  return generate_shell(test::two_chart_patch(6, 0.0, {0.2, 0.0}, false), o);
}

double field(vtkDataObject* d, const char* name) {
  vtkDataArray* a = d->GetFieldData()->GetArray(name);
  EXPECT_NE(a, nullptr) << name;
  return a ? a->GetTuple1(0) : NAN;
}

double area(vtkPolyData* pd, vtkIdType c) {
  vtkIdType n;
  const vtkIdType* ids;
  pd->GetCellPoints(c, n, ids);
  Eigen::Vector3d p[3];
  for (int k = 0; k < 3; ++k) pd->GetPoint(ids[k], p[k].data());
  return 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
}

TEST(ShellMapper, FlatTilePlacedOnceLandsOnItsPlaneWithItsData) {
  const PlaneShell s = plane_shell();
  vtkSmartPointer<vtkPolyData> tile = flat_tile(0.3);
  vtkNew<vtkShellMapper> f;
  f->SetInputData(0, s.grid);
  f->SetInputData(1, tile);
  f->SetEdgeTolerance(0.05);
  f->Update();
  ASSERT_EQ(f->GetLastErrorMessage(), "");
  auto* out = vtkPolyData::SafeDownCast(f->GetOutputDataObject(0));
  ASSERT_NE(out, nullptr);
  EXPECT_GT(out->GetNumberOfPoints(), tile->GetNumberOfPoints());  // subdivided
  EXPECT_EQ(field(out, "OutsidePoints"), 0);
  EXPECT_EQ(field(out, "MappedPoints"), out->GetNumberOfPoints());
  EXPECT_EQ(field(out, "TileCopies"), 1);
  vtkDataArray* lin = out->GetPointData()->GetArray("Linear");
  ASSERT_NE(lin, nullptr);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i) {
    double p[3];
    out->GetPoint(i, p);
    EXPECT_NEAR(p[2], 0.3 * s.h, 1e-12);
    EXPECT_NEAR(lin->GetTuple1(i), 2 * p[0] + 3 * p[1], 1e-12);
  }
  // Edges no longer than the tolerance (the map is the identity in x, y here).
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c) {
    vtkIdType n;
    const vtkIdType* ids;
    out->GetCellPoints(c, n, ids);
    ASSERT_EQ(n, 3);
    for (int k = 0; k < 3; ++k) {
      double a[3], b[3];
      out->GetPoint(ids[k], a);
      out->GetPoint(ids[(k + 1) % 3], b);
      EXPECT_LE(std::hypot(a[0] - b[0], a[1] - b[1]), 0.05 + 1e-12);
    }
  }
  // Cell data follows: the mapped areas per FaceId add up to the tile face's area.
  vtkDataArray* face = out->GetCellData()->GetArray("FaceId");
  ASSERT_NE(face, nullptr);
  std::map<int, double> sum;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c) sum[static_cast<int>(face->GetTuple1(c))] += area(out, c);
  ASSERT_EQ(sum.size(), static_cast<size_t>(tile->GetNumberOfCells()));
  for (const auto& [id, a] : sum) EXPECT_NEAR(a, area(tile, id), 1e-12) << "face " << id;
}

TEST(ShellMapper, TilingFlagsAndCountsOutsidePoints) {
  const PlaneShell s = plane_shell();
  vtkNew<vtkShellMapper> f;
  f->SetInputData(0, s.grid);
  f->SetInputData(1, flat_tile(0.5));
  f->SetTileSize(0.3);  // 4 x 4 copies reach u, v = 1.2: a part lies outside the shell
  f->SubdivideEdgesOff();
  f->Update();
  auto* out = vtkPolyData::SafeDownCast(f->GetOutputDataObject(0));
  ASSERT_NE(out, nullptr);
  EXPECT_EQ(field(out, "TileCopies"), 16);
  EXPECT_EQ(out->GetNumberOfPoints(), 16 * 25);
  vtkDataArray* outside = out->GetPointData()->GetArray("Outside");
  vtkDataArray* tet = out->GetPointData()->GetArray("TetId");
  ASSERT_TRUE(outside && tet);
  // Outside points keep their texture position; the map is the identity in x, y: beyond the unit
  // square <=> outside.
  long long expected = 0, flagged = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i) {
    double p[3];
    out->GetPoint(i, p);
    const bool beyond = p[0] > 1 + 1e-9 || p[1] > 1 + 1e-9;
    expected += beyond;
    flagged += outside->GetTuple1(i) != 0;
    EXPECT_EQ(outside->GetTuple1(i) != 0, beyond) << "point " << i;
    EXPECT_EQ(tet->GetTuple1(i) < 0, beyond);
  }
  EXPECT_GT(expected, 0);
  EXPECT_EQ(field(out, "OutsidePoints"), flagged);
  EXPECT_EQ(field(out, "MappedPoints"), out->GetNumberOfPoints() - flagged);
}

TEST(ShellMapper, TrianglesSpanningTwoChartsAreFlagged) {
  // The unit patch cut in UV at x = 0.5, its right half moved by +0.2 in u: two charts with a
  // gap u in (0.5, 0.7) between them. One copy of a flat 3 x 3 tile over u in [0, 1.2],
  // v in [0, 1.2] (corners at multiples of 0.4, none in the gap): a triangle is flagged exactly
  // when a corner is beyond the charts (v = 1.2) or its corners are in different charts.
  const ShellResult r = shifted_halves_shell();
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  vtkNew<vtkShellMapper> f;
  f->SetInputData(0, shell_to_grid(r.shell, {"normal", "uv"}));
  vtkSmartPointer<vtkPolyData> tile = flat_tile(0.5, 3);
  f->SetInputData(1, tile);
  f->SetTileSize(1.2);
  f->SubdivideEdgesOff();
  f->CrossSeamsOff();  // the plain map: torn triangles flagged
  f->Update();
  auto* out = vtkPolyData::SafeDownCast(f->GetOutputDataObject(0));
  ASSERT_NE(out, nullptr);
  ASSERT_EQ(field(out, "TileCopies"), 1);
  ASSERT_EQ(out->GetNumberOfPoints(), tile->GetNumberOfPoints());
  vtkDataArray* spans = out->GetCellData()->GetArray("SpansCharts");
  ASSERT_NE(spans, nullptr);
  ASSERT_EQ(spans->GetNumberOfTuples(), out->GetNumberOfCells());
  auto chart_of = [&](vtkIdType i) {  // from the tile point's texture position
    double p[3];
    tile->GetPoint(i, p);
    const double u = 1.2 * p[0], v = 1.2 * p[1];
    if (v > 1 + 1e-9) return -1;
    if (u <= 0.5 + 1e-9) return 0;
    if (u >= 0.7 - 1e-9 && u <= 1.2 + 1e-9) return 1;
    return -1;
  };
  int flagged = 0, kept = 0, across = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c) {
    vtkIdType n;
    const vtkIdType* ids;
    out->GetCellPoints(c, n, ids);
    const int a = chart_of(ids[0]), b = chart_of(ids[1]), d = chart_of(ids[2]);
    const bool expected = a < 0 || b < 0 || d < 0 || a != b || b != d;
    EXPECT_EQ(spans->GetTuple1(c) != 0, expected) << "triangle " << c;
    (expected ? flagged : kept)++;
    across += a >= 0 && b >= 0 && d >= 0 && (a != b || b != d);
  }
  EXPECT_GT(across, 0);  // flagged with every corner mapped
  EXPECT_GT(flagged, 0);
  EXPECT_GT(kept, 0);
}

TEST(ShellMapper, AcrossSeamsTheTriangleStaysWholeAndIsometric) {
  // The same two charts as above (right half shifted by +0.2 in u). With CrossSeams (the
  // default) every triangle is mapped whole, those in the gap too, and since the map is an
  // isometry of each chart, every mapped triangle keeps its texture-space edge lengths.
  const ShellResult r = shifted_halves_shell();
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  vtkNew<vtkShellMapper> f;
  f->SetInputData(0, shell_to_grid(r.shell, {"normal", "uv"}));
  vtkSmartPointer<vtkPolyData> tile = flat_tile(0.5, 12);
  f->SetInputData(1, tile);  // once over the domain u in [0, 1.2], v in [0, 1]: u = 1.2 x, v = y
  f->SubdivideEdgesOff();
  f->Update();
  ASSERT_EQ(f->GetLastErrorMessage(), "");
  auto* out = vtkPolyData::SafeDownCast(f->GetOutputDataObject(0));
  ASSERT_NE(out, nullptr);
  EXPECT_GT(field(out, "TornTrianglesBefore"), 0);
  EXPECT_EQ(field(out, "TornTriangles"), 0);
  EXPECT_GT(field(out, "SeamCrossings"), 0);
  vtkDataArray* spans = out->GetCellData()->GetArray("SpansCharts");
  vtkDataArray* linear = out->GetPointData()->GetArray("Linear");
  ASSERT_TRUE(spans && linear);
  int whole = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c) {
    ASSERT_EQ(spans->GetTuple1(c), 0) << "triangle " << c;
    ++whole;
    vtkIdType n;
    const vtkIdType* ids;
    out->GetCellPoints(c, n, ids);
    for (int k = 0; k < 3; ++k) {
      double a[3], b[3], ta[3], tb[3];
      out->GetPoint(ids[k], a);
      out->GetPoint(ids[(k + 1) % 3], b);
      // Linear = 2x + 3y of the tile point: recover its tile (x, y) through the copied Linear
      // and the mapped y (v = y, u = x - 0.2 on the right chart, both isometric).
      ta[2] = tb[2] = 0;
      ta[0] = linear->GetTuple1(ids[k]);
      tb[0] = linear->GetTuple1(ids[(k + 1) % 3]);
      EXPECT_NEAR(a[2], 0.5 * r.height, 1e-12);  // H = h: the shift keeps areas
      const double dx = 1.2 * ((ta[0] - 3 * a[1]) - (tb[0] - 3 * b[1])) / 2;  // texture u difference
      const double dy = a[1] - b[1];
      EXPECT_NEAR(std::hypot(a[0] - b[0], a[1] - b[1]), std::hypot(dx, dy), 1e-9) << "triangle " << c;
    }
  }
  EXPECT_EQ(whole, out->GetNumberOfCells());
  EXPECT_EQ(field(out, "OutsideTriangles"), 0);
}

TEST(ShellMapper, FitBoxEqualsTheHandNormalizedTile) {
  const PlaneShell s = plane_shell();
  vtkSmartPointer<vtkPolyData> unit = flat_tile(0.3);
  // Give the unit tile some relief, w = 0.2 + 0.6 x y, then a scaled and shifted copy.
  vtkNew<vtkPolyData> scaled;
  scaled->DeepCopy(unit);
  for (vtkIdType i = 0; i < unit->GetNumberOfPoints(); ++i) {
    double p[3];
    unit->GetPoint(i, p);
    p[2] = 0.2 + 0.6 * p[0] * p[1];
    unit->GetPoints()->SetPoint(i, p);
  }
  for (vtkIdType i = 0; i < unit->GetNumberOfPoints(); ++i) {
    double p[3];
    unit->GetPoint(i, p);
    const double z = (p[2] - 0.2) / 0.6;  // the hand-normalized tile spans w in [0.2, 0.8]
    scaled->GetPoints()->SetPoint(i, 40 * p[0] - 7, 3 * p[1] + 100, 5 * z);
    p[2] = z;
    unit->GetPoints()->SetPoint(i, p);
  }
  unit->Modified();
  vtkNew<vtkShellMapper> a, b;
  a->SetInputData(0, s.grid);
  a->SetInputData(1, unit);
  a->SetFit(0);
  a->SetTileSize(0.5);
  a->Update();
  b->SetInputData(0, s.grid);
  b->SetInputData(1, scaled);  // Fit box, the default
  b->SetTileSize(0.5);
  b->Update();
  auto* pa = vtkPolyData::SafeDownCast(a->GetOutputDataObject(0));
  auto* pb = vtkPolyData::SafeDownCast(b->GetOutputDataObject(0));
  ASSERT_TRUE(pa && pb);
  ASSERT_EQ(pa->GetNumberOfPoints(), pb->GetNumberOfPoints());
  ASSERT_EQ(pa->GetNumberOfCells(), pb->GetNumberOfCells());
  EXPECT_EQ(field(pb, "OutsidePoints"), 0);
  double worst = 0;
  for (vtkIdType i = 0; i < pa->GetNumberOfPoints(); ++i) {
    double p[3], q[3];
    pa->GetPoint(i, p);
    pb->GetPoint(i, q);
    worst = std::max({worst, std::abs(p[0] - q[0]), std::abs(p[1] - q[1]), std::abs(p[2] - q[2])});
  }
  EXPECT_LT(worst, 1e-12);
  // Fit none on the scaled tile places nothing in the shell: a failure that says why.
  vtkNew<vtkShellMapper> c;
  c->SetInputData(0, s.grid);
  c->SetInputData(1, scaled);
  c->SetFit(0);
  c->GlobalWarningDisplayOff();
  c->Update();
  c->GlobalWarningDisplayOn();
  EXPECT_NE(c->GetLastErrorMessage().find("unit box"), std::string::npos) << c->GetLastErrorMessage();
}

TEST(ShellMapper, NothingToMapFailsAndSaysWhy) {
  // An intrinsic texture space has no shared domain to lay a tile over.
  ShellOptions o;
  o.method = OffsetMethod::Normal;
  o.height = 0.1;
  o.texture = TextureSpaceKind::Intrinsic;
  const ShellResult r = generate_shell(make_planar_patch(3, 3), o);
  ASSERT_TRUE(r.status.ok());
  vtkNew<vtkShellMapper> f;
  f->SetInputData(0, shell_to_grid(r.shell, {"normal", "intrinsic"}));
  f->SetInputData(1, flat_tile(0.5));
  f->GlobalWarningDisplayOff();
  f->Update();
  f->GlobalWarningDisplayOn();
  EXPECT_NE(f->GetLastErrorMessage().find("intrinsic"), std::string::npos) << f->GetLastErrorMessage();
  // Inverse with geometry far from the shell (a tile in tile units moved away).
  const PlaneShell s = plane_shell();
  vtkSmartPointer<vtkPolyData> far = flat_tile(5.0);
  vtkNew<vtkShellMapper> g;
  g->SetInputData(0, s.grid);
  g->SetInputData(1, far);
  g->InverseOn();
  g->GlobalWarningDisplayOff();
  g->Update();
  g->GlobalWarningDisplayOn();
  EXPECT_NE(g->GetLastErrorMessage().find("none of its"), std::string::npos) << g->GetLastErrorMessage();
}

TEST(ShellMapper, InverseUndoesTheForwardMap) {
  const PlaneShell s = plane_shell();
  vtkNew<vtkShellMapper> fwd;
  fwd->SetInputData(0, s.grid);
  fwd->SetInputData(1, flat_tile(0.7));
  fwd->SetTileSize(0.5);
  fwd->Update();
  vtkNew<vtkShellMapper> inv;
  inv->SetInputData(0, s.grid);
  inv->SetInputConnection(1, fwd->GetOutputPort());
  inv->InverseOn();
  inv->Update();
  auto* a = vtkPolyData::SafeDownCast(fwd->GetOutputDataObject(0));
  auto* b = vtkPolyData::SafeDownCast(inv->GetOutputDataObject(0));
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  EXPECT_EQ(b->GetNumberOfCells(), a->GetNumberOfCells());
  EXPECT_EQ(field(b, "OutsidePoints"), 0);
  for (vtkIdType i = 0; i < b->GetNumberOfPoints(); ++i) {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    EXPECT_NEAR(q[2], 0.7 * s.h, 1e-12);  // w = 0.7 H and H = h on the unit patch
    EXPECT_NEAR(q[0], p[0], 1e-12);
    EXPECT_NEAR(q[1], p[1], 1e-12);
  }
  EXPECT_NE(b->GetPointData()->GetArray("Linear"), nullptr);  // point data kept
}

TEST(ShellMapper, GridInputIsCopiedPerTile) {
  const PlaneShell s = plane_shell();
  vtkNew<vtkUnstructuredGrid> tet;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->InsertNextPoint(0.1, 0.1, 0.1);
  pts->InsertNextPoint(0.9, 0.1, 0.1);
  pts->InsertNextPoint(0.1, 0.9, 0.1);
  pts->InsertNextPoint(0.1, 0.1, 0.9);
  tet->SetPoints(pts);
  const vtkIdType ids[4] = {0, 1, 2, 3};
  tet->InsertNextCell(VTK_TETRA, 4, ids);
  vtkNew<vtkShellMapper> f;
  f->SetInputData(0, s.grid);
  f->SetInputData(1, tet);
  f->SetTileSize(0.5);
  f->SetFit(0);  // the tet as it is, in [0.1, 0.9]^3
  f->Update();
  auto* out = vtkUnstructuredGrid::SafeDownCast(f->GetOutputDataObject(0));
  ASSERT_NE(out, nullptr);
  EXPECT_EQ(out->GetNumberOfCells(), 4);
  EXPECT_EQ(out->GetNumberOfPoints(), 16);
  EXPECT_EQ(field(out, "OutsidePoints"), 0);
  for (vtkIdType c = 0; c < 4; ++c) EXPECT_EQ(out->GetCellType(c), VTK_TETRA);
  double p[3];
  out->GetPoint(3, p);  // copy 0, apex: (0.05, 0.05, 0.9 h)
  EXPECT_NEAR(p[0], 0.05, 1e-12);
  EXPECT_NEAR(p[2], 0.9 * s.h, 1e-12);
}

TEST(ShellMapper, BadInputFailsWithAMessage) {
  const PlaneShell s = plane_shell();
  vtkNew<vtkUnstructuredGrid> not_a_shell;
  not_a_shell->ShallowCopy(s.grid);
  not_a_shell->GetCellData()->RemoveArray("TextureCorners");
  vtkNew<vtkShellMapper> f;
  f->SetInputData(0, not_a_shell);
  f->SetInputData(1, flat_tile(0.5));
  f->GlobalWarningDisplayOff();
  f->Update();
  f->GlobalWarningDisplayOn();
  EXPECT_NE(f->GetLastErrorMessage().find("TextureCorners"), std::string::npos) << f->GetLastErrorMessage();
  // A tile size that needs millions of copies.
  vtkNew<vtkShellMapper> g;
  g->SetInputData(0, s.grid);
  g->SetInputData(1, flat_tile(0.5));
  g->SetTileSize(1e-5);
  g->GlobalWarningDisplayOff();
  g->Update();
  g->GlobalWarningDisplayOn();
  EXPECT_NE(g->GetLastErrorMessage().find("copies"), std::string::npos) << g->GetLastErrorMessage();
}

}  // namespace
