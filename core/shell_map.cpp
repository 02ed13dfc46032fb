// The shell map and its inverse (spec §8) over the point-location indexes.
#include "core/shell_map.h"

#include <string>

#include "core/parallel_for.h"

namespace shellmaps {

Status ShellMap::build(const Shell& shell, bool forward, bool inverse, double eps) {
  *this = ShellMap();
  const int nt = shell.num_tets();
  if (shell.texture_corners.rows() != nt)
    return Status::Error(StatusCode::InvalidArgument,
                         "the shell has texture corners for " + std::to_string(shell.texture_corners.rows()) +
                             " tets, but " + std::to_string(nt) + " tets");
  for (int t = 0; t < nt; ++t)
    for (int j = 0; j < 4; ++j)
      if (shell.T(t, j) < 0 || shell.T(t, j) >= shell.num_points())
        return Status::Error(StatusCode::InvalidArgument,
                             "tet " + std::to_string(t) + " has point index " + std::to_string(shell.T(t, j)) +
                                 " out of range [0, " + std::to_string(shell.num_points()) + ")")
            .at_face(t);
  for (int i = 0; i < shell.num_points(); ++i)
    if (!shell.X.row(i).allFinite())
      return Status::Error(StatusCode::InvalidArgument, "shell point " + std::to_string(i) + " is not finite")
          .at_vertex(i);
  X_ = shell.X;
  T_ = shell.T;
  texture_corners_ = shell.texture_corners;
  Status st;
  if (forward && !(st = texture_index_.build(texture_corners_, eps)).ok()) {
    *this = ShellMap();
    st.message = "texture corners: " + st.message;
    return st;
  }
  if (inverse && !(st = shell_index_.build(X_, T_, eps)).ok()) {
    *this = ShellMap();
    return st;
  }
  forward_ = forward;
  inverse_ = inverse;
  return Status::Success();
}

MappedPoints ShellMap::to_shell(const MatrixX3d& P, const Progress& progress, int threads) const {
  return apply(texture_index_, forward_, P, true, progress, threads);
}

MappedPoints ShellMap::to_texture(const MatrixX3d& Q, const Progress& progress, int threads) const {
  return apply(shell_index_, inverse_, Q, false, progress, threads);
}

MappedPoints ShellMap::apply(const TetLocator& index, bool built, const MatrixX3d& P, bool forward,
                             const Progress& progress, int threads) const {
  MappedPoints r;
  if (!built) {
    r.status = Status::Error(StatusCode::InvalidArgument,
                             forward ? "the forward map was not built" : "the inverse map was not built");
    return r;
  }
  PointLocations loc = index.locate(P, progress.sub(0.0, 0.95), threads);
  if (loc.aborted) {
    r.aborted = true;
    r.status = Status::Error(StatusCode::Aborted, "shell map aborted");
    return r;
  }
  r.points = P;
  r.tet = loc.tet;
  r.outside = loc.outside;
  // f(p) = sum_j lambda_j q_j (spec §8): shell corners forward, texture corners inverse.
  parallel_for_blocks(P.rows(), 8192, threads, [&](long long, long long begin, long long end) {
    for (long long i = begin; i < end; ++i) {
      const int t = loc.tet[i];
      if (t < 0) continue;
      Eigen::RowVector3d q = Eigen::RowVector3d::Zero();
      for (int j = 0; j < 4; ++j) {
        const Eigen::RowVector3d c = forward ? Eigen::RowVector3d(X_.row(T_(t, j)))
                                             : Eigen::RowVector3d(texture_corners_.block<1, 3>(t, 3 * j));
        q += loc.lambda(i, j) * c;
      }
      r.points.row(i) = q;
    }
  });
  progress(1.0, forward ? "shell map" : "inverse shell map");
  return r;
}

}  // namespace shellmaps
