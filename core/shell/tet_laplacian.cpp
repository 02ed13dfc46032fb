#include "core/shell/tet_laplacian.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/LU>

#include "core/shell/detached_prisms.h"
#include "core/base/parallel_for.h"
#include "core/shell/prism_split.h"
#include "core/mesh/vertex_normals.h"

namespace shellmaps {

bool tet_basis_gradients(const Eigen::Vector3d p[4], Eigen::Vector3d g[4], double& volume) {
  // Barycentric coordinates lambda_{1..3} = D^{-1} (x - p0) with D = [p1-p0, p2-p0, p3-p0]:
  // their gradients are the rows of D^{-1}, and lambda_0 = 1 - the others (spec §3.2).
  Eigen::Matrix3d D;
  D.col(0) = p[1] - p[0];
  D.col(1) = p[2] - p[0];
  D.col(2) = p[3] - p[0];
  const double det = D.determinant();
  if (!std::isfinite(det) || std::abs(det) <= 1e-300) return false;
  const Eigen::Matrix3d inv = D.inverse();
  g[1] = inv.row(0).transpose();
  g[2] = inv.row(1).transpose();
  g[3] = inv.row(2).transpose();
  g[0] = -(g[1] + g[2] + g[3]);
  volume = std::abs(det) / 6.0;
  return true;
}

Status assemble_tet_laplacian(const MatrixX4i& T, const MatrixX12d& P, int num_points, TetLaplacian& out) {
  using Triplet = Eigen::Triplet<double, std::int64_t>;
  std::vector<Triplet> trip;
  trip.reserve(static_cast<size_t>(T.rows()) * 16);
  out.b = MatrixX3d::Zero(num_points, 3);
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    Eigen::Vector3d p[4], g[4];
    for (int q = 0; q < 4; ++q) p[q] = P.block<1, 3>(t, 3 * q).transpose();
    double vol = 0;
    if (!tet_basis_gradients(p, g, vol))
      return Status::Error(StatusCode::InvalidMesh, "degenerate tet " + std::to_string(t) + " (zero volume)")
          .at_face(static_cast<int>(t));
    for (int r = 0; r < 4; ++r) {
      out.b.row(T(t, r)) += vol * g[r].transpose();  // spec §3.3: b_i = sum |T| grad phi_i
      for (int c = 0; c < 4; ++c) trip.emplace_back(T(t, r), T(t, c), vol * g[r].dot(g[c]));  // L_ij
    }
  }
  out.L.resize(num_points, num_points);
  out.L.setFromTriplets(trip.begin(), trip.end());
  return Status::Success();
}

namespace {

// Compressed rows of small per-vertex lists.
struct Csr {
  std::vector<std::int64_t> ptr;
  std::vector<int> idx;
};

}  // namespace

