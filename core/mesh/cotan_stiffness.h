#pragma once
// The cotangent stiffness of a triangle mesh's faces (the P1 Dirichlet energy, Pinkall and Polthier
// 1993): per face the 3 x 3 matrix K_f with x^T K_f x = the integral over the 3D triangle of
// |grad x|^2 for the linear function with corner values x. Used by the seamless re-solve
// (spec §10) and to smooth a surface before its cross field is taken.
#include <vector>

#include <Eigen/Core>

#include "core/mesh/tri_mesh.h"

namespace shellmaps {

// K_f per face, in the order of the face's corners; zero for a face of no area.
std::vector<Eigen::Matrix3d> cotan_face_stiffness(const TriMesh& mesh);

}  // namespace shellmaps
