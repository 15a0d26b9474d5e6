#include "model/JointCoupling.h"

#include "model/Grasp.h"

#include "model/PartPath.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>

namespace prehensile {

namespace {

/// K_q's smallest eigenvalue counts as negative below this fraction of its largest: the rounding of
/// a sum typed in double (k_t r r^T has a zero eigenvalue that the eigen solver sees as ~1e-16).
constexpr double semidefiniteTolerance = 1e-12;

void add(std::vector<GraspProblem>& out, const std::string& path, std::string message)
{
    out.push_back({ProblemKind::InvalidValue, path, path + ": " + std::move(message)});
}

/// The units of joint k's stiffness: Nm/rad for a revolute joint, N/m for a prismatic one.
const char* stiffnessUnit(const Finger& finger, std::size_t k)
{
    return finger.joints[k].type == JointType::Revolute ? "Nm/rad" : "N/m";
}

/// The problems of the joint_stiffness rows alone (shape, finite, symmetric).
void checkRows(const Finger& finger, int fi, std::vector<GraspProblem>& out)
{
    const std::size_t n = finger.joints.size();
    const auto& rows = finger.jointStiffness;
    const std::string path = fingerPath(fi) + ".joint_stiffness";
    if (rows.size() != n) {
        add(out, path,
            "expected " + std::to_string(n) + " rows (one per joint of the finger), got " +
                std::to_string(rows.size()));
        return;
    }
    for (std::size_t a = 0; a < n; ++a) {
        if (rows[a].size() != n) {
            add(out, path + "[" + std::to_string(a) + "]",
                "expected " + std::to_string(n) + " numbers (one per joint of the finger), got " +
                    std::to_string(rows[a].size()));
            return;
        }
        for (std::size_t b = 0; b < n; ++b) {
            if (!std::isfinite(rows[a][b])) {
                add(out, jointStiffnessPath(fi, static_cast<int>(a), static_cast<int>(b)),
                    "expected a finite number, got " + formatNumber(rows[a][b]));
                return;
            }
        }
    }
    for (std::size_t a = 0; a < n; ++a) {
        for (std::size_t b = a + 1; b < n; ++b) {
            if (rows[a][b] != rows[b][a]) {
                add(out, jointStiffnessPath(fi, static_cast<int>(a), static_cast<int>(b)),
                    "the coupled joint stiffness must be symmetric, got " + formatNumber(rows[a][b]) + " here and " +
                        formatNumber(rows[b][a]) + " at [" + std::to_string(b) + "][" + std::to_string(a) + "]");
                return;
            }
        }
    }
}

void checkTendons(const Finger& finger, int fi, std::vector<GraspProblem>& out)
{
    const std::size_t n = finger.joints.size();
    if (static_cast<int>(finger.tendons.size()) > GraspLimits::maxTendonsPerFinger) {
        add(out, fingerPath(fi) + ".tendons",
            "at most " + std::to_string(GraspLimits::maxTendonsPerFinger) + " tendons per finger, got " +
                std::to_string(finger.tendons.size()));
        return;
    }
    for (std::size_t t = 0; t < finger.tendons.size(); ++t) {
        const Tendon& tendon = finger.tendons[t];
        const std::string path = tendonPath(fi, static_cast<int>(t));
        if (tendon.radii.size() != n) {
            add(out, path + ".radii",
                "expected " + std::to_string(n) + " radii (one per joint of the finger), got " +
                    std::to_string(tendon.radii.size()));
        } else {
            for (std::size_t j = 0; j < n; ++j) {
                if (!std::isfinite(tendon.radii[j])) {
                    add(out, path + ".radii[" + std::to_string(j) + "]",
                        "expected a finite number, got " + formatNumber(tendon.radii[j]));
                }
            }
        }
        if (!(tendon.stiffness >= 0.0) || !std::isfinite(tendon.stiffness)) {
            add(out, path + ".stiffness",
                "expected a number >= 0 N/m (0: a force-controlled motor), got " + formatNumber(tendon.stiffness));
        }
        if (!(tendon.tension >= 0.0) || !std::isfinite(tendon.tension)) {
            add(out, path + ".tension",
                "expected a number >= 0 N (a tendon pulls), got " + formatNumber(tendon.tension));
        }
    }
}

/// The same conditions as validateJointCoupling when K_q is positive definite, without building a
/// message or touching the heap (every analysis of a coupled finger): the shapes, the numbers and a
/// Cholesky factor of K_q. false sends the finger to the full check, which tells semidefinite
/// from indefinite and says why.
bool couplingLooksValid(const Finger& finger)
{
    const std::size_t n = finger.joints.size();
    if (finger.tendons.size() > static_cast<std::size_t>(GraspLimits::maxTendonsPerFinger) ||
        n > static_cast<std::size_t>(GraspLimits::maxJoints)) {
        return false;
    }
    for (const Tendon& t : finger.tendons) {
        if (t.radii.size() != n || !(t.stiffness >= 0.0) || !std::isfinite(t.stiffness) || !(t.tension >= 0.0) ||
            !std::isfinite(t.tension)) {
            return false;
        }
        for (double r : t.radii) {
            if (!std::isfinite(r)) {
                return false;
            }
        }
    }
    if (finger.jointStiffness.empty()) {
        return true; // diag(s_a) > 0 plus k_t r r^T >= 0: positive definite
    }
    if (finger.jointStiffness.size() != n) {
        return false;
    }
    using Small =
        Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, GraspLimits::maxJoints, GraspLimits::maxJoints>;
    Small k = Small::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    for (std::size_t a = 0; a < n; ++a) {
        const std::vector<double>& row = finger.jointStiffness[a];
        if (row.size() != n) {
            return false;
        }
        for (std::size_t b = 0; b < n; ++b) {
            if (!std::isfinite(row[b]) || row[b] != finger.jointStiffness[b][a]) {
                return false;
            }
        }
    }
    forEachJointCoupling(finger, [&k](int a, int b, double v) { k(a, b) += v; });
    for (std::size_t j = 0; j < n; ++j) {
        k(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(j)) += finger.joints[j].stiffness;
    }
    const Eigen::LLT<Small> llt(k);
    return llt.info() == Eigen::Success;
}

} // namespace

bool hasJointCoupling(const Finger& finger)
{
    if (!finger.jointStiffness.empty()) {
        return true;
    }
    for (const Tendon& t : finger.tendons) {
        if (t.stiffness != 0.0) {
            return true;
        }
    }
    return false;
}

bool forcesFromActuation(const Finger& finger)
{
    if (finger.joints.empty() || finger.tendons.empty()) {
        return false;
    }
    for (const Joint& j : finger.joints) {
        if (!j.restAngle) {
            return false;
        }
    }
    for (const Tendon& t : finger.tendons) {
        if (t.tension > 0.0) {
            return true;
        }
    }
    return false;
}

bool holdActuatedPlaceholders(Grasp& grasp)
{
    bool changed = false;
    for (Finger& f : grasp.fingers) {
        if (!forcesFromActuation(f)) {
            continue;
        }
        const auto hold = [&changed](std::vector<Contact>& contacts) {
            for (Contact& c : contacts) {
                changed = changed || c.normalForce != actuatedForcePlaceholder;
                c.normalForce = actuatedForcePlaceholder;
            }
        };
        hold(f.baseContacts);
        for (Joint& j : f.joints) {
            hold(j.link.contacts);
        }
    }
    return changed;
}

Eigen::MatrixXd jointCoupling(const Finger& finger)
{
    const auto n = static_cast<Eigen::Index>(finger.joints.size());
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n);
    forEachJointCoupling(finger, [&k](int a, int b, double v) { k(a, b) += v; });
    return k;
}

