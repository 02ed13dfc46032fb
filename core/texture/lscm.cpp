#include "core/texture/lscm.h"

#include <Eigen/Geometry>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/mesh/mesh_checks.h"

namespace shellmaps {

namespace {

Status not_a_disk(const std::string& why) {
  return Status::Error(StatusCode::InvalidMesh, "LSCM needs a disk-shaped mesh: " + why);
}

}  // namespace

LSCMResult lscm(const TriMesh& mesh) {
  LSCMResult res;
  const int n = mesh.num_vertices(), F = mesh.num_faces();
  if (F == 0) {
    res.status = not_a_disk("the mesh has no faces");
    return res;
  }
  const MeshReport rep = check_mesh(mesh);
  if (!rep.out_of_range_faces.empty()) {
    res.status = not_a_disk("face " + std::to_string(rep.out_of_range_faces[0]) + " has an out-of-range vertex index");
    res.status.at_face(rep.out_of_range_faces[0]);
    return res;
  }
  if (!rep.manifold()) {
    if (!rep.non_manifold_edges.empty()) {
      const auto e = rep.non_manifold_edges[0];
      res.status = not_a_disk("edge (" + std::to_string(e[0]) + ", " + std::to_string(e[1]) +
                              ") is shared by more than 2 faces (non-manifold)");
      res.status.at_edge(e[0], e[1]);
    } else {
      res.status = not_a_disk("vertex " + std::to_string(rep.non_manifold_vertices[0]) + " is non-manifold");
      res.status.at_vertex(rep.non_manifold_vertices[0]);
    }
    return res;
  }
  if (!rep.oriented) {
    const auto e = rep.inconsistent_edges.empty() ? std::array<int, 2>{-1, -1} : rep.inconsistent_edges[0];
    res.status = not_a_disk("the faces are not consistently oriented (edge (" + std::to_string(e[0]) + ", " +
                            std::to_string(e[1]) + "))");
    res.status.at_edge(e[0], e[1]);
    return res;
  }
  if (rep.components != 1) {
    res.status = not_a_disk("it has " + std::to_string(rep.components) + " connected components, not 1");
    return res;
  }
  if (rep.boundary_loops != 1) {
    res.status = not_a_disk(rep.boundary_loops == 0 ? std::string("it is closed (no boundary loop); cut it open first")
                                                    : "it has " + std::to_string(rep.boundary_loops) +
                                                          " boundary loops, not 1");
    return res;
  }
  if (rep.genus != 0) {
    res.status = not_a_disk("it has genus " + std::to_string(rep.genus) + ", not 0");
    return res;
  }

  // Boundary vertices (endpoints of directed edges without their reverse).
  std::map<std::pair<int, int>, int> directed;
  for (int f = 0; f < F; ++f)
    for (int c = 0; c < 3; ++c) directed[{mesh.F(f, c), mesh.F(f, (c + 1) % 3)}] = f;
  std::vector<int> bnd;
  for (const auto& kv : directed)
    if (!directed.count({kv.first.second, kv.first.first})) bnd.push_back(kv.first.first);
  std::sort(bnd.begin(), bnd.end());
  bnd.erase(std::unique(bnd.begin(), bnd.end()), bnd.end());
  // Pins: two sweeps of "farthest boundary vertex" (3D distance).
  auto farthest = [&](int from) {
    int best = bnd[0];
    double bd = -1;
    for (int b : bnd) {
      const double d = (mesh.V.row(b) - mesh.V.row(from)).squaredNorm();
      if (d > bd) {
        bd = d;
        best = b;
      }
    }
    return best;
  };
  const int p0 = farthest(bnd[0]), p1 = farthest(p0);
  const double dist = (mesh.V.row(p1) - mesh.V.row(p0)).norm();
  if (!(dist > 0)) {
    res.status = not_a_disk("its boundary vertices all coincide");
    return res;
  }
  res.pinned = {p0, p1};

  // Unknown index per (vertex, u|v); pinned and unreferenced vertices are fixed.
  std::vector<char> used(n, 0);
  for (int f = 0; f < F; ++f)
    for (int c = 0; c < 3; ++c) used[mesh.F(f, c)] = 1;
  Eigen::VectorXd fixed_val = Eigen::VectorXd::Zero(2 * n);
  fixed_val[2 * p1] = dist;
  std::vector<int> col(2 * n, -1);
  int m = 0;
  for (int i = 0; i < n; ++i)
    if (used[i] && i != p0 && i != p1) {
      col[2 * i] = m++;
      col[2 * i + 1] = m++;
    }

  // Two residual rows per face: sqrt(A) (R90 grad u - grad v), with grad phi_j = R90 e_j / (2A),
  // e_j the opposite edge (counter-clockwise) in the face's own 2D frame.
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(12 * F);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(2 * F);
  for (int f = 0; f < F; ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    const Eigen::Vector3d ab = b - a, ac = c - a;
    const double lab = ab.norm();
    const Eigen::Vector3d nrm = ab.cross(ac);
    const double twice_area = nrm.norm();
    if (!(lab > 0) || !(twice_area > 0)) continue;  // a zero-area face carries no energy
    const Eigen::Vector3d e1 = ab / lab, e2 = nrm.normalized().cross(e1);
    const double x[3][2] = {{0, 0}, {lab, 0}, {ac.dot(e1), ac.dot(e2)}};
    const double w = std::sqrt(0.5 * twice_area);
    for (int j = 0; j < 3; ++j) {
      const double* p = x[(j + 1) % 3];
      const double* q = x[(j + 2) % 3];
      // R90 (q - p) / (2A): R90 (x, y) = (-y, x).
      const double gx = -(q[1] - p[1]) / twice_area, gy = (q[0] - p[0]) / twice_area;
      const int vi = mesh.F(f, j);
      // Row 2f: x of R90 grad u - grad v = -gy u - gx v; row 2f+1: gx u - gy v.
      const double cu[2] = {-gy * w, gx * w}, cv[2] = {-gx * w, -gy * w};
      for (int r = 0; r < 2; ++r) {
        if (col[2 * vi] >= 0) trip.emplace_back(2 * f + r, col[2 * vi], cu[r]);
        else rhs[2 * f + r] -= cu[r] * fixed_val[2 * vi];
        if (col[2 * vi + 1] >= 0) trip.emplace_back(2 * f + r, col[2 * vi + 1], cv[r]);
        else rhs[2 * f + r] -= cv[r] * fixed_val[2 * vi + 1];
      }
    }
  }
  Eigen::VectorXd sol = Eigen::VectorXd::Zero(m);
  if (m > 0) {
    Eigen::SparseMatrix<double> M(2 * F, m);
    M.setFromTriplets(trip.begin(), trip.end());
    const Eigen::SparseMatrix<double> N = M.transpose() * M;  // normal equations (SPD with 2 pins)
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(N);
    if (solver.info() != Eigen::Success) {
      res.status = Status::Error(StatusCode::NumericalFailure, "LSCM: the normal equations could not be factored");
      return res;
    }
    sol = solver.solve(M.transpose() * rhs);
    if (solver.info() != Eigen::Success || !sol.allFinite()) {
      res.status = Status::Error(StatusCode::NumericalFailure, "LSCM: the solve failed");
      return res;
    }
  }
  res.vertex_uv.setZero(n, 2);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < 2; ++d) res.vertex_uv(i, d) = col[2 * i + d] >= 0 ? sol[col[2 * i + d]] : fixed_val[2 * i + d];

  // Orient the chart: a positive total UV area (flip v otherwise, which keeps the pins).
  auto signed_area = [&](int f) {
    const Eigen::RowVector2d a = res.vertex_uv.row(mesh.F(f, 0)), b = res.vertex_uv.row(mesh.F(f, 1)),
                             c = res.vertex_uv.row(mesh.F(f, 2));
    return 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
  };
  double total = 0;
  for (int f = 0; f < F; ++f) total += signed_area(f);
  if (total < 0) res.vertex_uv.col(1) *= -1.0;
  res.uv.resize(F, 6);
  for (int f = 0; f < F; ++f) {
    for (int c = 0; c < 3; ++c) {
      res.uv(f, 2 * c) = res.vertex_uv(mesh.F(f, c), 0);
      res.uv(f, 2 * c + 1) = res.vertex_uv(mesh.F(f, c), 1);
    }
    if (signed_area(f) < 0) ++res.flipped_faces;
  }
  return res;
}

}  // namespace shellmaps
