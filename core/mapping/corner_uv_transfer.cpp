#include "core/mapping/corner_uv_transfer.h"

#include <string>

namespace shellmaps {

Status transfer_corner_uvs(const MatrixX3i& tile_F, const MatrixX6d& tile_uv, const MatrixX3i& out_F,
                           const Eigen::VectorXi& face_origin, const VertexOrigin& origin,
                           const Eigen::VectorXi& point_source, MatrixX6d& uv) {
  uv.resize(0, 6);
  if (tile_uv.rows() != tile_F.rows() || tile_uv.cols() != 6)
    return Status::Error(StatusCode::InvalidArgument, "corner UVs: need 6 values per tile triangle");
  if (face_origin.size() != out_F.rows())
    return Status::Error(StatusCode::InvalidArgument, "corner UVs: one tile face per output triangle needed");
  MatrixX6d out(out_F.rows(), 6);
  for (Eigen::Index f = 0; f < out_F.rows(); ++f) {
    const int tf = face_origin[f];
    const std::string where = "corner UVs: output triangle " + std::to_string(f);
    if (tf < 0 || tf >= tile_F.rows()) return Status::Error(StatusCode::InvalidArgument, where + ": no tile face");
    for (int c = 0; c < 3; ++c) {
      int p = out_F(f, c);
      if (point_source.size() > 0) {
        if (p < 0 || p >= point_source.size())
          return Status::Error(StatusCode::InvalidArgument, where + ": point index out of range");
        p = point_source[p];
      }
      if (p < 0 || p >= origin.ids.rows())
        return Status::Error(StatusCode::InvalidArgument, where + ": point index out of range");
      double u = 0, v = 0;
      for (int k = 0; k < 3; ++k) {
        const int id = origin.ids(p, k);
        if (id < 0) continue;
        int corner = -1;
        for (int j = 0; j < 3; ++j)
          if (tile_F(tf, j) == id) corner = j;
        if (corner < 0)
          return Status::Error(StatusCode::InvalidArgument,
                               where + ": corner " + std::to_string(c) + " does not lie on tile face " + std::to_string(tf));
        u += origin.weights(p, k) * tile_uv(tf, 2 * corner);
        v += origin.weights(p, k) * tile_uv(tf, 2 * corner + 1);
      }
      out(f, 2 * c) = u;
      out(f, 2 * c + 1) = v;
    }
  }
  uv = std::move(out);
  return Status::Success();
}

}  // namespace shellmaps
