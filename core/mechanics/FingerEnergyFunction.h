#pragma once

#include "geometry/Transform2.h"
#include "model/Grasp.h"

#include <Eigen/Core>
#include <vector>

namespace prehensile {

/// The explicit energy U_iq of one finger, eq. (20), at any displacement z = (eps_o, w),
/// w = (alpha_o, alpha_f per contact in the order of FingerAnalysis::contacts, then beta per
/// joint), relative to its value at z = 0, with its exact gradient and Hessian.
///
/// The contact constraint, eq. (17), is a product of one-parameter exponentials in the order
/// beta_j, ..., beta_1, eps_x, eps_y, eps_zeta, alpha_o, alpha_f (docs/analysis.md). About any
/// z the same holds with the twists eta_m = Ad(tail_m^-1) xi_m of the factors after m, so
///   A_tr(q_dp)(z + dz) = A_tr(q_dp)(z) exp(dz_1 eta_1) ... exp(dz_N eta_N),
/// which gives d q_dp / dz_m = (R v_m, omega_m) and, for a before b in the product (and a = b),
/// d2 q_dp / dz_a dz_b = (omega_a R (-v_y,b, v_x,b), 0), R the rotation of A_tr(q_dp). With the
/// surface force f = tau_p + S_p q_dp and the joint torques tau_a + s_a beta:
///   U_p - U_p(0) = tau_p^T q_dp + 1/2 q_dp^T S_p q_dp            (eq. (8), q_cp = S_p^-1 tau_p)
///   U_a - U_a(0) = tau_a beta + 1/2 s_a beta^2                     (eqs. (6)-(7), q_ca = tau_a / s_a)
/// Writing the energy relative to z = 0 keeps the small changes of a large motion free of the
/// cancellation a difference of two absolute energies would suffer. At z = 0 the Hessian is U_zz
/// of eq. (24); fingerEnergy (Energy.h) is the independent reference the tests compare with.
class FingerEnergyFunction {
public:
    FingerEnergyFunction(const Grasp& grasp, int finger);

    int alphaCount() const { return 2 * static_cast<int>(contacts_.size()); }
    int jointCount() const { return static_cast<int>(joints_.size()); }
    /// dim w = alphaCount + jointCount.
    int internalSize() const { return alphaCount() + jointCount(); }
    /// dim z = 3 + dim w.
    int size() const { return 3 + internalSize(); }

    /// U_iq(eps, w) - U_iq(0, 0), J. With gradient and/or hessian given, they are resized to
    /// dim z (and dim z square) and filled with the derivatives over z = (eps, w).
    /// With forces given, it is resized to 3 x contacts and column c filled with the surface force
    /// f = tau_p + S_p q_dp of contact c in its frame Lf (f_x < 0 presses; -f_x is the normal force).
    double evaluate(const Eigen::Vector3d& eps, const Eigen::VectorXd& w, Eigen::VectorXd* gradient = nullptr,
                    Eigen::MatrixXd* hessian = nullptr, Eigen::Matrix3Xd* forces = nullptr) const;

    /// Whether a contact rolls or sticks, so that only some w are free (ContactModel).
    bool constrained() const { return constrained_; }
    /// w = T w_free (freeCoordinateBasis in ContactJacobian.h): dim w x dim w_free; the identity
    /// when nothing is constrained. Rolling and sticking are holonomic in the plane (equal arc
    /// lengths, fixed material points), so the same T holds for large motions.
    const Eigen::MatrixXd& freeBasis() const { return freeBasis_; }

    /// The finger's part of the reduced Hessian at an energy minimum, from a Hessian h of evaluate:
    /// U_ee - U_ew T (T^T U_ww T)^-1 T^T U_we, and, with q given, Q = -(T (T^T U_ww T)^-1 T^T U_we)^T
    /// (3 x dim w, eq. (30)). False when T^T U_ww T is not positive definite (then reduced is
    /// the Schur complement still, but no minimum exists).
    bool condense(const Eigen::MatrixXd& h, Eigen::Matrix3d& reduced, Eigen::MatrixXd* q = nullptr) const;

    /// A typical size of the finger's spring energies, sum of f^2 / S_p,xx and tau_a^2 / s_a (J),
    /// for relative tolerances; never zero.
    double energyScale() const { return energyScale_; }

private:
    struct ContactTerm {
        int joint = -1;                   ///< link carrying the contact, -1: the finger base
        double kappaObject = 0.0;         ///< kappa_o, 1/m
        double kappaFinger = 0.0;         ///< kappa_f, 1/m
        Eigen::Matrix3d surfaceStiffness; ///< S_p
        Eigen::Vector3d preForce;         ///< tau_p = (f_x, f_y, 0), f_x < 0, eq. (26)
        Transform2 onLink;                ///< Lf in the frame of its link (or of the base)
        Transform2 objectContact;         ///< ^oA_Lo, eq. (16), from the drawn configuration
    };
    struct JointTerm {
        Transform2 fromParent; ///< joint frame (at q0) in the previous joint frame (or the base)
        Twist2 twist;          ///< (0, 0, 1) revolute, (1, 0, 0) prismatic, eq. (2)
        bool revolute = true;
        double stiffness = 1.0; ///< s_a
        double preTorque = 0.0; ///< tau_a, eq. (27)
    };

    Transform2 base_;
    Transform2 objectPose_;
    std::vector<ContactTerm> contacts_;
    std::vector<JointTerm> joints_;
    Eigen::MatrixXd coupling_; ///< K_c + sum k_t r r^T (model/JointCoupling.h); 0 x 0 without
    double energyScale_ = 1.0;
    bool constrained_ = false;
    Eigen::MatrixXd freeBasis_;
};

} // namespace prehensile
