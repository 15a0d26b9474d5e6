#pragma once

#include <Eigen/Core>
#include <optional>

namespace prehensile {

/// Lawson and Hanson's active-set algorithm (Solving Least Squares Problems, 1974, ch. 23) for
/// min ||E x - f|| subject to x >= 0. Finite: each pass adds the variable of largest gradient
/// and solves the unconstrained least squares on the passive set (Eigen's column-pivoting QR),
/// stepping back onto the boundary when a passive variable would turn negative.
Eigen::VectorXd nonNegativeLeastSquares(const Eigen::MatrixXd& e, const Eigen::VectorXd& f);

/// Least distance programming: the x of least norm with G x >= h, or nothing when no x satisfies
/// the constraints (Lawson and Hanson, ch. 23, by NNLS on [G^T; h^T] u ~ (0, 1); a zero residual
/// is the Farkas certificate of infeasibility).
std::optional<Eigen::VectorXd> leastDistance(const Eigen::MatrixXd& g, const Eigen::VectorXd& h);

} // namespace prehensile
