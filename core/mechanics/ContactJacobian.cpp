#include "mechanics/ContactJacobian.h"

#include "geometry/Kinematics.h"

#include <array>

namespace prehensile {

namespace {

/// Joint frames of a finger in the drawn configuration, without the heap (analyze() runs on
/// every drag event). Same result as fingerFrames(finger).joints.
using JointFrames = std::array<Transform2, GraspLimits::maxJoints>;

void jointFramesOf(const Finger& finger, const Transform2& base, JointFrames& frames)
{
    Transform2 end = base;
    for (std::size_t j = 0; j < finger.joints.size() && j < frames.size(); ++j) {
        const Joint& joint = finger.joints[j];
        frames[j] = jointFrame(end, joint, joint.initialValue);
        end = frames[j] * translation(Eigen::Vector2d(joint.link.length, 0.0));
    }
}

void fillContact(ContactJacobian& cj, const Contact& contact, const Transform2& lf, const Transform2& objectPose,
                 const JointFrames& frames, const Finger& finger, int linkJoint, int contactCount)
{
    cj.normalForce = contact.normalForce;
    cj.tangentialForce = contact.tangentialForce;
    cj.model = contact.model;
    cj.surfaceStiffness = contact.surfaceStiffness;
    cj.rigid = contact.rigid;
    const int joints = linkJoint + 1; // joints 0..linkJoint move this contact
    cj.count = joints + 5;
    cj.twists.resize(3, cj.count);
    const Transform2 lfInverse = rigidInverse(lf);
    const int betaBase = 3 + 2 * contactCount;
    int col = 0;
    // beta_j ... beta_1: Lf0^-1(beta) puts J_k(-beta_k) in the frame of joint k.
    for (int k = linkJoint; k >= 0; --k) {
        const Transform2 g = lfInverse * frames[static_cast<std::size_t>(k)];
        const bool revolute = finger.joints[static_cast<std::size_t>(k)].type == JointType::Revolute;
        const Twist2 xi = revolute ? Twist2(0.0, 0.0, 1.0) : Twist2(1.0, 0.0, 0.0);
        cj.twists.col(col) = -adjoint(g, xi);
        cj.index[static_cast<std::size_t>(col)] = betaBase + k;
        ++col;
    }
    // eps: A_tr(eps) acts in the object frame, eq. (13), which sits at Lf^-1 A_bo.
    const Transform2 g = lfInverse * objectPose;
    for (int e = 0; e < 3; ++e) {
        cj.twists.col(col) = adjoint(g, Twist2::Unit(e));
        cj.index[static_cast<std::size_t>(col)] = e;
        ++col;
    }
    // alpha_o: A_Co(alpha_o) in Lo = Lf A_r(pi): twist (0, 1, kappa_o) rotated by pi.
    cj.twists.col(col) = Twist2(0.0, -1.0, contact.kappaObject);
    cj.index[static_cast<std::size_t>(col)] = 3 + cj.alphaIndex;
    ++col;
    // alpha_f: A_Cf(alpha_f)^-1 in Lf.
    cj.twists.col(col) = Twist2(0.0, -1.0, -contact.kappaFinger);
    cj.index[static_cast<std::size_t>(col)] = 3 + cj.alphaIndex + 1;
}

} // namespace

FingerJacobians fingerJacobians(const Finger& finger, const Transform2& objectPose)
{
    FingerJacobians out;
    fingerJacobiansInto(finger, objectPose, out);
    return out;
}

void fingerJacobiansInto(const Finger& finger, const Transform2& objectPose, FingerJacobians& out)
{
    out.wrench.setZero();
    // The base's sine and cosine once: the joint frames start from it too.
    const Transform2 base = fromPose(finger.base);
    JointFrames frames;
    jointFramesOf(finger, base, frames);
    int contactCount = static_cast<int>(finger.baseContacts.size());
    for (const Joint& j : finger.joints) {
        contactCount += static_cast<int>(j.link.contacts.size());
    }
    const int n = static_cast<int>(finger.joints.size());
    out.contacts.resize(static_cast<std::size_t>(contactCount));
    out.jointTorques = Eigen::VectorXd::Zero(n);
    int c = 0;
    auto add = [&](const Contact& contact, const Transform2& lf, int joint, int index) {
        ContactJacobian& cj = out.contacts[static_cast<std::size_t>(c)];
        cj.ref = {0, joint, index};
        cj.alphaIndex = 2 * c;
        fillContact(cj, contact, lf, objectPose, frames, finger, joint, contactCount);
        const double fx = -contact.normalForce;
        const double fy = -contact.tangentialForce; // the link surface's own force, as f_x = -normalForce
        // eq. (29): G_i = sum W f, i.e. U_eps = J_eps^T tau_p with tau_p = (f_x, f_y, 0)
        const int joints = joint + 1;
        for (int e = 0; e < 3; ++e) {
            out.wrench(e) += fx * cj.twists(0, joints + e) + fy * cj.twists(1, joints + e);
        }
        // eq. (27): tau_a,k = -tau_p^T J_beta_k, so that dU/dbeta_k = 0
        for (int col = 0; col < joints; ++col) {
            const int k = cj.index[static_cast<std::size_t>(col)] - (3 + 2 * contactCount);
            out.jointTorques(k) -= fx * cj.twists(0, col) + fy * cj.twists(1, col);
        }
        ++c;
    };
    for (std::size_t k = 0; k < finger.baseContacts.size(); ++k) {
        add(finger.baseContacts[k], base * contactFrameOnLink(finger.baseContacts[k]), -1, static_cast<int>(k));
    }
    for (std::size_t j = 0; j < finger.joints.size(); ++j) {
        const auto& contacts = finger.joints[j].link.contacts;
        for (std::size_t k = 0; k < contacts.size(); ++k) {
            add(contacts[k], frames[j] * contactFrameOnLink(contacts[k]), static_cast<int>(j), static_cast<int>(k));
        }
    }
}

void assembleEnergyHessian(const Finger& finger, const FingerJacobians& jac, Eigen::MatrixXd& u)
{
    assembleEnergyHessianInto(finger, jac, u);
}

Eigen::Matrix3d contactDeformationJacobian(const ContactJacobian& cj, const Eigen::MatrixXd& q, int /*contactCount*/)
{
    Eigen::Matrix3d jm = Eigen::Matrix3d::Zero();
    for (int col = 0; col < cj.count; ++col) {
        const int idx = cj.index[static_cast<std::size_t>(col)];
        if (idx < 3) {
            jm.col(idx) += cj.twists.col(col);
        } else {
            // d w / d eps = Q^T: column idx-3 of Q is dw_k / d eps. Element by element (the same
            // products and sums as the outer product): Eigen's dynamic-size outer product costs
            // more than these nine multiplications.
            for (int e = 0; e < 3; ++e) {
                const double qe = q.coeff(e, idx - 3);
                for (int r = 0; r < 3; ++r) {
                    jm(r, e) += cj.twists(r, col) * qe;
                }
            }
        }
    }
    return jm;
}

bool hasConstrainedContacts(const FingerJacobians& jac)
{
    for (const ContactJacobian& cj : jac.contacts) {
        if (cj.model != ContactModel::Sliding) {
            return true;
        }
    }
    return false;
}

Eigen::MatrixXd freeCoordinateBasis(const FingerJacobians& jac, int m)
{
    const int nc = static_cast<int>(jac.contacts.size());
    int free = m - 2 * nc;
    for (const ContactJacobian& cj : jac.contacts) {
        free += cj.model == ContactModel::Sliding ? 2 : cj.model == ContactModel::Rolling ? 1 : 0;
    }
    Eigen::MatrixXd t = Eigen::MatrixXd::Zero(m, free);
    int col = 0;
    for (const ContactJacobian& cj : jac.contacts) {
        switch (cj.model) {
        case ContactModel::Sliding:
            t(cj.alphaIndex, col++) = 1.0;
            t(cj.alphaIndex + 1, col++) = 1.0;
            break;
        case ContactModel::Rolling:
            // Equal arc lengths along both surfaces; the frames' y axes are opposite.
            t(cj.alphaIndex, col) = -1.0;
            t(cj.alphaIndex + 1, col++) = 1.0;
            break;
        case ContactModel::Sticking:
            break;
        }
    }
    for (int k = 2 * nc; k < m; ++k) {
        t(k, col++) = 1.0;
    }
    return t;
}

} // namespace prehensile
