#pragma once

#include "mechanics/FingerEnergyFunction.h"

#include <Eigen/Core>
#include <string>

namespace prehensile {

struct MinimizeOptions {
    int maxIterations = 50;
    /// Converged when the Newton decrement -g^T dw (the energy Newton's step would still gain)
    /// is at most this times FingerEnergyFunction::energyScale().
    double relativeTolerance = 1e-24;
    /// Below this decrement (times the energy scale) the energy's rounding hides Newton's gain:
    /// full steps are taken without a line search, and a decrement that stops falling
    /// quadratically (or four such steps) counts as converged: the rounding floor.
    double roundingTolerance = 1e-12;
};

/// The finger's (alpha, beta) that minimise its energy for a fixed object displacement.
struct MinimizeResult {
    bool converged = false;
    Eigen::VectorXd w;        ///< (alpha, beta) at the minimum (the start when not converged)
    double energy = 0.0;      ///< U_iq(eps, w) - U_iq(0, 0), J
    Eigen::VectorXd gradient; ///< dU_iq / dw at w (N for alpha and prismatic beta, Nm for revolute)
    double decrement = 0.0;   ///< Newton decrement at w, J
    int iterations = 0;
    std::string message; ///< why it did not converge; empty when it did
};

/// min over w of U_iq(eps, w) (eq. (20); the fingers are independent once eps is fixed), by Newton's
/// method on the exact Hessian U_ww, started from `start` (a warm start along a curve). A step
/// is damped by halving until the energy falls (Armijo); where U_ww is not positive definite a
/// multiple of the (Jacobi-scaled) identity is added, so every step goes downhill. Near the
/// minimum, where rounding hides the energy's fall, full Newton steps are taken until the
/// decrement reaches relativeTolerance or stops falling quadratically. Never returns
/// a non-finite number: a non-finite energy, a line search that cannot fall or too many
/// iterations give converged = false with the message.
MinimizeResult minimizeFingerEnergy(const FingerEnergyFunction& energy, const Eigen::Vector3d& eps,
                                    const Eigen::VectorXd& start, const MinimizeOptions& options = {});

} // namespace prehensile
