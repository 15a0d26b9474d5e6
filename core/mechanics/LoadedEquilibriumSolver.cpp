#include "mechanics/LoadedEquilibriumSolver.h"

#include "mechanics/Actuation.h"
#include "model/Tolerances.h"
#include "model/Validation.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace prehensile {

namespace {

struct Evaluation {
    bool ok = false;
    std::string message;
    double energy = 0.0;
    Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
    Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
    std::vector<FingerDisplacement> displacement;
};

Evaluation evaluate(const Grasp& loadOnly, const LargeMotionSolver& solver, const Eigen::Vector3d& eps,
                    const Eigen::Vector3d& applied, const std::vector<FingerDisplacement>* warm)
{
    Evaluation e;
    const LargeMotionResult r = solver.solve(eps, warm);
    if (!r.ok) {
        e.message = r.message;
        return e;
    }
    e.energy = r.energy - applied.dot(eps); // r.energy has the loads' potential already
    Eigen::Vector3d loadGradient;
    Eigen::Matrix3d loadHessian;
    loadDerivatives(loadOnly, eps, loadGradient, loadHessian);
    e.gradient = loadGradient - applied;
    e.hessian = loadHessian;
    for (int i = 0; i < solver.fingerCount(); ++i) {
        const FingerDisplacement& d = r.displacement[static_cast<std::size_t>(i)];
        Eigen::VectorXd w(d.alpha.size() + d.beta.size());
        w << d.alpha, d.beta;
        Eigen::VectorXd g;
        Eigen::MatrixXd h;
        solver.energy(i).evaluate(eps, w, &g, &h);
        e.gradient += g.head<3>();
        const Eigen::Index m = w.size();
        if (m == 0) {
            e.hessian += h.topLeftCorner<3, 3>();
            continue;
        }
        // The reduced Hessian: U_ee - U_ew U_ww^-1 U_we (the fingers follow eps at their minimum).
        Eigen::Matrix3d reduced;
        solver.energy(i).condense(h, reduced);
        e.hessian += reduced;
    }
    e.displacement = r.displacement;
    e.ok = true;
    return e;
}

bool positiveDefinite(const Eigen::Matrix3d& h)
{
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(h);
    return ldlt.info() == Eigen::Success && (ldlt.vectorD().array() > 0.0).all();
}

std::string epsText(const Eigen::Vector3d& eps)
{
    return "eps = (" + formatNumber(eps.x()) + " m, " + formatNumber(eps.y()) + " m, " + formatNumber(eps.z()) +
           " rad)";
}

} // namespace

LoadedEquilibriumSolver::LoadedEquilibriumSolver(const Grasp& given, const Analysis& analysis,
                                                 const MinimizeOptions& options)
    : stiffness_(analysis.stiffness), loadWrench_(analysis.loadWrench)
{
    std::optional<Grasp> computed;
    const Grasp& grasp = graspWithActualForces(given, computed); // an actuated finger's forces are computed
    loadOnly_.objectPose = grasp.objectPose;
    loadOnly_.load = grasp.load;
    if (!analysis.valid() || !(analysis.eigenvalues(0) > 0.0)) {
        problem_ = "the grasp has no stable equilibrium to load (" + std::string(verdictName(analysis.verdict)) + ")";
        return;
    }
    solver_.emplace(grasp, options);
    if (!solver_->problem().empty()) {
        problem_ = solver_->problem();
        return;
    }
    // Units of the gradient: the forces (N) and the forces times the grasp's lever arm (Nm).
    double force = loadWrench_.head<2>().norm();
    for (const Finger& f : grasp.fingers) {
        for (const Contact& c : f.baseContacts) {
            force += c.normalForce;
        }
        for (const Joint& j : f.joints) {
            for (const Contact& c : j.link.contacts) {
                force += c.normalForce;
            }
        }
    }
    contactForce_ = force;
    const Eigen::Vector3d h3 = stiffness_.diagonal().cwiseAbs();
    lever_ = h3.z() > 0.0 && h3.x() > 0.0 ? std::sqrt(h3.z() / std::max(h3.x(), h3.y())) : 1.0;
    for (int i = 0; i < solver_->fingerCount(); ++i) {
        energyScale_ += solver_->energy(i).energyScale();
    }
}

