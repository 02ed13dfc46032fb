#include "distributed/distributed_validity.h"

#include <vector>

#include <gtest/gtest.h>
#include <mpi.h>

#include "mpi_ranks.h"

#include "core/shell/prism_split.h"
#include "core/mesh/procedural_meshes.h"
#include "core/generation/shell_generation.h"
#include "core/validity/shell_intersections.h"
#include "distributed/mesh_partition.h"

namespace shellmaps {
namespace {

using test::comm_rank;
using test::comm_size;

// This rank's part of a serial shell, laid out as the distributed generator lays out its
// output (vertices in ascending global id, the piece's own prisms).
DistributedValidity validity_of_part(const TriMesh& mesh, const Shell& whole, const std::vector<int>& part) {
  const MeshPiece piece = extract_piece(mesh, part, comm_rank());
  const int n = piece.mesh.num_vertices(), k = whole.layers;
  Shell s;
  s.base_vertices = n;
  s.base_faces = piece.mesh.num_faces();
  s.layers = k;
  s.X.resize(static_cast<Eigen::Index>(k + 1) * n, 3);
  for (int l = 0; l <= k; ++l)
    for (int v = 0; v < n; ++v)
      s.X.row(static_cast<Eigen::Index>(l) * n + v) = whole.X.row(static_cast<Eigen::Index>(l) * mesh.num_vertices() + piece.global_ids[v]);
  s.T = split_prisms(piece.mesh.F, n, k, &s.prism_id, &s.layer);
  std::vector<long long> fgid(piece.faces.begin(), piece.faces.end());
  return distributed_shell_validity(MPI_COMM_WORLD, s, piece.mesh.F, piece.global_ids, fgid, mesh.num_faces());
}

Shell normal_shell(const TriMesh& mesh, double h, int layers) {
  ShellOptions o;
  o.method = OffsetMethod::Normal;
  o.height = h;
  o.height_is_fraction = false;
  o.layers = layers;
  const ShellResult r = generate_shell(mesh, o);
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  return r.shell;
}

// The walls of a U-channel narrower than 2h cross; with the walls on different ranks
// (split at x = 0) the crossings are pairs across the partition, and the summed counts
// equal the serial detection's.
TEST(DistributedValidity, FindsIntersectionsPlantedAcrossThePartition) {
  const TriMesh mesh = make_u_channel(0.1, 0.5, 0.5, 6, 6, 6);
  const Shell whole = normal_shell(mesh, 0.08, 2);
  const ShellIntersections serial = detect_shell_intersections(whole);
  ASSERT_TRUE(serial.status.ok());
  ASSERT_GT(serial.offset_self_intersections(), 0);
  std::vector<int> part(static_cast<size_t>(mesh.num_faces()), 0);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const double x = mesh.V(mesh.F(f, 0), 0) + mesh.V(mesh.F(f, 1), 0) + mesh.V(mesh.F(f, 2), 0);
    part[f] = comm_size() > 1 && x > 0 ? 1 : 0;
  }
  const DistributedValidity d = validity_of_part(mesh, whole, part);
  ASSERT_TRUE(d.status.ok()) << d.status.message;
  EXPECT_EQ(d.offset_self_intersections, serial.offset_self_intersections());
  EXPECT_EQ(d.offset_base_intersections, serial.offset_base_intersections());
  EXPECT_EQ(d.inverted, serial.num_inverted_tets());
  EXPECT_EQ(d.degenerate, static_cast<long long>(serial.degenerate_faces.size()));
  if (comm_size() > 1) {
    EXPECT_GT(d.cross_rank_pairs, 0);
    EXPECT_GT(d.prisms_sent, 0);
  } else {
    EXPECT_EQ(d.cross_rank_pairs, 0);
  }
}

// A valid shell stays valid in pieces: no pair is invented at the piece boundaries, where
// neighbouring faces of different ranks share vertices.
TEST(DistributedValidity, AValidShellHasNoFindingsOnAnyRank) {
  const TriMesh mesh = make_icosphere(3);
  const Shell whole = normal_shell(mesh, 0.05, 1);
  ASSERT_TRUE(detect_shell_intersections(whole).valid());
  const DistributedValidity d = validity_of_part(mesh, whole, slab_partition(mesh, comm_size()));
  ASSERT_TRUE(d.status.ok()) << d.status.message;
  EXPECT_TRUE(d.valid());
  if (comm_size() > 1) {
    EXPECT_GT(d.prisms_sent, 0);
  }
}

}  // namespace
}  // namespace shellmaps
