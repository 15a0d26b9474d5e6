#include "mechanics/Energy.h"

#include "geometry/Kinematics.h"
#include "mechanics/ContactJacobian.h"
#include "mechanics/Load.h"
#include "model/JointCoupling.h"

#include <Eigen/Cholesky>
#include <numbers>

namespace prehensile {

int alphaCount(const Finger& finger)
{
    std::size_t contacts = finger.baseContacts.size();
    for (const Joint& j : finger.joints) {
        contacts += j.link.contacts.size();
    }
    return 2 * static_cast<int>(contacts);
}

std::vector<FingerDisplacement> zeroDisplacement(const Grasp& grasp)
{
    std::vector<FingerDisplacement> d(grasp.fingers.size());
    for (std::size_t i = 0; i < grasp.fingers.size(); ++i) {
        d[i].alpha = Eigen::VectorXd::Zero(alphaCount(grasp.fingers[i]));
        d[i].beta = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(grasp.fingers[i].joints.size()));
    }
    return d;
}

namespace {

double surfaceEnergy(const Contact& contact, const Transform2& lfNow, const Transform2& lfDrawn,
                     const Transform2& objectPose, const Eigen::Vector3d& eps, double alphaO, double alphaF)
{
    const Transform2 flip = rotation(std::numbers::pi);
    // ^oA_Lo: the object contact frame in the object frame, eq. (16), from the drawn configuration.
    const Transform2 objectContact = rigidInverse(objectPose) * lfDrawn * flip;
    // eq. (17): A_tr(q_dp) = Lf(beta)^-1 A_bo A_tr(eps) ^oA_Lo A_Co(alpha_o) A_r(pi)^-1 A_Cf(alpha_f)^-1
    const Transform2 t = rigidInverse(lfNow) * objectPose * translationRotation(eps.x(), eps.y(), eps.z()) *
                         objectContact * surfaceSlide(contact.kappaObject, alphaO) * rigidInverse(flip) *
                         rigidInverse(surfaceSlide(contact.kappaFinger, alphaF));
    const Eigen::Vector3d qdp = poseCoordinates(t);
    const Eigen::Vector3d tau(-contact.normalForce, -contact.tangentialForce, 0.0); // eq. (26)
    const Eigen::Vector3d qcp = contact.surfaceStiffness.ldlt().solve(tau);         // eq. (9)
    const Eigen::Vector3d q = qcp + qdp;
    return 0.5 * q.dot(contact.surfaceStiffness * q); // eq. (8)
}

} // namespace

double fingerEnergy(const Grasp& grasp, int fingerIndex, const Eigen::Vector3d& eps, const Eigen::VectorXd& alpha,
                    const Eigen::VectorXd& beta)
{
    return fingerEnergy(grasp, fingerIndex, eps, alpha, beta, Eigen::VectorXd::Zero(beta.size()));
}

double fingerEnergy(const Grasp& grasp, int fingerIndex, const Eigen::Vector3d& eps, const Eigen::VectorXd& alpha,
                    const Eigen::VectorXd& beta, const Eigen::VectorXd& reference)
{
    const Finger& finger = grasp.fingers.at(static_cast<std::size_t>(fingerIndex));
    const Transform2 objectPose = fromPose(grasp.objectPose);
    const FingerFrames drawn = fingerFrames(finger);
    const FingerFrames now = fingerFrames(finger, beta.size() > 0 ? beta.data() : nullptr);
    const FingerJacobians jac = fingerJacobians(finger, objectPose); // for tau_a, eq. (27)

    double energy = 0.0;
    int c = 0;
    for (std::size_t k = 0; k < finger.baseContacts.size(); ++k, ++c) {
        energy += surfaceEnergy(finger.baseContacts[k], now.baseContacts[k], drawn.baseContacts[k], objectPose, eps,
                                alpha(2 * c), alpha(2 * c + 1));
    }
    for (std::size_t j = 0; j < finger.joints.size(); ++j) {
        const Joint& joint = finger.joints[j];
        for (std::size_t k = 0; k < joint.link.contacts.size(); ++k, ++c) {
            energy += surfaceEnergy(joint.link.contacts[k], now.linkContacts[j][k], drawn.linkContacts[j][k],
                                    objectPose, eps, alpha(2 * c), alpha(2 * c + 1));
        }
        // eqs. (6)-(7): U_a = 1/2 s_a (q_ca + q_da)^2 with q_ca = tau_a / s_a
        const double qca = jac.jointTorques(static_cast<Eigen::Index>(j)) / joint.stiffness;
        const double qa = qca + beta(static_cast<Eigen::Index>(j)) - reference(static_cast<Eigen::Index>(j));
        energy += 0.5 * joint.stiffness * qa * qa;
    }
    // The coupling (joint_stiffness, tendons' k_t r r^T) adds 1/2 beta^T K beta: its springs carry no
    // pre-torque, the joints' own ones carry all of tau_a (so the equilibrium is as typed).
    if (hasJointCoupling(finger)) {
        const Eigen::MatrixXd k = jointCoupling(finger);
        const Eigen::VectorXd spring = beta - reference;
        energy += 0.5 * spring.dot(k * spring);
    }
    return energy;
}

