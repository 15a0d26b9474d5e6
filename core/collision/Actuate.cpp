// The posture under a growing tension is integrated in closed form between events (it is linear in
// the tension while the held joints do not change), so the only search is for the first touch:
// steps of tension, then bisection on the exact gap. The contacts are made by closeHand's contact
// making with every joint held where the actuation left it.
#include "collision/Actuate.h"

#include "collision/ClosingShapes.h"
#include "collision/LayoutFinding.h"
#include "equilibrium/ForceBalance.h"
#include "geometry/Kinematics.h"
#include "geometry/LinkSurface.h"
#include "geometry/ObjectOutline.h"
#include "mechanics/Actuation.h"
#include "model/JointCoupling.h"
#include "model/PartPath.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace prehensile {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

/// A link this far inside the object at rest (zero tension) is a design that starts closed on it.
constexpr double restPenetration = 1e-7; // m, CloseHandOptions::touchTolerance

/// One actuated finger closing: the posture q(s) at the fraction s of the final tension.
class FingerClosing {
public:
    FingerClosing(Finger& finger, const ObjectOutline& outline) : finger_(finger), outline_(outline)
    {
        const auto n = static_cast<Eigen::Index>(finger.joints.size());
        stiffness_ = jointStiffnessMatrix(finger);
        rest_.resize(n);
        torque_ = Eigen::VectorXd::Zero(n);
        for (Eigen::Index j = 0; j < n; ++j) {
            rest_(j) = *finger.joints[static_cast<std::size_t>(j)].restAngle;
        }
        for (const Tendon& t : finger.tendons) {
            for (Eigen::Index j = 0; j < n; ++j) {
                torque_(j) += t.radii[static_cast<std::size_t>(j)] * t.tension;
            }
        }
        q_ = rest_;
        held_.assign(static_cast<std::size_t>(n), false);
        refactor();
    }

    /// The posture at s: the free joints' q_u = q_rest,u + K_uu^-1 (s tau_u - K_ul (q_l - q_rest,l)).
    void set(double s)
    {
        if (free_.empty()) {
            return;
        }
        const Eigen::VectorXd x = offset_ + s * slope_;
        for (std::size_t u = 0; u < free_.size(); ++u) {
            q_(free_[u]) = x(static_cast<Eigen::Index>(u));
        }
        write();
    }

    /// The least gap between the object and the links that move (those after the first free joint),
    /// and the link that attains it; infinity when none moves.
    double gap(int* link = nullptr) const
    {
        if (free_.empty()) {
            return infinity;
        }
        const FingerFrames frames = fingerFrames(finger_);
        double least = infinity;
        for (std::size_t k = static_cast<std::size_t>(free_.front()); k < finger_.joints.size(); ++k) {
            const Link& l = finger_.joints[k].link;
            if (!(l.length > 0.0) && l.profile.empty()) {
                continue;
            }
            const double g = linkGap(l, frames.joints[k], outline_).gap.gap;
            if (g < least) {
                least = g;
                if (link != nullptr) {
                    *link = static_cast<int>(k);
                }
            }
        }
        return least;
    }

    /// The first s in (from, 1] at which a free joint meets its limit, and which joint; infinity if none.
    double nextLimit(double from, int& joint) const
    {
        double first = infinity;
        for (std::size_t u = 0; u < free_.size(); ++u) {
            const Joint& jt = finger_.joints[static_cast<std::size_t>(free_[u])];
            const double a = offset_(static_cast<Eigen::Index>(u));
            const double b = slope_(static_cast<Eigen::Index>(u));
            const double bound = b > 0.0 ? jt.maxValue : jt.minValue;
            if (b == 0.0 || !std::isfinite(bound)) {
                continue;
            }
            const double s = std::max((bound - a) / b, from);
            if (s <= 1.0 && s < first) {
                first = s;
                joint = static_cast<int>(free_[u]);
            }
        }
        return first;
    }

    /// Holds the joints up to `last` where they stand (and `last` at `value` when given).
    void hold(int last, std::optional<double> value = std::nullopt)
    {
        if (value) {
            q_(last) = *value;
            write();
        }
        for (int j = 0; j <= last; ++j) {
            held_[static_cast<std::size_t>(j)] = true;
        }
        refactor();
    }