Eigen::MatrixXd jointStiffnessMatrix(const Finger& finger)
{
    Eigen::MatrixXd k = jointCoupling(finger);
    for (std::size_t j = 0; j < finger.joints.size(); ++j) {
        k(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(j)) += finger.joints[j].stiffness;
    }
    return k;
}

std::vector<GraspProblem> validateJointCoupling(const Finger& finger, int fi)
{
    std::vector<GraspProblem> out;
    if ((finger.jointStiffness.empty() && finger.tendons.empty()) || couplingLooksValid(finger)) {
        return out;
    }
    if (!finger.jointStiffness.empty()) {
        checkRows(finger, fi, out);
    }
    checkTendons(finger, fi, out);
    if (!out.empty()) {
        return out;
    }
    for (const Joint& j : finger.joints) {
        if (!(j.stiffness > 0.0) || !std::isfinite(j.stiffness)) {
            return out; // the joint's own problem is told at the joint
        }
    }
    const Eigen::MatrixXd k = jointStiffnessMatrix(finger);
    if (k.size() == 0 || !k.allFinite()) {
        return out;
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(k);
    const double lowest = eig.eigenvalues()(0);
    const double largest = eig.eigenvalues().cwiseAbs().maxCoeff();
    if (lowest >= -semidefiniteTolerance * largest) {
        return out;
    }
    Eigen::VectorXd v = eig.eigenvectors().col(0);
    Eigen::Index at = 0;
    v.cwiseAbs().maxCoeff(&at);
    v /= v(at); // its largest component 1
    std::string direction;
    for (Eigen::Index j = 0; j < v.size(); ++j) {
        direction += (j > 0 ? ", " : "") + formatRounded(v(j) + 0.0);
    }
    bool mixed = false;
    for (std::size_t j = 1; j < finger.joints.size(); ++j) {
        mixed = mixed || finger.joints[j].type != finger.joints[0].type;
    }
    const std::string units =
        mixed ? " (revolute joints in Nm/rad, prismatic in N/m)" : std::string(" ") + stiffnessUnit(finger, 0);
    // diag(s_a) > 0 and k_t r r^T >= 0: only a joint_stiffness can make the sum indefinite.
    add(out, fingerPath(fi) + ".joint_stiffness",
        "the finger's joint stiffness (the joints' own stiffness, joint_stiffness and the tendons' k_t r r^T) must be "
        "positive semidefinite, but it has the eigenvalue " +
            formatRounded(lowest) + units + " along the joint direction (" + direction +
            "): the joints give way together there");
    return out;
}

} // namespace prehensile
