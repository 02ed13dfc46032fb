// A base that crosses itself near a refusal is named: the crossing pair, and the fan that winds
// twice (spec §10: no embedded fan winds twice around its vertex, so every lifted wound fan
// crosses itself and no method can build a valid shell on it).
#include "core/generation/base_crossing.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "core/generation/shell_generation.h"
#include "core/geometry/exact_predicates.h"
#include "core/mesh/procedural_meshes.h"

using namespace shellmaps;

namespace {

// Apex 0 at the origin, rim of m points at angles turns * 2 pi j / m, radius 1 + j / m, lifted
// along z by lift * j / m (a ramp: the second turn above the first).
TriMesh wound_fan(int m, int turns, double lift) {
  TriMesh mesh;
  mesh.V.resize(m + 1, 3);
  mesh.V.row(0) << 0, 0, 0;
  for (int j = 0; j < m; ++j) {
    const double a = turns * 2 * M_PI * j / m, r = 1 + double(j) / m;
    mesh.V.row(j + 1) << r * std::cos(a), r * std::sin(a), lift * j / m;
  }
  mesh.F.resize(m, 3);
  for (int j = 0; j < m; ++j) mesh.F.row(j) << 0, 1 + j, 1 + (j + 1) % m;
  return mesh;
}

// Faces a and b cross, by the exact predicate itself.
bool cross(const TriMesh& mesh, int a, int b) {
  auto points = [&](int f) {
    return std::array<Eigen::Vector3d, 3>{mesh.V.row(mesh.F(f, 0)).transpose(), mesh.V.row(mesh.F(f, 1)).transpose(),
                                          mesh.V.row(mesh.F(f, 2)).transpose()};
  };
  auto ids = [&](int f) { return std::array<int, 3>{mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)}; };
  return triangles_intersect_improperly(points(a), ids(a), points(b), ids(b));
}

int crossing_pairs(const TriMesh& mesh) {
  int count = 0;
  for (int a = 0; a < mesh.num_faces(); ++a)
    for (int b = a + 1; b < mesh.num_faces(); ++b) count += cross(mesh, a, b);
  return count;
}

}  // namespace

TEST(BaseCrossing, FindsTheCrossingOfAWoundFanAndNothingOnAnEmbeddedOne) {
  EXPECT_EQ(crossing_pairs(wound_fan(9, 1, 0.5)), 0);
  EXPECT_EQ(base_crossing_near(wound_fan(9, 1, 0.5), {0})[0], -1);
  for (double lift : {0.3, 1.0, 3.0}) {  // however far apart the turns, the closing face crosses
    const TriMesh mesh = wound_fan(16, 2, lift);
    ASSERT_GT(crossing_pairs(mesh), 0) << lift;
    const std::array<int, 2> c = base_crossing_near(mesh, {0});
    ASSERT_GE(c[0], 0);
    EXPECT_TRUE(cross(mesh, c[0], c[1]));
  }
}

TEST(BaseCrossing, EveryMethodNamesTheObstructionOfAFanWindingTwice) {
  const TriMesh mesh = wound_fan(16, 2, 1.0);
  for (OffsetMethod m : {OffsetMethod::Barrier, OffsetMethod::Poisson, OffsetMethod::Normal}) {
    SCOPED_TRACE(to_string(m));
    ShellOptions o;
    o.method = m;
    o.height = 0.05;
    o.prevent_intersections = true;
    o.texture = TextureSpaceKind::Intrinsic;
    const ShellResult r = generate_shell(mesh, o);
    ASSERT_FALSE(r.status.ok());
    EXPECT_EQ(r.status.code, StatusCode::InvalidMesh);
    EXPECT_NE(r.status.message.find("the base surface crosses itself there (faces "), std::string::npos)
        << r.status.message;
    EXPECT_NE(r.status.message.find("the fan of vertex 0 winds 2 times around it"), std::string::npos)
        << r.status.message;
    EXPECT_NE(r.status.message.find("shellmap repair --self-intersections"), std::string::npos) << r.status.message;
  }
}

