#include "mechanics/FingerEnergyFunction.h"

#include "model/JointCoupling.h"
#include "model/Tolerances.h"

#include "geometry/Kinematics.h"
#include "mechanics/ContactJacobian.h"

#include <Eigen/Cholesky>
#include <array>
#include <numbers>

namespace prehensile {

namespace {

constexpr int maxJoints = GraspLimits::maxJoints;

/// exp(beta xi) of a joint: A_r(beta) or A_t(beta u1), eqs. (1)-(2).
Transform2 jointMotion(bool revolute, double beta)
{
    return revolute ? rotation(beta) : translation(Eigen::Vector2d(beta, 0.0));
}

} // namespace

FingerEnergyFunction::FingerEnergyFunction(const Grasp& grasp, int fingerIndex)
{
    const Finger& finger = grasp.fingers.at(static_cast<std::size_t>(fingerIndex));
    objectPose_ = fromPose(grasp.objectPose);
    base_ = fromPose(finger.base);
    const FingerFrames drawn = fingerFrames(finger);
    const FingerJacobians jac = fingerJacobians(finger, objectPose_);
    const Transform2 objectInverse = rigidInverse(objectPose_);
    const Transform2 flip = rotation(std::numbers::pi);
    energyScale_ = 0.0;

    auto addContact = [&](const Contact& c, int joint, const Transform2& lfDrawn) {
        ContactTerm t;
        t.joint = joint;
        t.kappaObject = c.kappaObject;
        t.kappaFinger = c.kappaFinger;
        t.surfaceStiffness = c.surfaceStiffness;
        t.preForce = Eigen::Vector3d(-c.normalForce, -c.tangentialForce, 0.0);
        t.onLink = contactFrameOnLink(c);
        t.objectContact = objectInverse * lfDrawn * flip; // eq. (16)
        contacts_.push_back(t);
        energyScale_ +=
            c.normalForce * c.normalForce / std::max(c.surfaceStiffness(0, 0), tolerances::divisionFloor) +
            c.tangentialForce * c.tangentialForce / std::max(c.surfaceStiffness(1, 1), tolerances::divisionFloor);
    };
    for (std::size_t k = 0; k < finger.baseContacts.size(); ++k) {
        addContact(finger.baseContacts[k], -1, drawn.baseContacts[k]);
    }
    double previousLength = 0.0;
    for (std::size_t j = 0; j < finger.joints.size(); ++j) {
        const Joint& joint = finger.joints[j];
        JointTerm t;
        t.revolute = joint.type == JointType::Revolute;
        t.twist = t.revolute ? Twist2(0.0, 0.0, 1.0) : Twist2(1.0, 0.0, 0.0);
        // The joint frame at q0 in the previous one: A_t(L u1) A_r(offset) A(q0), eqs. (1)-(2).
        t.fromParent = translation(Eigen::Vector2d(previousLength, 0.0)) * rotation(joint.offsetAngle) *
                       jointMotion(t.revolute, joint.initialValue);
        t.stiffness = joint.stiffness;
        t.preTorque = jac.jointTorques(static_cast<Eigen::Index>(j));
        joints_.push_back(t);
        energyScale_ += t.preTorque * t.preTorque / joint.stiffness;
        previousLength = joint.link.length;
        for (std::size_t k = 0; k < joint.link.contacts.size(); ++k) {
            addContact(joint.link.contacts[k], static_cast<int>(j), drawn.linkContacts[j][k]);
        }
    }
    if (hasJointCoupling(finger)) {
        coupling_ = jointCoupling(finger);
    }
    if (!(energyScale_ > 0.0)) {
        energyScale_ = 1.0;
    }
    constrained_ = hasConstrainedContacts(jac);
    const int m = internalSize();
    freeBasis_ = constrained_ ? freeCoordinateBasis(jac, m) : Eigen::MatrixXd::Identity(m, m);
}

bool FingerEnergyFunction::condense(const Eigen::MatrixXd& h, Eigen::Matrix3d& reduced, Eigen::MatrixXd* q) const
{
    const int m = internalSize();
    reduced = h.topLeftCorner<3, 3>();
    if (q != nullptr) {
        q->setZero(3, m);
    }
    const Eigen::MatrixXd& t = freeBasis_;
    if (t.cols() == 0) {
        return true;
    }
    const Eigen::MatrixXd hww = constrained_ ? Eigen::MatrixXd(t.transpose() * h.bottomRightCorner(m, m) * t)
                                             : Eigen::MatrixXd(h.bottomRightCorner(m, m));
    const Eigen::MatrixXd hwe = constrained_ ? Eigen::MatrixXd(t.transpose() * h.bottomLeftCorner(m, 3))
                                             : Eigen::MatrixXd(h.bottomLeftCorner(m, 3));
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(hww);
    const Eigen::MatrixXd x = ldlt.solve(hwe);
    reduced -= hwe.transpose() * x;
    if (q != nullptr) {
        *q = constrained_ ? Eigen::MatrixXd(-(t * x).transpose()) : Eigen::MatrixXd(-x.transpose());
    }
    return ldlt.info() == Eigen::Success && (ldlt.vectorD().array() > 0.0).all();
}

double FingerEnergyFunction::evaluate(const Eigen::Vector3d& eps, const Eigen::VectorXd& w, Eigen::VectorXd* gradient,
                                      Eigen::MatrixXd* hessian, Eigen::Matrix3Xd* forces) const
{
    if (forces != nullptr) {
        forces->resize(3, static_cast<Eigen::Index>(contacts_.size()));
    }
    const int na = alphaCount();
    const int n = jointCount();
    const int nz = size();
    if (gradient != nullptr) {
        gradient->setZero(nz);
    }
    if (hessian != nullptr) {
        hessian->setZero(nz, nz);
    }
    const bool derivatives = gradient != nullptr || hessian != nullptr;

    // Joint frames after the motion beta: ^bA_ij(beta) = ^bA_i,j-1(beta) D_j exp(beta_j xi_j).
    std::array<Transform2, maxJoints> frames;
    double energy = 0.0;
    for (int k = 0; k < n; ++k) {
        const JointTerm& jt = joints_[static_cast<std::size_t>(k)];
        const double beta = w(na + k);
        const Transform2& parent = k == 0 ? base_ : frames[static_cast<std::size_t>(k - 1)];
        frames[static_cast<std::size_t>(k)] = parent * jt.fromParent * jointMotion(jt.revolute, beta);
        // eqs. (6)-(7) relative to beta = 0
        energy += jt.preTorque * beta + 0.5 * jt.stiffness * beta * beta;
        if (gradient != nullptr) {
            (*gradient)(3 + na + k) += jt.preTorque + jt.stiffness * beta;
        }
        if (hessian != nullptr) {
            (*hessian)(3 + na + k, 3 + na + k) += jt.stiffness;
        }
    }
    if (coupling_.size() > 0) { // 1/2 beta^T K_c beta, its springs without pre-torque
        const Eigen::VectorXd beta = w.segment(na, n);
        const Eigen::VectorXd kb = coupling_ * beta;
        energy += 0.5 * beta.dot(kb);
        if (gradient != nullptr) {
            gradient->segment(3 + na, n) += kb;
        }
        if (hessian != nullptr) {
            hessian->block(3 + na, 3 + na, n, n) += coupling_;
        }
    }

    const Transform2 flipInverse = rotation(-std::numbers::pi);
    const Transform2 objectNow = objectPose_ * translationRotation(eps.x(), eps.y(), eps.z());
    const Transform2 epsRotation = rotation(eps.z());
    constexpr int maxColumns = maxJoints + 5;
    Eigen::Matrix<double, 3, maxColumns> eta;
    std::array<int, maxColumns> index{};
    for (std::size_t c = 0; c < contacts_.size(); ++c) {
        const ContactTerm& ct = contacts_[c];
        const int alphaO = 3 + 2 * static_cast<int>(c);
        const Transform2 lf = (ct.joint < 0 ? base_ : frames[static_cast<std::size_t>(ct.joint)]) * ct.onLink;
        const Transform2 slideF = rigidInverse(surfaceSlide(ct.kappaFinger, w(alphaO - 3 + 1)));
        const Transform2 afterObject = flipInverse * slideF; // A_r(pi)^-1 A_Cf(alpha_f)^-1
        const Transform2 y = ct.objectContact * surfaceSlide(ct.kappaObject, w(alphaO - 3)) * afterObject;
        const Transform2 x = objectNow * y;
        // eq. (17): A_tr(q_dp) = Lf(beta)^-1 A_bo A_tr(eps) ^oA_Lo A_Co(alpha_o) A_r(pi)^-1 A_Cf(alpha_f)^-1
        const Transform2 t = rigidInverse(lf) * x;
        const Eigen::Vector3d qdp = poseCoordinates(t);
        const Eigen::Vector3d force = ct.preForce + ct.surfaceStiffness * qdp; // f = tau_p + S_p q_dp
        energy += ct.preForce.dot(qdp) + 0.5 * qdp.dot(ct.surfaceStiffness * qdp);
        if (forces != nullptr) {
            forces->col(static_cast<Eigen::Index>(c)) = force;
        }
        if (!derivatives) {
            continue;
        }

        // Twists eta_m of the factors in product order, each in the frame of the product's end.
        int count = 0;
        const Transform2 xInverse = rigidInverse(x);
        for (int k = ct.joint; k >= 0; --k) {
            // d Lf^-1 = -Lf^-1 (d Lf Lf^-1): eta = -Ad(X^-1 ^bA_ik) xi_k
            eta.col(count) =
                -adjoint(xInverse * frames[static_cast<std::size_t>(k)], joints_[static_cast<std::size_t>(k)].twist);
            index[static_cast<std::size_t>(count++)] = 3 + na + k;
        }
        const Transform2 afterTranslation = rigidInverse(epsRotation * y);
        eta.col(count) = adjoint(afterTranslation, Twist2(1.0, 0.0, 0.0));
        index[static_cast<std::size_t>(count++)] = 0;
        eta.col(count) = adjoint(afterTranslation, Twist2(0.0, 1.0, 0.0));
        index[static_cast<std::size_t>(count++)] = 1;
        eta.col(count) = adjoint(rigidInverse(y), Twist2(0.0, 0.0, 1.0));
        index[static_cast<std::size_t>(count++)] = 2;
        // Sliding along a surface of curvature kappa: the twist (0, 1, kappa), eqs. (14)-(15).
        eta.col(count) = adjoint(rigidInverse(afterObject), Twist2(0.0, 1.0, ct.kappaObject));
        index[static_cast<std::size_t>(count++)] = alphaO;
        eta.col(count) = Twist2(0.0, -1.0, -ct.kappaFinger);
        index[static_cast<std::size_t>(count++)] = alphaO + 1;

        const Eigen::Matrix2d r = t.topLeftCorner<2, 2>();
        Eigen::Matrix<double, 3, maxColumns> jc; // d q_dp / dz_m = (R v_m, omega_m)
        jc.leftCols(count).topRows<2>() = r * eta.leftCols(count).topRows<2>();
        jc.leftCols(count).row(2) = eta.leftCols(count).row(2);
        if (gradient != nullptr) {
            for (int m = 0; m < count; ++m) {
                (*gradient)(index[static_cast<std::size_t>(m)]) += force.dot(jc.col(m));
            }
        }
        if (hessian != nullptr) {
            const Eigen::Vector2d u = r.transpose() * force.head<2>(); // the surface force in the end frame
            Eigen::Matrix<double, 3, maxColumns> sj;
            sj.leftCols(count) = ct.surfaceStiffness * jc.leftCols(count);
            for (int a = 0; a < count; ++a) {
                const int ia = index[static_cast<std::size_t>(a)];
                for (int b = a; b < count; ++b) {
                    const int ib = index[static_cast<std::size_t>(b)];
                    // J^T S_p J + f^T d2 q_dp: omega_a (-u_x v_y,b + u_y v_x,b), a before b
                    const double value =
                        jc.col(a).dot(sj.col(b)) + eta(2, a) * (-u.x() * eta(1, b) + u.y() * eta(0, b));
                    (*hessian)(ia, ib) += value;
                    if (b != a) {
                        (*hessian)(ib, ia) += value;
                    }
                }
            }
        }
    }
    return energy;
}

} // namespace prehensile
