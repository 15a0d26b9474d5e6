#pragma once

#include "model/Grasp.h"

#include <Eigen/Core>
#include <vector>

namespace prehensile {

/// The internal displacements of one finger: alpha = (alpha_o, alpha_f) per contact in the order
/// of FingerAnalysis::contacts (base contacts first, then link by link), beta = q_da per joint.
struct FingerDisplacement {
    Eigen::VectorXd alpha;
    Eigen::VectorXd beta;
};

/// A zero displacement of the right size for every finger.
std::vector<FingerDisplacement> zeroDisplacement(const Grasp& grasp);

/// U_iq(eps_o, alpha_i, beta_i) of eq. (20), computed explicitly: the surface displacement
/// q_dp from the contact constraint, eq. (17), as a product of transforms, the joint springs with the
/// pre-torques of eq. (27) and the surface springs with q_cp = S_p^-1 tau_p. No derivative of
/// any kind is used, so it serves as the reference for every analytic derivative.
double fingerEnergy(const Grasp& grasp, int finger, const Eigen::Vector3d& eps, const Eigen::VectorXd& alpha,
                    const Eigen::VectorXd& beta);

/// U = sum_i U_iq + V, eq. (12) with U_iq of eq. (20) and the loads' potential V - V(0) of
/// loadEnergy (Load.h; zero without loads).
double graspEnergy(const Grasp& grasp, const Eigen::Vector3d& eps, const std::vector<FingerDisplacement>& d);

/// Number of alpha and beta entries of a finger.
int alphaCount(const Finger& finger);

} // namespace prehensile
