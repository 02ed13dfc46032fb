#include "core/generation/achieved_height.h"

namespace shellmaps {

AchievedHeight summarize_achieved_height(const TriMesh& mesh, const Eigen::VectorXd& requested,
                                         const Eigen::VectorXd& fraction) {
  AchievedHeight a;
  a.vertex_fraction = fraction;
  a.vertex = requested.cwiseProduct(fraction);
  const int F = mesh.num_faces();
  a.face.resize(F);
  a.face_fraction.resize(F);
  int full = 0;
  for (int f = 0; f < F; ++f) {
    double hs = 0, fs = 0;
    bool all_full = true;
    for (int c = 0; c < 3; ++c) {
      hs += a.vertex[mesh.F(f, c)];
      fs += fraction[mesh.F(f, c)];
      all_full = all_full && fraction[mesh.F(f, c)] >= 1.0;
    }
    a.face[f] = hs / 3;
    a.face_fraction[f] = fs / 3;
    full += all_full;
  }
  a.min_fraction = fraction.size() ? fraction.minCoeff() : 1.0;
  a.mean_fraction = fraction.size() ? fraction.mean() : 1.0;
  a.full_height_face_share = F ? double(full) / F : 1.0;
  return a;
}

}  // namespace shellmaps
