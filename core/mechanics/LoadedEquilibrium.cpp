#include "mechanics/LoadedEquilibrium.h"

#include "mechanics/Load.h"
#include "model/PartPath.h"
#include "model/Validation.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace prehensile {

void loadDerivatives(const Grasp& grasp, const Eigen::Vector3d& eps, Eigen::Vector3d& gradient,
                     Eigen::Matrix3d& hessian)
{
    // V = -m g_o . ((x, y) + R(zeta) c) - F . (x, y) - M zeta (Load.h)
    const ObjectLoad& load = grasp.load;
    const Eigen::Vector2d weight = load.mass * gravityInObjectFrame(grasp);
    const double c = std::cos(eps.z());
    const double s = std::sin(eps.z());
    const Eigen::Vector2d& p = load.centreOfMass;
    const Eigen::Vector2d turned(c * p.x() - s * p.y(), s * p.x() + c * p.y()); // R(zeta) c
    const Eigen::Vector2d turnedRate(-turned.y(), turned.x());                  // R'(zeta) c
    gradient.head<2>() = -weight - load.externalWrench.head<2>();
    gradient.z() = -weight.dot(turnedRate) - load.externalWrench.z();
    hessian.setZero();
    hessian(2, 2) = weight.dot(turned); // -m g_o . R''(zeta) c, R'' = -R
}

namespace {

struct Evaluation {
    bool ok = false;
    std::string message;
    double energy = 0.0;
    Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
    Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
    std::vector<FingerDisplacement> displacement;
};

Evaluation evaluate(const Grasp& grasp, const LargeMotionSolver& solver, const Eigen::Vector3d& eps,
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
    loadDerivatives(grasp, eps, loadGradient, loadHessian);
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

} // namespace

LoadedEquilibrium loadedEquilibrium(const Grasp& grasp, const Analysis& analysis, const Eigen::Vector3d& applied,
                                    const MinimizeOptions& options, const Eigen::Vector3d* start)
{
    LoadedEquilibrium out;
    if (!analysis.valid() || !(analysis.eigenvalues(0) > 0.0)) {
        out.message =
            "the grasp has no stable equilibrium to load (" + std::string(verdictName(analysis.verdict)) + ")";
        return out;
    }
    const LargeMotionSolver solver(grasp, options);
    if (!solver.problem().empty()) {
        out.message = solver.problem();
        return out;
    }
    // Units of the gradient: the forces (N) and the forces times the grasp's lever arm (Nm).
    double force = applied.head<2>().norm() + analysis.loadWrench.head<2>().norm();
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
    force = force > 0.0 ? force : 1.0;
    const Eigen::Vector3d h3 = analysis.stiffness.diagonal().cwiseAbs();
    const double lever = h3.z() > 0.0 && h3.x() > 0.0 ? std::sqrt(h3.z() / std::max(h3.x(), h3.y())) : 1.0;
    const Eigen::Vector3d unit(force, force, force * lever);
    double energyScale = 0.0; // of the springs' energies, J: the rounding of E is about 1e-16 of it
    for (int i = 0; i < solver.fingerCount(); ++i) {
        energyScale += solver.energy(i).energyScale();
    }

    // Start from the linear model's displacement: H^fs eps = applied.
    Eigen::Vector3d eps = start != nullptr ? *start : Eigen::Vector3d(analysis.stiffness.ldlt().solve(applied));
    Evaluation e = evaluate(grasp, solver, eps, applied, nullptr);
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
        const Eigen::LDLT<Eigen::Matrix3d> ldlt(e.hessian);
        if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().array() > 0.0).all()) {
            out.message = "the reduced Hessian is not positive definite at eps = (" + formatNumber(eps.x()) + " m, " +
                          formatNumber(eps.y()) + " m, " + formatNumber(eps.z()) +
                          " rad): the object has no stable equilibrium under this load";
            return out;
        }
        const Eigen::Vector3d step = -ldlt.solve(e.gradient);
        double t = 1.0;
        Evaluation next;
        for (int halving = 0; halving < 30; ++halving) {
            next = evaluate(grasp, solver, eps + t * step, applied, &e.displacement);
            // Near the minimum the energy's rounding hides its fall: a step that does not rise
            // beyond that rounding is taken.
            if (next.ok) {
                const double nextGradient = next.gradient.cwiseAbs().cwiseQuotient(unit).maxCoeff();
                if (next.energy < e.energy ||
                    (next.energy - e.energy <= 1e-12 * energyScale && nextGradient < out.relativeGradient)) {
                    break;
                }
            }
            t *= 0.5;
        }
        if (!next.ok) {
            out.message = "no equilibrium found near eps = (" + formatNumber(eps.x()) + " m, " + formatNumber(eps.y()) +
                          " m, " + formatNumber(eps.z()) + " rad): " + next.message;
            return out;
        }
        const double before = out.relativeGradient;
        const double after = next.gradient.cwiseAbs().cwiseQuotient(unit).maxCoeff();
        if (after > 0.5 * before && t == 1.0 && before < 1e-8) {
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
    out.eps = eps;
    out.displacement = e.displacement;
    std::vector<double> forces;
    std::vector<double> shear;
    for (int i = 0; i < solver.fingerCount(); ++i) {
        const FingerDisplacement& d = e.displacement[static_cast<std::size_t>(i)];
        Eigen::VectorXd w(d.alpha.size() + d.beta.size());
        w << d.alpha, d.beta;
        Eigen::Matrix3Xd f;
        solver.energy(i).evaluate(eps, w, nullptr, nullptr, &f);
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
