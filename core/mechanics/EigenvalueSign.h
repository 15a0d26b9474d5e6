#pragma once

#include <Eigen/Core>

namespace prehensile {

/// The sign of eigenvalue k of H^fs that a sweep's zero crossings and a map's zero contour are
/// drawn from: one rule for both, the verdict's (VerdictTolerances::relativeEigenvalue). 0 when
/// lambda_k lies within relativeZero of the largest finite |lambda| of the same H^fs (zero within
/// tolerance: a marginal grasp has no sign to cross from) or is not finite (a direction rigid
/// surfaces immobilise, or no analysis); else +1 or -1.
int eigenvalueSign(const Eigen::Vector3d& eigenvalues, int k, double relativeZero);

} // namespace prehensile
