#pragma once

#include "geometry/Transform2.h"
#include "mechanics/Analysis.h"
#include "model/Finger.h"
#include "model/JointCoupling.h"

#include <Eigen/Core>
#include <array>
#include <vector>

namespace prehensile {

/// The first-order motion of one contact's surface deformation q_dp of eq. (17) in the finger's
/// coordinates z = (eps, alpha, beta): column k is the twist, in the finger contact frame Lf,
/// that variable k produces. The constraint, eq. (17), is a product of one-parameter exponentials in
/// the order beta_j, ..., beta_1, eps_x, eps_y, eps_zeta, alpha_o, alpha_f, which fixes the
/// second-order terms (see assembleEnergyHessian).
struct ContactJacobian {
    static constexpr int maxColumns = 5 + 10; // eps (3), alpha (2), up to 10 joints
    using Columns = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, maxColumns>;

    ContactRef ref;
    int alphaIndex = 0;           ///< index of alpha_o in w (alpha_f is the next one)
    double normalForce = 0.0;     ///< -f_x > 0
    double tangentialForce = 0.0; ///< f_t = -f_y, rolling and sticking contacts only
    ContactModel model = ContactModel::Sliding;
    Eigen::Matrix3d surfaceStiffness = Eigen::Matrix3d::Identity();
    std::array<bool, 3> rigid{false, false, false}; ///< Contact::rigid
    Columns twists;                                 ///< 3 x count, in product order
    std::array<int, maxColumns> index{};            ///< z index of each column
    int count = 0;
};

struct FingerJacobians {
    std::vector<ContactJacobian> contacts;
    Eigen::Vector3d wrench = Eigen::Vector3d::Zero(); ///< G_i^fs, eq. (29)
    Eigen::VectorXd jointTorques;                     ///< tau_a, eq. (27)
};

/// Contact Jacobians of a finger in its drawn configuration, with G_i and the joint torques
/// (eqs. (27), (29) with tau_p = (f_x, f_y, 0): f_y is a rolling or sticking contact's friction).
FingerJacobians fingerJacobians(const Finger& finger, const Transform2& objectPose);

/// fingerJacobians into out, reusing its storage: analyze() keeps one per thread, so that a
/// drag event allocates no contact list.
void fingerJacobiansInto(const Finger& finger, const Transform2& objectPose, FingerJacobians& out);

/// Sets u ((3 + w) square) to U_zz (eq. (24), Appendix B in general form) of the finger: for each
/// contact, J^T S_p J plus the pre-force term -f_x omega_a v_y,b over every pair of variables with a
/// before b in the product (a = b included), plus the joint stiffness K_q = diag(s_a) + the coupling
/// (model/JointCoupling.h).
void assembleEnergyHessian(const Finger& finger, const FingerJacobians& jac, Eigen::MatrixXd& u);

/// assembleEnergyHessian for any dense matrix type (fixed maximum sizes avoid the heap). Without
/// surfaceSprings the J^T S_p J terms are left out: K_0 of the compliance form (Analyze.cpp).
/// Without mirror, each off-diagonal term of U_zz is left split between u(i, j) and u(j, i), for a
/// caller that reads u(i, j) + u(j, i) (the joint springs on the diagonal are added either way).
template <class Matrix>
void assembleEnergyHessianInto(const Finger& finger, const FingerJacobians& jac, Matrix& u, bool surfaceSprings = true,
                               bool mirror = true)
{
    // Each pair's term goes to one of its two mirrored entries, from local copies of the columns
    // (no store into u can alias them, so they stay in registers), and the two triangles are added
    // at the end: half the scattered updates of writing both.
    u.setZero();
    constexpr int maxColumns = ContactJacobian::maxColumns;
    for (const ContactJacobian& cj : jac.contacts) {
        const int count = cj.count;
        const Eigen::Matrix3d& s = cj.surfaceStiffness;
        // Pre-force term: tau_p^T d2 q_dp / dz_a dz_b = omega_a (-f_x v_y,b + f_y v_x,b) for a
        // before b, from the second-order expansion of the product of exponentials
        // (q_dp ~ (A_02, A_12, A_10)); f_y = -f_t = 0 but at rolling and sticking contacts.
        const double force = cj.normalForce;      // -f_x
        const double shear = -cj.tangentialForce; // f_y
        double t0[maxColumns], t1[maxColumns], t2[maxColumns];
        double s0[maxColumns], s1[maxColumns], s2[maxColumns]; // S_p J + the pre-force term in s2
        int index[maxColumns];
        for (int b = 0; b < count; ++b) {
            const double x = cj.twists(0, b);
            const double y = cj.twists(1, b);
            const double w = cj.twists(2, b);
            t0[b] = x;
            t1[b] = y;
            t2[b] = w;
            // -f_x v_y,b + f_y v_x,b depends on b alone, and multiplies omega_a = t2[a] as (S_p J)_2b does.
            const double pre = force * y + shear * x;
            if (surfaceSprings) {
                s0[b] = s(0, 0) * x + s(0, 1) * y + s(0, 2) * w;
                s1[b] = s(1, 0) * x + s(1, 1) * y + s(1, 2) * w;
                s2[b] = s(2, 0) * x + s(2, 1) * y + s(2, 2) * w + pre;
            } else {
                s0[b] = 0.0;
                s1[b] = 0.0;
                s2[b] = pre;
            }
            index[b] = cj.index[static_cast<std::size_t>(b)];
        }
        for (int a = 0; a < count; ++a) {
            const int ia = index[a];
            const double xa = t0[a];
            const double ya = t1[a];
            const double wa = t2[a];
            for (int b = a; b < count; ++b) {
                // J^T S_p J + pre-force term, a before b
                u(ia, index[b]) += xa * s0[b] + ya * s1[b] + wa * s2[b];
            }
        }
    }
    const int size = static_cast<int>(u.rows());
    for (int j = 0; j < size && mirror; ++j) {
        for (int i = j + 1; i < size; ++i) {
            const double sum = u(i, j) + u(j, i);
            u(i, j) = sum;
            u(j, i) = sum;
        }
    }
    const int betaBase = size - static_cast<int>(finger.joints.size());
    for (std::size_t k = 0; k < finger.joints.size(); ++k) {
        u(betaBase + static_cast<int>(k), betaBase + static_cast<int>(k)) += finger.joints[k].stiffness;
    }
    if (hasJointCoupling(finger)) {
        // K_c + sum k_t r r^T (model/JointCoupling.h); unmirrored, each pair once, in the lower triangle
        forEachJointCoupling(finger, [&u, betaBase, mirror](int a, int b, double v) {
            if (mirror || a >= b) {
                u(betaBase + a, betaBase + b) += v;
            }
        });
    }
}

/// J_c [I; Q^T]: the first-order surface deformation of the contact per object displacement,
/// with the finger's alpha and beta following it (row r gives b_sp for S_p(r, r)).
Eigen::Matrix3d contactDeformationJacobian(const ContactJacobian& cj, const Eigen::MatrixXd& q, int contactCount);

/// Row `row` of S_p J_c [I; Q^T] (transposed): d f_row / d eps of the contact's surface force,
/// with the finger following eps at first order. The same sums for every caller.
Eigen::Vector3d contactForceRate(const ContactJacobian& cj, const Eigen::MatrixXd& q, int row);

/// Whether any contact of the finger rolls or sticks: its w then has constrained coordinates.
bool hasConstrainedContacts(const FingerJacobians& jac);

/// The free coordinates of a finger's w (docs/analysis.md, "Contact models"): w = T w_free, with one
/// column of T per free coordinate. A sliding contact keeps alpha_o and alpha_f, a rolling one
/// keeps one coordinate r with alpha_o = -r and alpha_f = r, a sticking one none; every beta is
/// free. m = dim w.
Eigen::MatrixXd freeCoordinateBasis(const FingerJacobians& jac, int m);

/// freeCoordinateBasis into t, reusing its storage where the size is the same (analyze() runs on
/// every drag event).
void freeCoordinateBasisInto(const FingerJacobians& jac, int m, Eigen::MatrixXd& t);

} // namespace prehensile
