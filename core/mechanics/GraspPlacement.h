#pragma once

#include "geometry/Kinematics.h"
#include "geometry/Transform2.h"
#include "mechanics/Analysis.h"
#include "mechanics/Energy.h"
#include "model/Grasp.h"

#include <Eigen/Core>
#include <vector>

namespace prehensile {

/// Where one contact is after a displacement, in the grasp base frame.
struct ContactPlacement {
    ContactRef ref;
    double alphaObject = 0.0; ///< alpha_o: arc length slid along the object surface, m
    double alphaFinger = 0.0; ///< alpha_f: arc length slid along the link surface, m
    /// Lf(beta) A_Cf(alpha_f): the contact point on the link surface, x axis its outward normal.
    Transform2 fingerFrame = Transform2::Identity();
    /// A_bo A_tr(eps) ^oA_Lo A_Co(alpha_o): the contact point on the object surface (eq. (16): its
    /// x axis is the link normal turned by pi). It differs from fingerFrame turned by pi by the
    /// surface deformation q_dp of eq. (17), the spring compression the motion costs (first order
    /// in eps: J_c [I; Q_i^T] eps).
    Transform2 objectFrame = Transform2::Identity();
};

/// One finger after a displacement beta of its joints.
struct FingerPlacement {
    Eigen::VectorXd jointValues;            ///< q0 + beta, rad or m
    FingerFrames frames;                    ///< forward kinematics at q0 + beta (contacts at alpha_f = 0)
    std::vector<ContactPlacement> contacts; ///< in the order of FingerAnalysis::contacts
};

/// The whole grasp after an object displacement eps_o and finger displacements (alpha, beta):
/// what a canvas draws for one frame of a motion.
struct GraspPlacement {
    Eigen::Vector3d eps = Eigen::Vector3d::Zero(); ///< eps_o = (x, y, zeta) in the object frame, eq. (13)
    Transform2 object = Transform2::Identity();    ///< ^bA_bo A_tr(eps_o)
    std::vector<FingerPlacement> fingers;
};

/// Places the object and every finger for eps and the finger displacements d (one per finger,
/// sized as zeroDisplacement gives).
GraspPlacement placeGrasp(const Grasp& grasp, const Eigen::Vector3d& eps, const std::vector<FingerDisplacement>& d);

} // namespace prehensile
