#include "distributed/mesh_partition.h"

#include <algorithm>
#include <numeric>

namespace shellmaps {

std::vector<int> slab_partition(const TriMesh& mesh, int parts) {
  const int nf = mesh.num_faces();
  std::vector<int> part(static_cast<size_t>(nf), 0);
  if (parts <= 1 || nf == 0) return part;
  Eigen::Index axis = 0;
  (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).maxCoeff(&axis);
  std::vector<double> key(static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f)
    key[f] = mesh.V(mesh.F(f, 0), axis) + mesh.V(mesh.F(f, 1), axis) + mesh.V(mesh.F(f, 2), axis);
  std::vector<int> order(static_cast<size_t>(nf));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
  for (int j = 0; j < nf; ++j) part[order[j]] = static_cast<int>(static_cast<long long>(j) * parts / nf);
  return part;
}

MeshPiece extract_piece(const TriMesh& mesh, const std::vector<int>& part, int which) {
  MeshPiece p;
  std::vector<int> local(static_cast<size_t>(mesh.num_vertices()), -1);
  for (int f = 0; f < mesh.num_faces(); ++f)
    if (part[f] == which) {
      p.faces.push_back(f);
      for (int c = 0; c < 3; ++c) local[mesh.F(f, c)] = 0;
    }
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (local[v] == 0) {
      local[v] = static_cast<int>(p.global_ids.size());
      p.global_ids.push_back(v);
    }
  const int nv = static_cast<int>(p.global_ids.size()), nf = static_cast<int>(p.faces.size());
  p.mesh.V.resize(nv, 3);
  for (int v = 0; v < nv; ++v) p.mesh.V.row(v) = mesh.V.row(static_cast<Eigen::Index>(p.global_ids[v]));
  p.mesh.F.resize(nf, 3);
  for (int j = 0; j < nf; ++j)
    for (int c = 0; c < 3; ++c) p.mesh.F(j, c) = local[mesh.F(p.faces[j], c)];
  if (mesh.has_uv()) {
    p.mesh.UV.resize(nf, 6);
    for (int j = 0; j < nf; ++j) p.mesh.UV.row(j) = mesh.UV.row(p.faces[j]);
  }
  return p;
}

}  // namespace shellmaps
