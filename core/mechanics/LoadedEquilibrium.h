#pragma once

#include "mechanics/Analysis.h"
#include "mechanics/LargeMotionSolver.h"
#include "model/Grasp.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace prehensile {

/// The object's equilibrium under an extra wrench, from the explicit energy, not the linear model.
struct LoadedEquilibrium {
    bool ok = false;
    std::string message;                           ///< why there is none; empty when ok
    Eigen::Vector3d eps = Eigen::Vector3d::Zero(); ///< object displacement at the minimum (m, m, rad)
    std::vector<FingerDisplacement> displacement;  ///< per finger (alpha, beta) at the minimum
    Eigen::VectorXd normalForces;     ///< -f_x of every contact at the minimum, N, in the order of the analysis
    Eigen::VectorXd tangentialForces; ///< f_t = -f_y of every contact at the minimum, N, likewise
    double relativeGradient = 0.0;    ///< |dE/deps| left, relative to the forces (N, and N per lever arm)
    /// The reduced Hessian d2E/deps2 at the minimum (positive definite when ok): the loaded
    /// counterpart of H^fs, with the fingers following at their minimum.
    Eigen::Matrix3d reducedHessian = Eigen::Matrix3d::Zero();
    int iterations = 0; ///< Newton steps on eps
};

/// The minimum of E(eps) = sum_i min_w U_iq(eps, w) + V(eps) - applied . eps near eps = 0: the
/// object settles under the grasp's loads plus `applied` (F_x, F_y, M; object frame axes, at the
/// object origin, fixed in space), with every finger's alpha and beta minimised for each eps
/// (LargeMotionSolver). Newton's method on the reduced energy: its gradient is dU/deps at the
/// fingers' minimum (they are stationary in w) and its Hessian the Schur complement of the full
/// Hessian there, the nonlinear counterpart of H^fs; steps are halved until E falls. The contacts
/// keep their sliding springs (the model does not let a contact leave the surface), so a normal
/// force that crosses zero is the linear model's "lets go" seen in the full energy.
/// `analysis` must be that of `grasp`, valid and with H^fs positive definite.
/// Newton starts from `start` (the equilibrium of a nearby load, for continuation) or, without
/// one, from the linear model's H^fs^-1 applied. Where the reduced Hessian is not positive
/// definite on the way, or at the point the gradient vanishes, there is no stable equilibrium
/// near: ok = false, with the eps in the message. LoadedEquilibriumSolver solves many loads.
LoadedEquilibrium loadedEquilibrium(const Grasp& grasp, const Analysis& analysis, const Eigen::Vector3d& applied,
                                    const MinimizeOptions& options = {}, const Eigen::Vector3d* start = nullptr);

/// The loads' potential gradient and Hessian at any eps (at 0 they are LoadTerms'), for solvers.
void loadDerivatives(const Grasp& grasp, const Eigen::Vector3d& eps, Eigen::Vector3d& gradient,
                     Eigen::Matrix3d& hessian);

} // namespace prehensile
