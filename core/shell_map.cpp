// The shell map and its inverse (spec §8) over the point-location indexes.
#include "core/shell_map.h"

#include <string>
#include <utility>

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
  texture_corners_ = shell.texture_corners;
  if (forward) shell_corners_ = tet_corners(shell.X, shell.T);
  Status st;
  if (forward && !(st = texture_index_.build(texture_corners_, eps)).ok()) {
    *this = ShellMap();
    st.message = "texture corners: " + st.message;
    return st;
  }
  if (inverse && !(st = shell_index_.build(shell.X, shell.T, eps)).ok()) {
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
  r.tet = std::move(loc.tet);
  r.outside = loc.outside;
  r.points.resize(P.rows(), 3);
  // f(p) = sum_j lambda_j q_j (spec §8): shell corners forward, texture corners inverse.
  const MatrixX12d& image = forward ? shell_corners_ : texture_corners_;
  parallel_for_blocks(P.rows(), 8192, threads, [&](long long, long long begin, long long end) {
    for (long long i = begin; i < end; ++i) {
      const int t = r.tet[i];
      if (t < 0) {
        r.points.row(i) = P.row(i);
        continue;
      }
      const double* l = &loc.lambda(i, 0);
      const double* c = &image(t, 0);
      for (int k = 0; k < 3; ++k) r.points(i, k) = l[0] * c[k] + l[1] * c[3 + k] + l[2] * c[6 + k] + l[3] * c[9 + k];
    }
  });
  progress(1.0, forward ? "shell map" : "inverse shell map");
  return r;
}

}  // namespace shellmaps