TEST(BaseCrossing, OtherRefusalsAreLeftAlone) {
  const TriMesh sphere = make_icosphere(2, 1.0);
  Status s = Status::Error(StatusCode::InvalidMesh, "something").at_vertex(0);
  EXPECT_EQ(name_base_crossing(sphere, s).message, "something");
  s = Status::Error(StatusCode::InvalidArgument, "bad height").at_vertex(0);
  EXPECT_EQ(name_base_crossing(wound_fan(16, 2, 1.0), s).message, "bad height");
}

TEST(BaseCrossing, TwoConesTouchingAtAPointAreNamedAsTouching) {
  // Two closed cones, apex to apex at the origin, with the apex as two distinct vertices (as
  // repair leaves a split non-manifold vertex): every method refuses, naming the touch.
  TriMesh m;
  const int rim = 6;
  m.V.resize(2 * (rim + 2), 3);
  m.F.resize(4 * rim, 3);
  for (int s = 0; s < 2; ++s) {
    const int o = s * (rim + 2);
    const double z = s == 0 ? 1.0 : -1.0;
    m.V.row(o) << 0, 0, 0;          // apex
    m.V.row(o + 1) << 0, 0, 1.5 * z;  // cap centre
    for (int j = 0; j < rim; ++j)
      m.V.row(o + 2 + j) << std::cos(2 * M_PI * j / rim), std::sin(2 * M_PI * j / rim), z;
    for (int j = 0; j < rim; ++j) {
      const int a = o + 2 + j, b = o + 2 + (j + 1) % rim;
      if (s == 0) {
        m.F.row(2 * rim * s + 2 * j) << o, b, a;
        m.F.row(2 * rim * s + 2 * j + 1) << o + 1, a, b;
      } else {
        m.F.row(2 * rim * s + 2 * j) << o, a, b;
        m.F.row(2 * rim * s + 2 * j + 1) << o + 1, b, a;
      }
    }
  }
  ShellOptions o;
  o.method = OffsetMethod::Normal;
  o.height = 0.05;
  o.prevent_intersections = true;
  o.texture = TextureSpaceKind::Intrinsic;
  const ShellResult r = generate_shell(m, o);
  ASSERT_FALSE(r.status.ok());
  EXPECT_NE(r.status.message.find("the base surface touches itself there: vertices 0 and 8 are at the same point (0, 0, 0)"),
            std::string::npos)
      << r.status.message;
}

// Two closed parts that pass through each other: the refusal at a face far from where they
// cross (as the barrier's start meets one) still names a crossing pair, one the exact predicate
// confirms, and says how to repair it.
TEST(BaseCrossing, NamesACrossingAwayFromTheRefusalWhenAnotherPartPassesThrough) {
  const TriMesh a = make_icosphere(2), b = make_icosphere(2);
  TriMesh mesh;
  mesh.V.resize(a.num_vertices() + b.num_vertices(), 3);
  mesh.V << a.V, (b.V.rowwise() + Eigen::RowVector3d(1.0, 0.1, 0.05));
  mesh.F.resize(a.num_faces() + b.num_faces(), 3);
  mesh.F << a.F, (b.F.array() + a.num_vertices()).matrix();
  int far_face = 0;  // the face of the first sphere farthest from the second
  for (int f = 0; f < a.num_faces(); ++f)
    if (mesh.V(mesh.F(f, 0), 0) < mesh.V(mesh.F(far_face, 0), 0)) far_face = f;
  const Status refusal = Status::Error(StatusCode::InvalidMesh, "face stays invalid").at_face(far_face);
  ASSERT_EQ(base_crossing_near(mesh, {mesh.F(far_face, 0)})[0], -1);  // nothing crosses near it
  const std::array<int, 2> c = base_crossing_anywhere(mesh);
  ASSERT_GE(c[0], 0);
  EXPECT_TRUE(cross(mesh, c[0], c[1]));
  EXPECT_NE((c[0] < a.num_faces()), (c[1] < a.num_faces()));  // one face of each sphere
  const Status named = name_base_crossing(mesh, refusal);
  EXPECT_NE(named.message.find("the base surface crosses itself (faces " + std::to_string(c[0]) + " and " +
                               std::to_string(c[1])),
            std::string::npos)
      << named.message;
  EXPECT_NE(named.message.find("generate --repair"), std::string::npos);
  EXPECT_EQ(base_crossing_anywhere(a)[0], -1);  // one embedded sphere: nothing
}
