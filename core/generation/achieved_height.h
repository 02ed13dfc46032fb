#pragma once
// The heights a shell reached against those asked for (spec §5 "achieved height per face"):
// per vertex and per base face, absolute and as fractions, with their summaries.
#include "core/base/eigen_types.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

// The height each part of the shell reached (spec §5 "achieved height per face").
struct AchievedHeight {
  Eigen::VectorXd vertex;           // absolute achieved h_i per base vertex (units of V)
  Eigen::VectorXd vertex_fraction;  // achieved / requested per base vertex, in (0, 1]
  Eigen::VectorXd face;             // per base face: mean of its three vertices' achieved h_i
  Eigen::VectorXd face_fraction;    // per base face: mean of its vertices' fractions
  double min_fraction = 1;          // over vertices
  double mean_fraction = 1;         // over vertices
  double full_height_face_share = 1;  // faces whose three vertices reached the full height
};

// Achieved-height summaries from the per-vertex fractions and the requested heights.
AchievedHeight summarize_achieved_height(const TriMesh& mesh, const Eigen::VectorXd& requested,
                                         const Eigen::VectorXd& fraction);

}  // namespace shellmaps
