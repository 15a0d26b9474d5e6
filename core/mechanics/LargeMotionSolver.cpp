#include "mechanics/LargeMotionSolver.h"

#include "geometry/Kinematics.h"
#include "geometry/PlacedContacts.h"
#include "mechanics/Actuation.h"
#include "mechanics/Load.h"
#include "model/PartPath.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace prehensile {

std::string rigidSurfaceProblem(const Grasp& grasp)
{
    static constexpr const char* axes[3] = {"x", "y", "zeta"};
    for (const PlacedContact& pc : placedContacts(grasp)) {
        for (int a = 0; a < 3; ++a) {
            if (pc.contact->rigid[static_cast<std::size_t>(a)]) {
                return contactPath(pc.ref.finger, pc.ref.joint, pc.ref.contact) + ".surface_stiffness." + axes[a] +
                       " is rigid: large motions minimise the energy of finite surface springs only (give the axis "
                       "a stiffness, say 1e9 N/m, to see them; the first-order analysis is exact as it is)";
            }
        }
    }
    return {};
}

LargeMotionSolver::LargeMotionSolver(const Grasp& given, const MinimizeOptions& options) : options_(options)
{
    std::optional<Grasp> computed;
    const Grasp& grasp = graspWithActualForces(given, computed); // the pre-forces an actuated finger has
    loadOnly_.objectPose = grasp.objectPose;
    loadOnly_.load = grasp.load;
    problem_ = rigidSurfaceProblem(grasp);
    fingers_.reserve(grasp.fingers.size());
    for (std::size_t i = 0; i < grasp.fingers.size(); ++i) {
        const Finger& finger = grasp.fingers[i];
        fingers_.emplace_back(grasp, static_cast<int>(i));
        const FingerEnergyFunction& f = fingers_.back();
        const int m = f.internalSize();
        Eigen::VectorXd g;
        Eigen::MatrixXd h;
        f.evaluate(Eigen::Vector3d::Zero(), Eigen::VectorXd::Zero(m), &g, &h);
        Eigen::MatrixXd q = Eigen::MatrixXd::Zero(3, m);
        if (m > 0) {
            // eq. (30): Q_i = -U_eps,w U_ww^-1 over the free coordinates, defined when U_ww is
            // positive definite there.
            Eigen::Matrix3d reduced;
            Eigen::MatrixXd rates;
            const bool positive = f.condense(h, reduced, &rates);
            if (!positive && problem_.empty()) {
                problem_ = fingerPath(static_cast<int>(i)) +
                           ": U_ww is not positive definite, so the finger's (alpha, beta) have no energy minimum "
                           "(the finger is unstable by itself or has a free motion)";
            }
            if (positive) {
                q = rates;
            }
        }
        q_.push_back(q);
        // Scales for the reported gradient.
        double force = 0.0;
        std::vector<Eigen::Vector2d> points;
        const FingerFrames frames = fingerFrames(finger);
        for (std::size_t k = 0; k < finger.baseContacts.size(); ++k) {
            force += finger.baseContacts[k].normalForce;
            points.push_back(frames.baseContacts[k].topRightCorner<2, 1>());
        }
        double reach = 0.0;
        for (std::size_t j = 0; j < finger.joints.size(); ++j) {
            for (std::size_t k = 0; k < finger.joints[j].link.contacts.size(); ++k) {
                force += finger.joints[j].link.contacts[k].normalForce;
                points.push_back(frames.linkContacts[j][k].topRightCorner<2, 1>());
            }
        }
        for (const Transform2& joint : frames.joints) {
            for (const Eigen::Vector2d& p : points) {
                reach = std::max(reach, (p - joint.topRightCorner<2, 1>()).norm());
            }
        }
        force = force > 0.0 ? force : 1.0;
        reach = reach > 0.0 ? reach : 1.0;
        Eigen::VectorXd unit = Eigen::VectorXd::Constant(m, force);
        for (std::size_t j = 0; j < finger.joints.size(); ++j) {
            if (finger.joints[j].type == JointType::Revolute) {
                unit(f.alphaCount() + static_cast<Eigen::Index>(j)) = force * reach;
            }
        }
        gradientUnit_.push_back(unit);
    }
}

LargeMotionResult LargeMotionSolver::solve(const Eigen::Vector3d& eps,
                                           const std::vector<FingerDisplacement>* warmStart) const
{
    LargeMotionResult r;
    r.displacement.resize(fingers_.size());
    for (std::size_t i = 0; i < fingers_.size(); ++i) {
        r.displacement[i].alpha = Eigen::VectorXd::Zero(fingers_[i].alphaCount());
        r.displacement[i].beta = Eigen::VectorXd::Zero(fingers_[i].jointCount());
    }
    if (!problem_.empty()) {
        r.message = problem_;
        return r;
    }
    if (warmStart != nullptr && warmStart->size() != fingers_.size()) {
        r.message = "the warm start has " + std::to_string(warmStart->size()) + " fingers, the grasp " +
                    std::to_string(fingers_.size());
        return r;
    }
    std::vector<Eigen::VectorXd> solutions(fingers_.size());
    for (std::size_t i = 0; i < fingers_.size(); ++i) {
        const FingerEnergyFunction& f = fingers_[i];
        const int na = f.alphaCount();
        Eigen::VectorXd start(f.internalSize());
        if (warmStart != nullptr) {
            const FingerDisplacement& s = (*warmStart)[i];
            if (s.alpha.size() != na || s.beta.size() != f.jointCount()) {
                r.message = fingerPath(static_cast<int>(i)) + ": the warm start has the wrong size";
                return r;
            }
            start << s.alpha, s.beta;
        } else {
            start = q_[i].transpose() * eps; // eq. (30)
        }
        const MinimizeResult m = minimizeFingerEnergy(f, eps, start, options_);
        r.iterations += m.iterations;
        if (!m.converged) {
            r.message = fingerPath(static_cast<int>(i)) + ": " + m.message;
            return r;
        }
        r.energy += m.energy;
        if (m.gradient.size() > 0) {
            r.relativeGradient =
                std::max(r.relativeGradient, m.gradient.cwiseAbs().cwiseQuotient(gradientUnit_[i]).maxCoeff());
        }
        solutions[i] = m.w;
    }
    for (std::size_t i = 0; i < fingers_.size(); ++i) {
        const int na = fingers_[i].alphaCount();
        r.displacement[i].alpha = solutions[i].head(na);
        r.displacement[i].beta = solutions[i].tail(fingers_[i].jointCount());
    }
    if (loadOnly_.load.any()) {
        r.energy += loadEnergy(loadOnly_, eps);
    }
    r.ok = true;
    return r;
}

} // namespace prehensile
