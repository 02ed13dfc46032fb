#pragma once
// The foldover-free energy density of a 2D map (Garanzha, Shtengel, Kaporin, Kushnir,
// Tertytchny, Cherepanov 2021, "Foldover-free maps in 50 lines of code"), used to untangle a
// seamless layout (spec §10): for the Jacobian J of a triangle's map from its reference triangle,
//   E(J) = ((1 - theta) |J|^2 + theta (det J^2 + 1)) / chi(det J, eps),
// chi(d, eps) = (d + sqrt(eps^2 + d^2)) / 2 the regularized determinant: finite for inverted J,
// it tends to the barrier |J|^2 / det J of a positive J as eps -> 0. Gradient and Hessian are
// taken in vec(J) = (J00, J01, J10, J11), row a of J being the gradient of coordinate a.
#include <Eigen/Core>

namespace shellmaps {

// chi(d, eps), without cancellation for d < 0 (eps > 0).
double regularized_determinant(double d, double eps);

struct FoldoverFreeDensity {
  double eps = 1;
  double theta = 1.0 / 128;  // the weight of the area term (det^2 + 1)
  double value(const Eigen::Matrix2d& J) const;
  // The value at J, with its gradient and Hessian in vec(J).
  double derivatives(const Eigen::Matrix2d& J, Eigen::Vector4d& grad, Eigen::Matrix4d& hess) const;
};

}  // namespace shellmaps
