#pragma once
// Point location in a set of tetrahedra (spec §8): a uniform grid over tets given by their 4
// corner points (each tet is listed in the cells that its eps-widened region meets; a long
// thin tet is enumerated through the boxes of up to 16 slabs of it, as shell tets span the
// shell's height over a small base triangle), answering "which tet contains p, with which
// barycentric coordinates" for arrays of points in parallel. Used over the texture tets
// (Shell::texture_corners, forward map) and over the shell tets (Shell::X / T, inverse map).
// A tet contains p when every barycentric coordinate is >= -eps (eps dimensionless). When
// several tets do (shared faces, overlapping texture charts) the one with the largest
// minimum coordinate wins, ties to the lowest tet id: the answer does not depend on the
// index or the thread count. Points in no tet are reported as outside (-1), not guessed.
// Mirrored (negative-volume) tets are handled: the coordinates do not depend on orientation.
#include <cstdint>
#include <functional>
#include <vector>

#include "core/base/eigen_types.h"
#include "core/base/progress.h"
#include "core/base/status.h"
#include "core/geometry/tet_barycentric.h"

namespace shellmaps {

using MatrixX4d = RowMatrix<double, 4>;  // per point: barycentric coordinates of the 4 corners

struct PointLocations {
  Eigen::VectorXi tet;  // per point: containing tet, or -1 when outside every tet
  MatrixX4d lambda;     // per point: barycentric coordinates in `tet` (sum 1); zeros when outside
                        // (empty when handed to a sink instead)
  long long outside = 0;  // points with tet == -1
  bool aborted = false;   // progress.aborted() returned true; the arrays are incomplete
};

class TetLocator {
 public:
  // Builds the index over tets with corners `corners` (t x 12: x y z of corners 0..3 per tet).
  // Flat tets (|volume| <= 1e-14 * longest edge^3) are left out and counted. Runs on
  // default_thread_count() threads; the index does not depend on their number. Fails
  // (InvalidArgument, the tet in Status::face) on a non-finite corner, and (Unsupported) when the
  // tets would meet more than 2^31 - 1 grid cells in all; then the index is empty.
  Status build(const MatrixX12d& corners, double eps = 1e-9);
  // The same for tets T (t x 4) over points X; fails naming a tet whose index is out of range.
  Status build(const MatrixX3d& X, const MatrixX4i& T, double eps = 1e-9);

  // The containing tet of p (-1 when outside) and its barycentric coordinates (zeros when outside).
  int locate(const double p[3], double lambda[4]) const;
  // The same for every row of P, in parallel (threads 0 = default_thread_count()); the result
  // does not depend on the thread count. Progress and abort are checked from one thread.
  PointLocations locate(const MatrixX3d& P, const Progress& progress = {}, int threads = 0) const;
  // The same, but each chunk of located points is handed to sink(n, rows, tets, lambdas) (from
  // the worker threads, each row once, in no fixed order) instead of stored: lambda stays empty.
  using LocatedChunk =
      std::function<void(int n, const long long* rows, const int* tets, const double (*lambdas)[4])>;
  PointLocations locate(const MatrixX3d& P, const LocatedChunk& sink, const Progress& progress = {},
                        int threads = 0) const;

  int num_tets() const { return num_tets_; }      // tets given to build()
  int flat_tets() const { return flat_tets_; }    // of which left out as flat
  long long num_cells() const { return cell_start_.empty() ? 0 : static_cast<long long>(cell_start_.size()) - 1; }
  long long num_entries() const { return static_cast<long long>(cell_tets_.size()); }  // (cell, tet) pairs
  double eps() const { return eps_; }

 private:
  struct TetData {  // lambda_{1,2,3} = inv (p - origin), lambda_0 = 1 - sum
    double inv[9];
    double origin[3];
  };
  // 8 * (the grid cell of p) + (its octant in the cell: bit a set in the upper half along axis a);
  // -1 when p is outside the grid, which then is outside every tet.
  long long cell_of(const double p[3]) const;
  int locate_in_cell(long long code, const double p[3], double lambda[4]) const;

  std::vector<TetData> data_;     // per listed tet, in spatial (Morton) order
  std::vector<int> id_;           // listed tet -> tet id
  std::vector<int> cell_start_;   // per cell (x fastest): first entry in cell_tets_; one more at the end
  std::vector<int> cell_tets_;    // listed tets of each cell
  std::vector<std::uint8_t> cell_mask_;  // per listed tet of a cell: the octants of the cell it meets
  double lo_[3] = {0, 0, 0};      // grid corner
  double inv_h_ = 0;              // 1 / cell size
  int n_[3] = {0, 0, 0};          // cells per axis
  int num_tets_ = 0, flat_tets_ = 0;
  double eps_ = 1e-9;
};

// The reference search: every tet tested with the same rule as TetLocator (flat tets skipped).
// O(t) per point; for tests and benchmarks. Returns the tet or -1.
int locate_brute_force(const MatrixX12d& corners, const double p[3], double eps, double lambda[4]);

}  // namespace shellmaps
