#pragma once

// Internal to core/mechanics: what the per-finger solves of analyze() share, and their entry points
// (Analyze.cpp calls them). Not part of the API: nothing outside core/mechanics includes it.

#include "mechanics/Analysis.h"
#include "mechanics/ContactJacobian.h"

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

namespace prehensile::detail {

/// A finger's U_ww whose smallest to largest pivot ratio (squared for the Cholesky factor) is at
/// or below this is singular: the finger has a free motion and no stiffness (docs/analysis.md).
constexpr double singularRcond = 1e-11;

/// m.resize(rows, cols) where the size differs: Eigen's resize of a matrix of dynamic size first
/// checks rows * cols for overflow with an integer division (tens of cycles), on every call.
template <class Matrix> void resizeTo(Matrix& m, Eigen::Index rows, Eigen::Index cols)
{
    if (m.rows() != rows || m.cols() != cols) {
        m.resize(rows, cols);
    }
}

/// The Frobenius norm of m for the accuracy estimate, at any scale: Eigen's norm() squares the
/// entries, which overflows past 1e154 (a squeeze of 1e153 N gave "rounding error up to inf") and
/// loses digits below 1e-154, so there the norm is taken of m divided by its largest entry. The
/// estimate then scales with the forces and stiffnesses, as the eigenvalues do. (Not Eigen's
/// stableNorm(): on a fixed-size matrix it fails an assertion of Eigen's own in a build that keeps
/// them, and a zero matrix, the common case, would take it.)
template <class Matrix> double scaledNorm(const Matrix& m)
{
    const double n = m.norm();
    if ((n >= 1e-140 && n <= 1e140) || m.size() == 0) {
        return n;
    }
    const double largest = m.cwiseAbs().maxCoeff();
    if (!(largest > 0.0) || !std::isfinite(largest)) {
        return largest == 0.0 ? 0.0 : n; // all zero; or an infinity or NaN, which the norm keeps
    }
    return largest * (m / largest).norm();
}

/// Whether a sum of squares lies where it is exact to rounding (no overflow, no underflow):
/// otherwise the fixed-size solve's accuracy estimate leaves the finger to the general path,
/// whose norms are scaled.
inline bool squareSumInRange(double squares)
{
    return squares <= 1e280 && (squares == 0.0 || squares >= 1e-280);
}

struct FingerResult {
    bool singular = false;
    std::string singularWhy;
    double forceSum = 0.0; ///< sum of the normal forces, N
    double leverArm = 0.0; ///< largest distance of a contact from the object origin, m
    /// Rounding of H_i: (3 + m) (||U_ee|| + kappa(U_ww) ||X|| ||U_we||), Frobenius norms, X = U_ww^-1 U_we
    /// and kappa of the Jacobi-scaled U_ww; times the unit round-off it bounds ||delta H_i||.
    double solveRoundoff = 0.0;
    /// ||U_ee|| + ||X|| ||U_we||: the size of the terms whose difference is H_i.
    double termSize = 0.0;
    /// Computed in the compliance form (mixedSchurComplement): the rates below replace the ones
    /// the stiffness form would compute from Q_i through S_p.
    bool mixed = false;
    /// Rows 3c..3c+2: d f_c / d eps and d q_c / d eps of contact c (f = tau_p + S_p q_dp), mixed only.
    Eigen::MatrixXd forceRates;
    Eigen::MatrixXd deformationRates;
};

/// Fingers up to this many variables (3 + 2 contacts + joints) are solved without the heap.
constexpr int smallFinger = 32;

/// Q_i and H_i from U_zz in the stiffness form, eqs. (30)-(31), by Cholesky (LDLT where U_ww is
/// not positive definite), without the heap up to smallFinger variables (CholeskySchur.cpp).
bool schurComplement(const Finger& finger, const FingerJacobians& jac, int fullSize, const Eigen::MatrixXd* basis,
                     FingerAnalysis& out, double& rcond, FingerResult& result);

/// What condensedSlidingSolve found: H_i, or a U_ww that is not clearly positive definite, which
/// the general schurComplement then decides (LDLT: indefinite or singular).
enum class FixedSolve { Solved, Undecided };

/// The stiffness form of a finger whose contacts all slide, each contact's alphas condensed on
/// their own (CondensedSolve.cpp); Undecided for schurComplement to decide.
FixedSolve condensedSlidingSolve(const Finger& finger, const FingerJacobians& jac, FingerAnalysis& out, double& rcond,
                                 FingerResult& result);

/// The relative pivot below which the compliance form's scaled saddle-point matrix is singular.
constexpr double mixedSingularRcond = 1e-13;

/// Singular values below this fraction of the largest are zero in the rank decisions of the
/// rigid constraints (their rows are scaled to unit length first).
constexpr double rigidRankTolerance = 1e-10;

/// H_i, Q_i and the contact force rates in the compliance (mixed) form, rigid axes as
/// constraints (MixedSchur.cpp). False when the saddle-point matrix is singular.
bool mixedSchurComplement(const Finger& finger, const FingerJacobians& jac, int fullSize, const Eigen::MatrixXd* basis,
                          FingerAnalysis& out, double& rcond, FingerResult& result);

/// The sensitivities of H_i to the finger's parameters, eqs. (34)-(38), from out.q (Q_i: its alpha
/// columns for the curvatures, its beta columns for the joint springs) and each contact's
/// deformation J_c [I; Q^T] (Analyze.cpp).
void appendSensitivities(const Finger& finger, int fingerIndex, const FingerJacobians& jac, const FingerAnalysis& out,
                         const std::vector<Eigen::Matrix3d>& deformations, int n, std::vector<Sensitivity>& sens);

/// Fills a.accuracy and says, in a.accuracy.warning, what costs the digits (Accuracy.cpp).
void estimateAccuracy(const Grasp& grasp, double solveRoundoff, double termSize, double size, double zeroBand,
                      double lambdaScale, Analysis& a);

} // namespace prehensile::detail
