#include "mechanics/ContactJacobian.h"

#include "geometry/Kinematics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace prehensile {

namespace {

/// A planar rigid transform as (cos, sin, x, y): the analysis composes a few per contact, and a
/// product of these takes 8 multiplications where one of 3 x 3 homogeneous matrices (Transform2)
/// takes 27. The same transforms as Kinematics' jointFrame and contactFrameOnLink, to rounding.
struct Rigid {
    // No default values: an array of frames to be filled is not first filled with identities.
    double c;
    double s;
    double x;
    double y;

    Rigid operator*(const Rigid& b) const
    {
        return {c * b.c - s * b.s, s * b.c + c * b.s, (c * b.x - s * b.y) + x, (s * b.x + c * b.y) + y};
    }
    Rigid inverse() const { return {c, -s, -(c * x + s * y), s * x - c * y}; }
    /// *this * Rigid{1, 0, d, 0}, a slide by d along the frame's x axis: 2 of the product's 8 multiplications.
    Rigid slid(double d) const { return {c, s, c * d + x, s * d + y}; }
};

/// Column col of twists = (a, b, w), entry by entry: a Twist2 built on the stack and copied
/// would be stored as scalars and read back as a pair, which the processor cannot forward.
void setTwist(ContactJacobian::Columns& twists, int col, double a, double b, double w)
{
    twists(0, col) = a;
    twists(1, col) = b;
    twists(2, col) = w;
}

Rigid turn(double angle)
{
    // cos(+-0) = 1 and sin(+-0) = +-0 exactly, as rotation() has them.
    return angle == 0.0 ? Rigid{1.0, angle, 0.0, 0.0} : Rigid{std::cos(angle), std::sin(angle), 0.0, 0.0};
}

Rigid rigidOf(const Transform2& a)
{
    return {a(0, 0), a(1, 0), a(0, 2), a(1, 2)};
}

/// contactFrameOnLink's frame of an untilted contact at the link origin.
Rigid untilted(Side side)
{
    Contact c;
    c.side = side;
    return rigidOf(contactFrameOnLink(c));
}

/// contactFrameOnLink as a Rigid.
Rigid contactOnLink(const Contact& contact)
{
    const double sign = contact.side == Side::Left ? 1.0 : -1.0;
    if (contact.normalTilt == 0.0) {
        // The quarter turn once per process, contactFrameOnLink's own.
        static const Rigid left = untilted(Side::Left);
        static const Rigid right = untilted(Side::Right);
        Rigid a = contact.side == Side::Left ? left : right;
        a.x = contact.position;
        a.y = sign * contact.surfaceOffset;
        return a;
    }
    Rigid a = turn(sign * std::numbers::pi / 2.0 + contact.normalTilt);
    a.x = contact.position;
    a.y = sign * contact.surfaceOffset;
    return a;
}

/// Joint frames of a finger in the drawn configuration, without the heap (analyze() runs on
/// every drag event): fingerFrames(finger).joints, to rounding.
using JointFrames = std::array<Rigid, GraspLimits::maxJoints>;

void jointFramesOf(const Finger& finger, const Rigid& base, JointFrames& frames)
{
    Rigid end = base;
    const std::size_t count = std::min(finger.joints.size(), frames.size());
    for (std::size_t j = 0; j < count; ++j) {
        const Joint& joint = finger.joints[j];
        // Most joints have no offset: A_r(0) is skipped (no sine and cosine).
        const Rigid placed = joint.offsetAngle == 0.0 ? end : end * turn(joint.offsetAngle);
        const Rigid frame =
            joint.type == JointType::Revolute ? placed * turn(joint.initialValue) : placed.slid(joint.initialValue);
        frames[j] = frame;
        end = frame.slid(joint.link.length);
    }
}

void fillContact(ContactJacobian& cj, const Contact& contact, const Rigid& lf, const Rigid& objectPose,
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
    const Rigid lfInverse = lf.inverse();
    const int betaBase = 3 + 2 * contactCount;
    int col = 0;
    // beta_j ... beta_1: Lf0^-1(beta) puts J_k(-beta_k) in the frame of joint k.
    for (int k = linkJoint; k >= 0; --k) {
        const Rigid g = lfInverse * frames[static_cast<std::size_t>(k)];
        const bool revolute = finger.joints[static_cast<std::size_t>(k)].type == JointType::Revolute;
        // -Ad_g xi: xi = (0, 0, 1), a unit turn about g's origin, is (y, -x, 1) in g's parent
        // frame (adjoint()); xi = (1, 0, 0), a unit slide along g's x axis, is (c, s, 0).
        if (revolute) {
            setTwist(cj.twists, col, -g.y, g.x, -1.0);
        } else {
            setTwist(cj.twists, col, -g.c, -g.s, -0.0);
        }
        cj.index[static_cast<std::size_t>(col)] = betaBase + k;
        ++col;
    }
    // eps: A_tr(eps) acts in the object frame, eq. (13), which sits at Lf^-1 A_bo.
    const Rigid g = lfInverse * objectPose;
    setTwist(cj.twists, col, g.c, g.s, 0.0);      // Ad_g (1, 0, 0)
    setTwist(cj.twists, col + 1, -g.s, g.c, 0.0); // Ad_g (0, 1, 0)
    setTwist(cj.twists, col + 2, g.y, -g.x, 1.0); // Ad_g (0, 0, 1)
    for (int e = 0; e < 3; ++e) {
        cj.index[static_cast<std::size_t>(col)] = e;
        ++col;
    }
    // alpha_o: A_Co(alpha_o) in Lo = Lf A_r(pi): twist (0, 1, kappa_o) rotated by pi.
    setTwist(cj.twists, col, 0.0, -1.0, contact.kappaObject);
    cj.index[static_cast<std::size_t>(col)] = 3 + cj.alphaIndex;
    ++col;
    // alpha_f: A_Cf(alpha_f)^-1 in Lf.
    setTwist(cj.twists, col, 0.0, -1.0, -contact.kappaFinger);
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
    // The base's sine and cosine once: the joint frames start from it too.
    const Rigid baseTurn = turn(finger.base.theta);
    const Rigid basePose{baseTurn.c, baseTurn.s, finger.base.x, finger.base.y};
    const Rigid object = rigidOf(objectPose);
    JointFrames frames;
    jointFramesOf(finger, basePose, frames);
    // The sizes once, and G_i and the torques summed in locals: the stores into the contact list
    // (bools among them) could, for all the compiler knows, move the finger's vectors.
    const std::size_t baseCount = finger.baseContacts.size();
    const std::size_t jointCount = std::min(finger.joints.size(), frames.size());
    int contactCount = static_cast<int>(baseCount);
    for (std::size_t j = 0; j < jointCount; ++j) {
        contactCount += static_cast<int>(finger.joints[j].link.contacts.size());
    }
    const int n = static_cast<int>(jointCount);
    out.contacts.resize(static_cast<std::size_t>(contactCount));
    if (out.jointTorques.size() != n) {
        out.jointTorques.resize(n);
    }
    double wrench[3] = {0.0, 0.0, 0.0};
    double torques[GraspLimits::maxJoints] = {};
    const int betaBase = 3 + 2 * contactCount;
    int c = 0;
    auto add = [&](const Contact& contact, const Rigid& lf, int joint, int index) {
        ContactJacobian& cj = out.contacts[static_cast<std::size_t>(c)];
        cj.ref = {0, joint, index};
        cj.alphaIndex = 2 * c;
        fillContact(cj, contact, lf, object, frames, finger, joint, contactCount);
        const double fx = -contact.normalForce;
        const double fy = -contact.tangentialForce; // the link surface's own force, as f_x = -normalForce
        const double* t = cj.twists.data();
        // eq. (29): G_i = sum W f, i.e. U_eps = J_eps^T tau_p with tau_p = (f_x, f_y, 0)
        const int joints = joint + 1;
        for (int e = 0; e < 3; ++e) {
            wrench[e] += fx * t[3 * (joints + e)] + fy * t[3 * (joints + e) + 1];
        }
        // eq. (27): tau_a,k = -tau_p^T J_beta_k, so that dU/dbeta_k = 0
        for (int col = 0; col < joints; ++col) {
            const int k = cj.index[static_cast<std::size_t>(col)] - betaBase;
            torques[k] -= fx * t[3 * col] + fy * t[3 * col + 1];
        }
        ++c;
    };
    for (std::size_t k = 0; k < baseCount; ++k) {
        add(finger.baseContacts[k], basePose * contactOnLink(finger.baseContacts[k]), -1, static_cast<int>(k));
    }
    for (std::size_t j = 0; j < jointCount; ++j) {
        const auto& contacts = finger.joints[j].link.contacts;
        const std::size_t count = contacts.size();
        for (std::size_t k = 0; k < count; ++k) {
            add(contacts[k], frames[j] * contactOnLink(contacts[k]), static_cast<int>(j), static_cast<int>(k));
        }
    }
    out.wrench = Eigen::Vector3d(wrench[0], wrench[1], wrench[2]);
    for (int k = 0; k < n; ++k) {
        out.jointTorques(k) = torques[k];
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

Eigen::Vector3d contactForceRate(const ContactJacobian& cj, const Eigen::MatrixXd& q, int row)
{
    const double s0 = cj.surfaceStiffness(row, 0);
    const double s1 = cj.surfaceStiffness(row, 1);
    const double s2 = cj.surfaceStiffness(row, 2);
    const double* t = cj.twists.data();
    const double* qd = q.data(); // 3 x dim w, column-major: column k is d w_k / d eps
    // (S_p J_c)_row,col
    const auto rate = [&](int col) { return s0 * t[3 * col] + s1 * t[3 * col + 1] + s2 * t[3 * col + 2]; };
    double r0 = 0.0;
    double r1 = 0.0;
    double r2 = 0.0;
    // A w column (beta or alpha) enters through d w_k / d eps, an eps column directly. fillContact
    // lays the columns out as beta_j .. beta_0, eps_x, eps_y, eps_zeta, alpha_o, alpha_f: the sums
    // run in column order, as over the index of each.
    const auto throughQ = [&](int col) {
        const double w = rate(col);
        const double* qk = qd + 3 * (cj.index[static_cast<std::size_t>(col)] - 3);
        r0 += w * qk[0];
        r1 += w * qk[1];
        r2 += w * qk[2];
    };
    const int eps = cj.count - 5; // the betas come first
    for (int col = 0; col < eps; ++col) {
        throughQ(col);
    }
    r0 += rate(eps);
    r1 += rate(eps + 1);
    r2 += rate(eps + 2);
    throughQ(eps + 3);
    throughQ(eps + 4);
    return {r0, r1, r2};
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
    Eigen::MatrixXd t;
    freeCoordinateBasisInto(jac, m, t);
    return t;
}

void freeCoordinateBasisInto(const FingerJacobians& jac, int m, Eigen::MatrixXd& t)
{
    const int nc = static_cast<int>(jac.contacts.size());
    int free = m - 2 * nc;
    for (const ContactJacobian& cj : jac.contacts) {
        free += cj.model == ContactModel::Sliding ? 2 : cj.model == ContactModel::Rolling ? 1 : 0;
    }
    if (t.rows() != m || t.cols() != free) {
        t.resize(m, free);
    }
    t.setZero();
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
}

} // namespace prehensile
