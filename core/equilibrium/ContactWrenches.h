#pragma once

#include "mechanics/Analysis.h"
#include "model/Grasp.h"

#include <Eigen/Core>
#include <vector>

namespace prehensile {

/// The contact wrench matrix: G^fs = sum_c normalForce_c g_c (eq. (29) summed by eq. (33)) is linear in the normal
/// forces, and column c of `unit` is g_c, the wrench (F_x, F_y, M) in the object frame per newton
/// of normal force at contact c. Contacts in the order of the analysis (finger by finger, base
/// contacts first, then link by link).
struct ContactWrenches {
    std::vector<ContactRef> contacts;
    Eigen::Matrix<double, 3, Eigen::Dynamic> unit;
    Eigen::VectorXd normalForces; ///< the grasp's current normal forces, N
    /// The wrench of the rolling and sticking contacts' tangential forces (f_y, fixed: balance
    /// adjusts the normal forces only), object frame: G^fs = unit * normalForces + this - loads.
    Eigen::Vector3d tangentialWrench = Eigen::Vector3d::Zero();

    int count() const { return static_cast<int>(contacts.size()); }
};

ContactWrenches contactWrenches(const Grasp& grasp);

/// The grasp with the normal forces replaced, in the order of contactWrenches.
Grasp withNormalForces(const Grasp& grasp, const std::vector<ContactRef>& contacts, const Eigen::VectorXd& forces);

} // namespace prehensile