    void holdOne(int joint, double value)
    {
        q_(joint) = value;
        write();
        held_[static_cast<std::size_t>(joint)] = true;
        refactor();
    }

    bool allHeld() const { return free_.empty(); }
    bool isHeld(int j) const { return held_[static_cast<std::size_t>(j)]; }
    double rest(int j) const { return rest_(j); }

private:
    void write()
    {
        for (std::size_t j = 0; j < finger_.joints.size(); ++j) {
            finger_.joints[j].initialValue = q_(static_cast<Eigen::Index>(j));
        }
    }

    /// The free joints' posture is offset_ + s slope_: a solve of K_uu, once per set of held joints.
    void refactor()
    {
        free_.clear();
        std::vector<Eigen::Index> fixed;
        for (std::size_t j = 0; j < held_.size(); ++j) {
            (held_[j] ? fixed : free_).push_back(static_cast<Eigen::Index>(j));
        }
        const auto nu = static_cast<Eigen::Index>(free_.size());
        if (nu == 0) {
            return;
        }
        Eigen::MatrixXd kuu(nu, nu);
        Eigen::VectorXd tau(nu);
        Eigen::VectorXd coupled = Eigen::VectorXd::Zero(nu);
        for (Eigen::Index a = 0; a < nu; ++a) {
            for (Eigen::Index b = 0; b < nu; ++b) {
                kuu(a, b) = stiffness_(free_[static_cast<std::size_t>(a)], free_[static_cast<std::size_t>(b)]);
            }
            tau(a) = torque_(free_[static_cast<std::size_t>(a)]);
            for (const Eigen::Index l : fixed) {
                coupled(a) += stiffness_(free_[static_cast<std::size_t>(a)], l) * (q_(l) - rest_(l));
            }
        }
        const Eigen::LDLT<Eigen::MatrixXd> ldlt(kuu);
        slope_ = ldlt.solve(tau);
        offset_ = -ldlt.solve(coupled);
        for (Eigen::Index a = 0; a < nu; ++a) {
            offset_(a) += rest_(free_[static_cast<std::size_t>(a)]);
        }
    }

    Finger& finger_;
    const ObjectOutline& outline_;
    Eigen::MatrixXd stiffness_;
    Eigen::VectorXd rest_, torque_, q_, offset_, slope_;
    std::vector<bool> held_;
    std::vector<Eigen::Index> free_;
};

/// The words of a tension option that cannot be applied, or "".
std::string tensionProblem(const Grasp& grasp, const ActuateOptions& options)
{
    if (options.tension && (!std::isfinite(*options.tension) || *options.tension < 0.0)) {
        return "--tension: expected a number >= 0 N, got " + formatNumber(*options.tension);
    }
    if (options.tendon && *options.tendon < 0) {
        return "--tendon: expected a tendon index >= 0, got " + std::to_string(*options.tendon);
    }
    for (std::size_t i = 0; i < grasp.fingers.size() && options.tension; ++i) {
        const Finger& f = grasp.fingers[i];
        const int count = static_cast<int>(f.tendons.size());
        if (count == 0) {
            continue;
        }
        if (!options.tendon && count > 1) {
            return fingerPath(static_cast<int>(i)) + ": it has " + std::to_string(count) +
                   " tendons: pick the one the tension sets with --tendon";
        }
        if (options.tendon && *options.tendon >= count) {
            return "--tendon: " + fingerPath(static_cast<int>(i)) + " has " + std::to_string(count) +
                   " tendon(s), so there is no tendon " + std::to_string(*options.tendon);
        }
    }
    return {};
}

