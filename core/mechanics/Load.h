#pragma once

#include "model/Grasp.h"

#include <Eigen/Core>

namespace prehensile {

/// The loads' part of the analysis (docs/analysis.md, "Loads"). The object moves by
/// eps_o = (x, y, zeta), acting on the right of its drawn pose (eq. (13)), so its centre of mass c
/// (object frame) goes to ^bA_bo A_t(x, y) A_r(zeta) c and the loads' potential is
///   V(eps) = -m g_o . ((x, y) + R(zeta) c) - F . (x, y) - M zeta,
/// with g_o = R_bo^T g the gravity in the object frame and (F, M) the external wrench.
/// Its derivatives at eps = 0 add to those of the fingers' energy:
///   dV/deps = -(m g_o + F, m c x g_o + M)       (minus the loads' wrench about the object origin)
///   d2V/dzeta2 = m g_o . c                       (every other second derivative is zero)
/// so a weight hanging below the object origin stiffens the turn and one above it softens it.
struct LoadTerms {
    Eigen::Vector3d wrench = Eigen::Vector3d::Zero();   ///< the loads' wrench (F_x, F_y, M) on the object, object frame
    Eigen::Vector3d gradient = Eigen::Vector3d::Zero(); ///< dV/deps = -wrench, its part of G^fs
    Eigen::Matrix3d stiffness = Eigen::Matrix3d::Zero(); ///< d2V/deps2, its part of H^fs
};

LoadTerms loadTerms(const Grasp& grasp);

/// The gravity vector in the object frame, m/s^2.
Eigen::Vector2d gravityInObjectFrame(const Grasp& grasp);

/// V(eps) - V(0), J, computed explicitly: the centre of mass placed by the product of transforms
/// ^bA_bo A_tr(eps), and the external wrench's work. No derivative is used: it is the reference
/// the analytic load terms are tested against, and the load's part of every energy.
double loadEnergy(const Grasp& grasp, const Eigen::Vector3d& eps);

} // namespace prehensile
