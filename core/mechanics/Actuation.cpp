#include "mechanics/Actuation.h"

#include "geometry/Kinematics.h"
#include "mechanics/ContactJacobian.h"
#include "mechanics/Load.h"
#include "model/JointCoupling.h"
#include "model/PartPath.h"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <vector>

namespace prehensile {

namespace {

/// A joint's residual torque counts as unbalanced above this fraction of the torques it balances
/// (the rounding of a least-squares solve of a few well-scaled rows).
constexpr double balanceTolerance = 1e-9;

/// Singular values of the scaled joint balance below this fraction of the largest are zero: the
/// contacts do not set that combination of joint torques.
constexpr double rankTolerance = 1e-12;

/// One computed contact: where it is and its column in the global unknowns.
struct ComputedContact {
    int finger = 0;
    int joint = -1;
    int contact = 0;
};

Contact& contactAt(Grasp& g, const ComputedContact& c)
{
    Finger& f = g.fingers[static_cast<std::size_t>(c.finger)];
    return c.joint < 0 ? f.baseContacts[static_cast<std::size_t>(c.contact)]
                       : f.joints[static_cast<std::size_t>(c.joint)].link.contacts[static_cast<std::size_t>(c.contact)];
}

/// Every contact of the finger in the order of w (base contacts first, then link by link).
std::vector<ComputedContact> contactsOf(const Finger& f, int fi)
{
    std::vector<ComputedContact> out;
    for (std::size_t k = 0; k < f.baseContacts.size(); ++k) {
        out.push_back({fi, -1, static_cast<int>(k)});
    }
    for (std::size_t j = 0; j < f.joints.size(); ++j) {
        for (std::size_t k = 0; k < f.joints[j].link.contacts.size(); ++k) {
            out.push_back({fi, static_cast<int>(j), static_cast<int>(k)});
        }
    }
    return out;
}

/// "link 2 (the distal phalanx)", "link 1 (the proximal phalanx)", "the palm"
std::string phalanxWords(const Finger& f, int joint)
{
    if (joint < 0) {
        return "the palm";
    }
    const int n = static_cast<int>(f.joints.size());
    const std::string link = "link " + std::to_string(joint + 1);
    if (n == 1) {
        return link;
    }
    return link + (joint == 0       ? " (the proximal phalanx)"
                   : joint == n - 1 ? " (the distal phalanx)"
                                    : " (a middle phalanx)");
}

/// The joint the forces leave unbalanced (the largest residual of a = J^T f against the torques y,
/// beyond the rounding of what the joint balances), in words; nullopt if none.
std::optional<GraspProblem> unbalancedJoint(const Grasp& grasp, const std::vector<int>& actuated,
                                            const Eigen::MatrixXd& a, const Eigen::VectorXd& f,
                                            const Eigen::VectorXd& y)
{
    const Eigen::VectorXd residual = a * f - y;
    int row = 0;
    double worst = 0.0;
    int worstFinger = -1;
    int worstJoint = -1;
    for (int fi : actuated) {
        const int n = static_cast<int>(grasp.fingers[static_cast<std::size_t>(fi)].joints.size());
        // The finger's torque scale: a joint whose torques cancel (a free joint, y = 0 with no
        // contact force on it) is balanced to the rounding of its neighbours' torques.
        double size = 0.0;
        for (int j = 0; j < n; ++j) {
            size = std::max(size, std::abs(y(row + j)) + a.row(row + j).cwiseAbs().dot(f.cwiseAbs()));
        }
        for (int j = 0; j < n; ++j, ++row) {
            const double excess = std::abs(residual(row)) - balanceTolerance * size;
            if (excess > 0.0 && std::abs(residual(row)) > worst) {
                worst = std::abs(residual(row));
                worstFinger = fi;
                worstJoint = j;
            }
        }
    }
    if (worstFinger < 0) {
        return std::nullopt;
    }
    const Finger& finger = grasp.fingers[static_cast<std::size_t>(worstFinger)];
    const bool revolute = finger.joints[static_cast<std::size_t>(worstJoint)].type == JointType::Revolute;
    const std::string path = jointPath(worstFinger, worstJoint);
    return GraspProblem{ProblemKind::Degenerate, path,
                        path + ": not in equilibrium: joint " + std::to_string(worstJoint) + " is unbalanced by " +
                            formatRounded(worst) + (revolute ? " Nm" : " N") +
                            ": the finger's contacts cannot balance the torques its tendon and return springs "
                            "apply (" +
                            std::to_string(finger.joints.size()) + " joints)"};
}

/// The first computed contact whose normal force is not positive (it opens: ejection), in words.
std::optional<GraspProblem> ejectedContact(const Grasp& grasp, const std::vector<ComputedContact>& unknowns,
                                           const Eigen::VectorXd& f)
{
    for (std::size_t u = 0; u < unknowns.size(); ++u) {
        const double force = f(static_cast<Eigen::Index>(u));
        if (force > 0.0) {
            continue;
        }
        const ComputedContact& c = unknowns[u];
        const std::string path = contactPath(c.finger, c.joint, c.contact);
        return GraspProblem{ProblemKind::Degenerate, path,
                            path + ": its computed normal force " + formatRounded(force + 0.0) +
                                " N is not positive: the contact opens and " +
                                phalanxWords(grasp.fingers[static_cast<std::size_t>(c.finger)], c.joint) +
                                " leaves the object (ejection)"};
    }
    return std::nullopt;
}

} // namespace

bool anyForcesFromActuation(const Grasp& grasp)
{
    for (const Finger& f : grasp.fingers) {
        if (forcesFromActuation(f)) {
            return true;
        }
    }
    return false;
}

const Grasp& graspWithActualForces(const Grasp& grasp, std::optional<Grasp>& computed)
{
    if (!anyForcesFromActuation(grasp)) {
        return grasp;
    }
    computed = actuatedForces(grasp).grasp;
    return *computed;
}

Eigen::VectorXd actuationTorques(const Finger& finger)
{
    const auto n = static_cast<Eigen::Index>(finger.joints.size());
    Eigen::VectorXd deflection(n);
    for (Eigen::Index j = 0; j < n; ++j) {
        const Joint& joint = finger.joints[static_cast<std::size_t>(j)];
        deflection(j) = joint.initialValue - joint.restAngle.value_or(joint.initialValue);
    }
    Eigen::VectorXd tau = jointStiffnessMatrix(finger) * deflection; // the return springs
    for (const Tendon& t : finger.tendons) {
        for (Eigen::Index j = 0; j < n && static_cast<Eigen::Index>(t.radii.size()) == n; ++j) {
            tau(j) -= t.tension * t.radii[static_cast<std::size_t>(j)]; // r t turns the joint towards +q
        }
    }
    return tau;
}

ActuatedForces actuatedForces(const Grasp& grasp)
{
    ActuatedForces out;
    out.grasp = grasp;
    const Transform2 objectPose = fromPose(grasp.objectPose);
    // The unknowns: the normal force of every sliding contact of the actuated fingers.
    std::vector<ComputedContact> unknowns;
    std::vector<int> actuated;
    bool redundant = false;
    int jointRows = 0;
    for (std::size_t i = 0; i < grasp.fingers.size(); ++i) {
        const Finger& f = grasp.fingers[i];
        if (!forcesFromActuation(f)) {
            continue;
        }
        actuated.push_back(static_cast<int>(i));
        int count = 0;
        for (const ComputedContact& c : contactsOf(f, static_cast<int>(i))) {
            if (contactAt(out.grasp, c).model == ContactModel::Sliding) {
                unknowns.push_back(c);
                ++count;
            }
        }
        redundant = redundant || count > static_cast<int>(f.joints.size());
        jointRows += static_cast<int>(f.joints.size());
    }
    if (actuated.empty()) {
        return out;
    }
    const int nu = static_cast<int>(unknowns.size());
    const int rows = jointRows + (redundant ? 3 : 0);
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(rows, nu);
    Eigen::VectorXd y = Eigen::VectorXd::Zero(rows);
    // The object's equilibrium: sum of every finger's G_i plus the loads' dV/deps is zero; the
    // actuated fingers' part at zero normal force goes to the right-hand side with the rest.
    Eigen::Vector3d objectRest = grasp.load.any() ? loadTerms(grasp).gradient : Eigen::Vector3d::Zero();
    Grasp probe = grasp; // normal forces set one at a time: J^T f and G_i are linear in them
    for (const ComputedContact& c : unknowns) {
        contactAt(probe, c).normalForce = 0.0;
    }
    for (std::size_t i = 0; i < grasp.fingers.size(); ++i) {
        if (std::find(actuated.begin(), actuated.end(), static_cast<int>(i)) == actuated.end()) {
            objectRest += fingerJacobians(grasp.fingers[i], objectPose).wrench;
        }
    }
    int row = 0;
    for (int fi : actuated) {
        const Finger& f = probe.fingers[static_cast<std::size_t>(fi)];
        const int n = static_cast<int>(f.joints.size());
        const FingerJacobians rest = fingerJacobians(f, objectPose); // the typed tangential forces alone
        objectRest += rest.wrench;
        y.segment(row, n) = actuationTorques(f) - rest.jointTorques;
        for (int u = 0; u < nu; ++u) {
            if (unknowns[static_cast<std::size_t>(u)].finger != fi) {
                continue;
            }
            Finger unit = f;
            const ComputedContact& c = unknowns[static_cast<std::size_t>(u)];
            Contact& contact =
                c.joint < 0
                    ? unit.baseContacts[static_cast<std::size_t>(c.contact)]
                    : unit.joints[static_cast<std::size_t>(c.joint)].link.contacts[static_cast<std::size_t>(c.contact)];
            contact.normalForce = 1.0;
            const FingerJacobians jac = fingerJacobians(unit, objectPose);
            m.block(row, u, n, 1) = jac.jointTorques - rest.jointTorques;
            if (redundant) {
                m.block(jointRows, u, 3, 1) = jac.wrench - rest.wrench;
            }
        }
        row += n;
    }
    if (redundant) {
        y.tail<3>() = -objectRest;
    }
    // The joints' balance first, the rows scaled to unit length (torques and forces in their own
    // units): the least-norm forces that meet it, exactly where they can.
    const Eigen::MatrixXd a = m.topRows(jointRows);
    Eigen::VectorXd scale = Eigen::VectorXd::Ones(jointRows);
    for (int r = 0; r < jointRows; ++r) {
        const double length = a.row(r).norm();
        if (length > 0.0) {
            scale(r) = length;
        }
    }
    const Eigen::MatrixXd as = scale.cwiseInverse().asDiagonal() * a;
    Eigen::VectorXd f = Eigen::VectorXd::Zero(nu);
    int rank = 0;
    if (nu > 0) { // no contact on the actuated fingers: nothing to solve (the joints are unbalanced)
        const Eigen::JacobiSVD<Eigen::MatrixXd> svd(as, Eigen::ComputeFullU | Eigen::ComputeFullV);
        const Eigen::VectorXd sv = svd.singularValues();
        const double largest = sv.size() > 0 ? sv(0) : 0.0;
        for (Eigen::Index k = 0; k < sv.size(); ++k) {
            rank += sv(k) > rankTolerance * largest ? 1 : 0;
        }
        const Eigen::VectorXd ys = y.head(jointRows).cwiseQuotient(scale);
        for (int k = 0; k < rank; ++k) {
            f += svd.matrixV().col(k) * (svd.matrixU().col(k).dot(ys) / sv(k));
        }
        // Redundant contacts: the forces the joints leave free (the null space of their balance)
        // set by the object's equilibrium, in the least-squares sense.
        if (redundant && rank < nu) {
            const Eigen::MatrixXd free = svd.matrixV().rightCols(nu - rank);
            const Eigen::MatrixXd w = m.bottomRows<3>() * free;
            const Eigen::Vector3d miss = y.tail<3>() - m.bottomRows<3>() * f;
            f += free * w.completeOrthogonalDecomposition().solve(miss);
        }
    }
    for (int u = 0; u < nu; ++u) {
        contactAt(out.grasp, unknowns[static_cast<std::size_t>(u)]).normalForce = f(u);
    }
    out.problem = unbalancedJoint(grasp, actuated, m.topRows(jointRows), f, y.head(jointRows));
    if (!out.problem) {
        out.problem = ejectedContact(grasp, unknowns, f);
    }
    return out;
}

} // namespace prehensile