/// Closes one finger (its joints moved in `finger`); appends the joints' records and the problems.
void closeFinger(Finger& finger, int fi, const ObjectOutline& outline, const ActuateOptions& options,
                 ActuateResult& result)
{
    const std::size_t pulling = static_cast<std::size_t>(options.tendon.value_or(0));
    const double finalTension = pulling < finger.tendons.size() ? finger.tendons[pulling].tension : 0.0;
    FingerClosing closing(finger, outline);
    const std::size_t first = result.joints.size();
    for (std::size_t j = 0; j < finger.joints.size(); ++j) {
        ActuatedJoint r;
        r.finger = fi;
        r.joint = static_cast<int>(j);
        r.from = closing.rest(static_cast<int>(j));
        r.heldAt = finalTension;
        result.joints.push_back(r);
    }
    const auto record = [&](int j) -> ActuatedJoint& { return result.joints[first + static_cast<std::size_t>(j)]; };
    closing.set(0.0);
    int link = -1;
    if (const double g = closing.gap(&link); g < -restPenetration) {
        result.problems.push_back(jointPath(fi, link) + ": at rest (zero tension) it is " + formatRounded(-g * 1000.0) +
                                  " mm inside the object: move the object or the rest angles");
        return;
    }
    const int steps = std::max(options.steps, 1);
    double s = 0.0;
    for (int guard = 0; guard < 4 * static_cast<int>(finger.joints.size()) + 4 && !closing.allHeld(); ++guard) {
        int limitJoint = -1;
        const double limit = closing.nextLimit(s, limitJoint);
        const double end = std::min(limit, 1.0);
        // Steps of tension to `end`: the first at which a moving link is at or inside the outline.
        double a = s;
        double b = s;
        bool touched = closing.gap() <= 0.0;
        while (!touched && b < end) {
            a = b;
            b = std::min(end, b + 1.0 / steps);
            closing.set(b);
            touched = closing.gap() <= 0.0;
        }
        if (touched) {
            while (b - a > options.tolerance) { // bisection: a stays outside, b at or inside
                const double m = 0.5 * (a + b);
                closing.set(m);
                (closing.gap() > 0.0 ? a : b) = m;
            }
            closing.set(a);
            closing.gap(&link);
            for (int j = 0; j <= link; ++j) {
                if (!closing.isHeld(j)) {
                    record(j).cause = ActuatedJoint::Cause::Touch;
                    record(j).heldAt = a * finalTension;
                    record(j).touchingLink = link;
                }
            }
            closing.hold(link);
            s = a;
            continue;
        }
        if (limit <= 1.0) {
            const Joint& jt = finger.joints[static_cast<std::size_t>(limitJoint)];
            closing.set(limit);
            const double v = jt.initialValue >= 0.5 * (jt.minValue + jt.maxValue) ? jt.maxValue : jt.minValue;
            record(limitJoint).cause = ActuatedJoint::Cause::Limit;
            record(limitJoint).heldAt = limit * finalTension;
            closing.holdOne(limitJoint, std::isfinite(v) ? v : jt.initialValue);
            s = limit;
            continue;
        }
        break; // free to the final tension
    }
    if (!closing.allHeld()) {
        closing.set(1.0);
    }
    for (std::size_t j = 0; j < finger.joints.size(); ++j) {
        record(static_cast<int>(j)).to = finger.joints[j].initialValue;
    }
}

/// The contacts where the profiles touch, every joint held where it is: closeHand's contact making
/// and placing with each joint's range shut at its posture (so it does not move), limits restored.
void makeContacts(const Grasp& closed, const Grasp& input, ActuateResult& result)
{
    Grasp frozen = closed;
    for (Finger& f : frozen.fingers) {
        for (Joint& j : f.joints) {
            j.minValue = j.initialValue;
            j.maxValue = j.initialValue;
        }
    }
    CloseHandOptions co;
    co.balance = false;
    CloseHandResult made = closeHand(frozen, co);
    for (const std::string& p : made.problems) {
        // closeHand's stops are those of the held joints (their ranges shut): not the user's limits.
        const std::string closed = ": cannot reach the object: with every joint closed";
        if (const std::size_t at = p.find(closed); at != std::string::npos) {
            const std::string rest = p.substr(at + closed.size());
            result.problems.push_back(p.substr(0, at) + ": cannot reach the object: at the final tension" +
                                      rest.substr(0, rest.find("; ")));
            continue;
        }
        result.problems.push_back(p);
    }
    result.createdContacts = made.createdContacts;
    if (!made.grasp) {
        return;
    }
    for (std::size_t i = 0; i < made.grasp->fingers.size(); ++i) {
        for (std::size_t j = 0; j < made.grasp->fingers[i].joints.size(); ++j) {
            Joint& out = made.grasp->fingers[i].joints[j];
            out.minValue = input.fingers[i].joints[j].minValue;
            out.maxValue = input.fingers[i].joints[j].maxValue;
        }
    }
    result.grasp = std::move(made.grasp);
}