Status assemble_shell_laplacian(const TriMesh& mesh, const Eigen::VectorXd& h, int layers, ShellLaplacianPart part,
                                ShellSystem& out, int threads) {
  const int n = mesh.num_vertices();
  const int nf = mesh.num_faces();
  const int k = layers;
  const bool energy = part == ShellLaplacianPart::EnergyUnknowns;
  const MatrixX3d normals = face_normals(mesh);

  // Vertex -> incident faces.
  Csr vf;
  vf.ptr.assign(n + 1, 0);
  for (int f = 0; f < nf; ++f)
    for (int c = 0; c < 3; ++c) ++vf.ptr[mesh.F(f, c) + 1];
  for (int i = 0; i < n; ++i) vf.ptr[i + 1] += vf.ptr[i];
  vf.idx.resize(static_cast<size_t>(3) * nf);
  {
    std::vector<std::int64_t> fill(vf.ptr.begin(), vf.ptr.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int c = 0; c < 3; ++c) vf.idx[fill[mesh.F(f, c)]++] = f;
  }
  // Vertex -> sorted neighbours (without itself), and how many are below it.
  std::vector<int> nb_tmp(static_cast<size_t>(6) * nf);
  std::vector<int> deg(n), low(n);
  parallel_for_blocks(n, 4096, threads, [&](long long, long long begin, long long end) {
    for (long long j = begin; j < end; ++j) {
      int* first = nb_tmp.data() + 2 * vf.ptr[j];
      int* last = first;
      for (std::int64_t e = vf.ptr[j]; e < vf.ptr[j + 1]; ++e) {
        const int f = vf.idx[e];
        for (int c = 0; c < 3; ++c)
          if (mesh.F(f, c) != j) *last++ = mesh.F(f, c);
      }
      std::sort(first, last);
      last = std::unique(first, last);
      deg[j] = static_cast<int>(last - first);
      low[j] = static_cast<int>(std::lower_bound(first, last, static_cast<int>(j)) - first);
    }
  });
  auto nbr = [&](int j) { return nb_tmp.data() + 2 * vf.ptr[j]; };

  // Column pattern (spec §2 split): shell vertex (l, j) meets (l, i) for i = j or a
  // neighbour, (l - 1, i) for i = j or a neighbour i < j (the diagonal from i's lower to j's
  // upper vertex), and (l + 1, i) for i = j or a neighbour i > j.
  const std::int64_t N = static_cast<std::int64_t>(k + 1) * n;
  const std::int64_t ncols = energy ? static_cast<std::int64_t>(k) * n : N;
  const int first_layer = energy ? 1 : 0;
  auto col_count = [&](int l, int j) -> std::int64_t {
    const int lo = low[j], hi = deg[j] - low[j];
    if (energy) return (l >= 2 ? lo + 1 : 0) + (lo + 1);
    return (l > 0 ? lo + 1 : 0) + (deg[j] + 1) + (l < k ? hi + 1 : 0);
  };
  SparseMatrixL& M = out.M;
  M.resize(ncols, ncols);
  std::vector<std::int64_t> colptr(ncols + 1, 0);
  for (int l = first_layer; l <= k; ++l)
    for (int j = 0; j < n; ++j) {
      const std::int64_t c = static_cast<std::int64_t>(l - first_layer) * n + j;
      colptr[c + 1] = col_count(l, j);
    }
  for (std::int64_t c = 0; c < ncols; ++c) colptr[c + 1] += colptr[c];
  M.resizeNonZeros(colptr[ncols]);
  std::copy(colptr.begin(), colptr.end(), M.outerIndexPtr());
  std::int64_t* rows = M.innerIndexPtr();
  double* vals = M.valuePtr();
  std::fill(vals, vals + colptr[ncols], 0.0);
  out.rhs = MatrixX3d::Zero(ncols, 3);

  std::atomic<int> bad_face{-1};
  parallel_for_blocks(n, 2048, threads, [&](long long, long long begin, long long end) {
    for (long long jj = begin; jj < end; ++jj) {
      const int j = static_cast<int>(jj);
      const int* nb = nbr(j);
      const int lo = low[j], dg = deg[j];
      for (int l = first_layer; l <= k; ++l) {
        // Row ids of this column, ascending; in energy mode relative to U, upper part only.
        const std::int64_t c = static_cast<std::int64_t>(l - first_layer) * n + j;
        std::int64_t* r = rows + colptr[c];
        auto put_layer = [&](int layer, int from, int to, bool with_self_first, bool with_self_last) {
          const std::int64_t base = static_cast<std::int64_t>(layer - first_layer) * n;
          if (with_self_first) *r++ = base + j;
          for (int e = from; e < to; ++e) *r++ = base + nb[e];
          if (with_self_last) *r++ = base + j;
        };
        if (energy) {
          if (l >= 2) put_layer(l - 1, 0, lo, false, true);
          put_layer(l, 0, lo, false, true);
        } else {
          if (l > 0) put_layer(l - 1, 0, lo, false, true);
          put_layer(l, 0, lo, false, false);
          *r++ = static_cast<std::int64_t>(l) * n + j;
          put_layer(l, lo, dg, false, false);
          if (l < k) put_layer(l + 1, lo, dg, true, false);
        }
        const std::int64_t* crow = rows + colptr[c];
        const std::int64_t* cend = rows + colptr[c + 1];
        double* cval = vals + colptr[c];
        Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
        // Gather: every detached tet (spec §3.1-§3.2) containing shell vertex (l, j).
        for (std::int64_t e = vf.ptr[j]; e < vf.ptr[j + 1]; ++e) {
          const int f = vf.idx[e];
          const Eigen::Vector3d nt = normals.row(f).transpose();
          const auto tets = split_prism(mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2));
          for (int pl = std::max(0, l - 1); pl <= std::min(k - 1, l); ++pl) {
            for (int t = 0; t < 3; ++t) {
              int q = -1;
              for (int a = 0; a < 4; ++a)
                if (tets[t][a].vertex == j && pl + tets[t][a].up == l) q = a;
              if (q < 0) continue;
              Eigen::Vector3d p[4], g[4];
              int layer_of[4];
              for (int a = 0; a < 4; ++a) {
                layer_of[a] = pl + tets[t][a].up;
                p[a] = detached_point(mesh, nt, h, k, layer_of[a], tets[t][a].vertex);  // spec §3.1
              }
              double vol = 0;
              if (!tet_basis_gradients(p, g, vol)) {
                int expected = -1;
                bad_face.compare_exchange_strong(expected, f);
                continue;
              }
              rhs += vol * g[q];  // spec §3.3: b_i = sum_T |T| grad phi_i^T
              for (int a = 0; a < 4; ++a) {
                const double v = vol * g[a].dot(g[q]);  // spec §3.3: L_ij
                const int vi = tets[t][a].vertex;
                if (energy) {
                  if (layer_of[a] == 0) {  // spec §3.4: move L_UB f_B to the right-hand side
                    rhs -= v * mesh.V.row(vi).transpose();
                    continue;
                  }
                  const std::int64_t row = static_cast<std::int64_t>(layer_of[a] - 1) * n + vi;
                  if (row > c) continue;  // upper triangle only
                  cval[std::lower_bound(crow, cend, row) - crow] += v;
                } else {
                  const std::int64_t row = static_cast<std::int64_t>(layer_of[a]) * n + vi;
                  cval[std::lower_bound(crow, cend, row) - crow] += v;
                }
              }
            }
          }
        }
        out.rhs.row(c) = rhs.transpose();
      }
    }
  });
  if (bad_face.load() >= 0) {
    const int f = bad_face.load();
    out = ShellSystem{};
    return Status::Error(StatusCode::InvalidMesh,
                         "face " + std::to_string(f) + " gives a degenerate detached tet (zero area or height)")
        .at_face(f);
  }
  return Status::Success();
}

}  // namespace shellmaps