double graspEnergy(const Grasp& grasp, const Eigen::Vector3d& eps, const std::vector<FingerDisplacement>& d)
{
    double energy = 0.0;
    for (std::size_t i = 0; i < grasp.fingers.size(); ++i) {
        energy += fingerEnergy(grasp, static_cast<int>(i), eps, d[i].alpha, d[i].beta);
    }
    return energy + loadEnergy(grasp, eps);
}

namespace {

/// S's rows of finger i times dz: the finger's joint references.
Eigen::VectorXd jointReference(const Grasp& grasp, int finger, const Eigen::VectorXd& dz)
{
    const Synergies& s = grasp.synergies;
    const std::size_t n = grasp.fingers[static_cast<std::size_t>(finger)].joints.size();
    Eigen::VectorXd r = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
    const int row = handJointRow(grasp, finger, 0);
    for (std::size_t a = 0; a < n; ++a) {
        for (std::size_t k = 0; k < s.count(); ++k) {
            if (!isRigidSynergy(s.stiffness[k])) {
                r(static_cast<Eigen::Index>(a)) +=
                    s.matrix[static_cast<std::size_t>(row) + a][k] * dz(static_cast<Eigen::Index>(k));
            }
        }
    }
    return r;
}

} // namespace

Eigen::VectorXd synergyPreload(const Grasp& grasp)
{
    const Synergies& s = grasp.synergies;
    Eigen::VectorXd z0 = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(s.count()));
    const Transform2 objectPose = fromPose(grasp.objectPose);
    for (std::size_t i = 0; i < grasp.fingers.size() && s.any(); ++i) {
        const FingerJacobians jac = fingerJacobians(grasp.fingers[i], objectPose);
        const int row = handJointRow(grasp, static_cast<int>(i), 0);
        for (Eigen::Index a = 0; a < jac.jointTorques.size(); ++a) {
            for (std::size_t k = 0; k < s.count(); ++k) {
                z0(static_cast<Eigen::Index>(k)) +=
                    s.matrix[static_cast<std::size_t>(row + a)][k] * jac.jointTorques(a); // (S^T tau)_k
            }
        }
    }
    for (std::size_t k = 0; k < s.count(); ++k) {
        z0(static_cast<Eigen::Index>(k)) =
            isRigidSynergy(s.stiffness[k]) ? 0.0 : z0(static_cast<Eigen::Index>(k)) / s.stiffness[k];
    }
    return z0;
}

double graspEnergy(const Grasp& grasp, const Eigen::Vector3d& eps, const std::vector<FingerDisplacement>& d,
                   const Eigen::VectorXd& dz)
{
    if (!grasp.synergies.any()) {
        return graspEnergy(grasp, eps, d);
    }
    double energy = 0.0;
    for (std::size_t i = 0; i < grasp.fingers.size(); ++i) {
        energy += fingerEnergy(grasp, static_cast<int>(i), eps, d[i].alpha, d[i].beta,
                               jointReference(grasp, static_cast<int>(i), dz));
    }
    // the synergy springs, 1/2 k_z (z_0 + dz)^2: stationary in dz at 0 with the joints' pre-torques
    const Eigen::VectorXd z0 = synergyPreload(grasp);
    for (std::size_t k = 0; k < grasp.synergies.count(); ++k) {
        const double kz = grasp.synergies.stiffness[k];
        if (!isRigidSynergy(kz)) {
            const double z = z0(static_cast<Eigen::Index>(k)) + dz(static_cast<Eigen::Index>(k));
            energy += 0.5 * kz * z * z;
        }
    }
    return energy + loadEnergy(grasp, eps);
}

} // namespace prehensile
