#pragma once
// The shell map itself (spec §8): a point p of texture space lies in one texture tet T with
// barycentric coordinates lambda; f(p) = sum_j lambda_j q_j over T's shell corners q_j. The
// inverse locates a shell-space point in the shell tets and returns sum_j lambda_j p_j over
// the texture corners. Points in no tet are reported as outside and keep their input position.
// Where texture charts overlap (an intrinsic texture space over a concave region) the forward
// map takes the tet of the point-location rule (core/geometry/point_location.h).
#include "core/base/eigen_types.h"
#include "core/geometry/point_location.h"
#include "core/base/progress.h"
#include "core/shell/shell.h"
#include "core/base/status.h"

namespace shellmaps {

struct MappedPoints {
  Status status;
  MatrixX3d points;      // per input point: its image, or the input point itself when outside
  Eigen::VectorXi tet;   // per input point: the tet used, or -1 when outside
  long long outside = 0; // points with tet == -1
  bool aborted = false;
};

class ShellMap {
 public:
  // Builds the point-location indexes: over the texture tets (forward) and/or the shell tets
  // (inverse). Fails naming the tet on a point index out of range, texture corners missing
  // (rows != tets) or non-finite coordinates; then the map is empty.
  Status build(const Shell& shell, bool forward = true, bool inverse = true, double eps = 1e-9);

  // f(p) for every row of texture-space points P (forward index required).
  MappedPoints to_shell(const MatrixX3d& P, const Progress& progress = {}, int threads = 0) const;
  // f^-1(q) for every row of shell-space points Q (inverse index required).
  MappedPoints to_texture(const MatrixX3d& Q, const Progress& progress = {}, int threads = 0) const;

  const TetLocator& texture_index() const { return texture_index_; }
  const TetLocator& shell_index() const { return shell_index_; }

 private:
  MappedPoints apply(const TetLocator& index, bool built, const MatrixX3d& P, bool forward,
                     const Progress& progress, int threads) const;
  MatrixX12d shell_corners_;    // per tet: its 4 shell corners (forward map only)
  MatrixX12d texture_corners_;  // per tet: its 4 texture corners
  TetLocator texture_index_, shell_index_;
  bool forward_ = false, inverse_ = false;
};

}  // namespace shellmaps
