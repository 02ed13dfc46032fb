// The shell map and its inverse (spec §8) over the point-location indexes.
#include "core/mapping/shell_map.h"

#include <string>
#include <utility>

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
  // f(p) = sum_j lambda_j q_j (spec §8): shell corners forward, texture corners inverse; computed
  // as the points are located (in their spatial order), points outside keep their position.
  const MatrixX12d& image = forward ? shell_corners_ : texture_corners_;
  r.points.resize(P.rows(), 3);
  auto interpolate = [&](int n, const long long* rows, const int* tets, const double (*lambdas)[4]) {
    for (int k = 0; k < n; ++k) {
      const long long i = rows[k];
      if (tets[k] < 0) {
        r.points.row(i) = P.row(i);
        continue;
      }
      const double* l = lambdas[k];
      const double* c = &image(tets[k], 0);
      for (int a = 0; a < 3; ++a) r.points(i, a) = l[0] * c[a] + l[1] * c[3 + a] + l[2] * c[6 + a] + l[3] * c[9 + a];
    }
  };
  PointLocations loc = index.locate(P, interpolate, progress.sub(0.0, 0.95), threads);
  if (loc.aborted) {
    r = MappedPoints();
    r.aborted = true;
    r.status = Status::Error(StatusCode::Aborted, "shell map aborted");
    return r;
  }
  r.tet = std::move(loc.tet);
  r.outside = loc.outside;
  progress(1.0, forward ? "shell map" : "inverse shell map");
  return r;
}

}  // namespace shellmaps