LoadedEquilibrium LoadedEquilibriumSolver::solve(const Eigen::Vector3d& applied, const Eigen::Vector3d* start,
                                                 const std::vector<FingerDisplacement>* warm) const
{
    LoadedEquilibrium out;
    if (!problem_.empty()) {
        out.message = problem_;
        return out;
    }
    double force = contactForce_ + applied.head<2>().norm();
    force = force > 0.0 ? force : 1.0;
    const Eigen::Vector3d unit(force, force, force * lever_);

    // Start from the linear model's displacement: H^fs eps = applied.
    Eigen::Vector3d eps = start != nullptr ? *start : Eigen::Vector3d(stiffness_.ldlt().solve(applied));
    Evaluation e = evaluate(loadOnly_, *solver_, eps, applied, warm);
    if (!e.ok) {
        out.message = "at the linear model's displacement: " + e.message;
        return out;
    }
    constexpr int maxIterations = 60;
    // Converged when the gradient left is 1e-12 of the forces, or when a Newton step no longer
    // halves it (the rounding floor of the energy's derivatives, reached after quadratic steps).
    constexpr double tolerance = 1e-12;
    out.relativeGradient = e.gradient.cwiseAbs().cwiseQuotient(unit).maxCoeff();
    for (int it = 0; it < maxIterations && out.relativeGradient > tolerance; ++it) {
        if (!positiveDefinite(e.hessian)) {
            out.message = "the reduced Hessian is not positive definite at " + epsText(eps) +
                          ": the object has no stable equilibrium under this load";
            return out;
        }
        const Eigen::Vector3d step = -e.hessian.ldlt().solve(e.gradient);
        double t = 1.0;
        Evaluation next;
        for (int halving = 0; halving < 30; ++halving) {
            next = evaluate(loadOnly_, *solver_, eps + t * step, applied, &e.displacement);
            // Near the minimum the energy's rounding hides its fall: a step that does not rise
            // beyond that rounding is taken.
            if (next.ok) {
                const double nextGradient = next.gradient.cwiseAbs().cwiseQuotient(unit).maxCoeff();
                if (next.energy < e.energy || (next.energy - e.energy <= tolerances::rounding * energyScale_ &&
                                               nextGradient < out.relativeGradient)) {
                    break;
                }
            }
            t *= 0.5;
        }
        if (!next.ok) {
            out.message = "no equilibrium found near " + epsText(eps) + ": " + next.message;
            return out;
        }
        const double before = out.relativeGradient;
        const double after = next.gradient.cwiseAbs().cwiseQuotient(unit).maxCoeff();
        if (after > 0.5 * before && t == 1.0 && before < tolerances::newtonFloor) {
            break; // the rounding floor: the step gains nothing the derivatives can see
        }
        eps += t * step;
        e = std::move(next);
        out.relativeGradient = after;
        ++out.iterations;
        if (it + 1 == maxIterations) {
            out.message = "Newton's method did not converge in " + std::to_string(maxIterations) + " steps";
            return out;
        }
    }
    // A point where the gradient vanishes is an equilibrium; a stable one only where the reduced
    // Hessian is positive definite there too (a saddle is not a minimum).
    if (!positiveDefinite(e.hessian)) {
        out.message = "the equilibrium at " + epsText(eps) +
                      " is not stable (the reduced Hessian is not positive definite there)";
        return out;
    }
    out.eps = eps;
    out.displacement = e.displacement;
    out.reducedHessian = e.hessian;
    std::vector<double> forces;
    std::vector<double> shear;
    for (int i = 0; i < solver_->fingerCount(); ++i) {
        const FingerDisplacement& d = e.displacement[static_cast<std::size_t>(i)];
        Eigen::VectorXd w(d.alpha.size() + d.beta.size());
        w << d.alpha, d.beta;
        Eigen::Matrix3Xd f;
        solver_->energy(i).evaluate(eps, w, nullptr, nullptr, &f);
        for (Eigen::Index c = 0; c < f.cols(); ++c) {
            forces.push_back(-f(0, c));
            shear.push_back(-f(1, c));
        }
    }
    out.normalForces = Eigen::Map<const Eigen::VectorXd>(forces.data(), static_cast<Eigen::Index>(forces.size()));
    out.tangentialForces = Eigen::Map<const Eigen::VectorXd>(shear.data(), static_cast<Eigen::Index>(shear.size()));
    out.ok = true;
    return out;
}

} // namespace prehensile
