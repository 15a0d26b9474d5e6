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

/// fingerEnergy with the joint springs' references moved by `reference` (one per joint of the finger):
/// each spring sees beta - reference, the synergies' S_i dz (docs/analysis.md, "Synergies").
double fingerEnergy(const Grasp& grasp, int finger, const Eigen::Vector3d& eps, const Eigen::VectorXd& alpha,
                    const Eigen::VectorXd& beta, const Eigen::VectorXd& reference);

/// U = sum_i U_iq + V, eq. (12) with U_iq of eq. (20) and the loads' potential V - V(0) of
/// loadEnergy (Load.h; zero without loads).
double graspEnergy(const Grasp& grasp, const Eigen::Vector3d& eps, const std::vector<FingerDisplacement>& d);

/// z_0 of the synergies: K_z z_0 = S^T tau, the preload of each synergy spring that balances the joint
/// torques tau_a (eq. (27)) on its column of S; 0 for a rigid synergy (held, it carries its own).
Eigen::VectorXd synergyPreload(const Grasp& grasp);

/// graspEnergy with the synergy coordinates moved by dz (one per synergy; a rigid one's entry is
/// ignored, its coordinate held): the joint references follow S dz and each flexible synergy adds
/// 1/2 k_z (z_0 + dz)^2. Without synergies dz is empty and this is graspEnergy.
double graspEnergy(const Grasp& grasp, const Eigen::Vector3d& eps, const std::vector<FingerDisplacement>& d,
                   const Eigen::VectorXd& dz);

/// Number of alpha and beta entries of a finger.
int alphaCount(const Finger& finger);

} // namespace prehensile