/// Whether every contact's normal force comes from the actuation (nothing left to balance).
bool everyForceComputed(const Grasp& grasp)
{
    for (const Finger& f : grasp.fingers) {
        if (forcesFromActuation(f)) {
            continue;
        }
        bool any = !f.baseContacts.empty();
        for (const Joint& j : f.joints) {
            any = any || !j.link.contacts.empty();
        }
        if (any) {
            return false;
        }
    }
    return true;
}

} // namespace

ActuateResult actuate(const Grasp& input, const ActuateOptions& options)
{
    ActuateResult result;
    if (const std::string why = tensionProblem(input, options); !why.empty()) {
        result.problems.push_back(why);
        return result;
    }
    Grasp grasp = input;
    for (Finger& f : grasp.fingers) {
        if (options.tension && !f.tendons.empty()) {
            f.tendons[static_cast<std::size_t>(options.tendon.value_or(0))].tension = *options.tension;
        }
    }
    if (const std::vector<GraspProblem> problems = validateGrasp(grasp); !problems.empty()) {
        result.problems.push_back(problems.front().message);
        return result;
    }
    if (!anyForcesFromActuation(grasp)) {
        result.problems.push_back("no finger is actuated: a finger closes under its tendon when every joint has a "
                                  "rest_angle and a tendon pulls");
        return result;
    }
    const ObjectOutline outline(grasp);
    if (outline.empty()) {
        result.problems.push_back("object: it has no outline to close the fingers onto");
        return result;
    }
    for (std::size_t i = 0; i < grasp.fingers.size(); ++i) {
        if (forcesFromActuation(grasp.fingers[i])) {
            closeFinger(grasp.fingers[i], static_cast<int>(i), outline, options, result);
        }
    }
    if (!result.problems.empty()) {
        return result;
    }
    makeContacts(grasp, input, result);
    if (!result.grasp || !result.problems.empty()) {
        return result; // how far the hand got, and why it does not hold
    }
    for (const LayoutFinding& f : checkLayout(*result.grasp)) {
        if (f.severity == FindingSeverity::Error) {
            result.problems.push_back(f.message);
        }
    }
    result.ejection = actuatedForces(*result.grasp).problem;
    if (!result.ejection && !everyForceComputed(*result.grasp)) {
        // The other fingers' and the palm's forces balanced around the computed ones (balanceForces
        // holds them); when no balance exists the analysis says the grasp is not in equilibrium.
        if (ForceBalance b = balanceForces(*result.grasp); b.balanced) {
            result.grasp = std::move(*b.grasp);
        }
    }
    return result;
}

std::vector<std::string> describeActuation(const Grasp& grasp, const ActuateResult& result)
{
    std::vector<std::string> lines;
    for (const ActuatedJoint& j : result.joints) {
        const Joint& joint =
            grasp.fingers[static_cast<std::size_t>(j.finger)].joints[static_cast<std::size_t>(j.joint)];
        const bool revolute = joint.type == JointType::Revolute;
        const double unit = revolute ? 180.0 / std::numbers::pi : 1000.0;
        const char* name = revolute ? " deg" : " mm";
        const auto angle = [&](double v) { return formatNumber(std::round(v * unit * 10.0) / 10.0) + name; };
        std::string line = jointPath(j.finger, j.joint) + " closed " + angle(j.from) + " -> " + angle(j.to);
        if (j.cause == ActuatedJoint::Cause::Touch) {
            line +=
                ", held from " + formatRounded(j.heldAt) + " N by the touch of " + jointPath(j.finger, j.touchingLink);
        } else if (j.cause == ActuatedJoint::Cause::Limit) {
            line += ", held at its limit from " + formatRounded(j.heldAt) + " N";
        } else {
            line += ", free to the final tension";
        }
        lines.push_back(line);
    }
    return lines;
}

} // namespace prehensile
