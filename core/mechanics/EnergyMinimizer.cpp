#include "mechanics/EnergyMinimizer.h"

#include "model/Tolerances.h"
#include "model/Validation.h"

#include <Eigen/Cholesky>
#include <cmath>

namespace prehensile {

MinimizeResult minimizeFingerEnergy(const FingerEnergyFunction& f, const Eigen::Vector3d& eps,
                                    const Eigen::VectorXd& start, const MinimizeOptions& options)
{
    const int m = f.internalSize();
    MinimizeResult r;
    r.w = start;
    if (start.size() != m || !start.allFinite() || !eps.allFinite()) {
        r.message = "the start has " + std::to_string(start.size()) + " values for " + std::to_string(m) +
                    " finger coordinates or is not finite";
        r.w = Eigen::VectorXd::Zero(m);
        return r;
    }
    const double tolerance = options.relativeTolerance * f.energyScale();
    Eigen::VectorXd g;
    Eigen::MatrixXd h;
    Eigen::VectorXd w = start;
    if (f.constrained()) {
        // Onto the constraints (the columns of T have disjoint supports, so T^T T is diagonal).
        const Eigen::MatrixXd& t = f.freeBasis();
        const Eigen::VectorXd norms = t.colwise().squaredNorm().transpose();
        w = t * (t.transpose() * start).cwiseQuotient(norms);
    }
    Eigen::VectorXd scale(m);
    Eigen::VectorXd trial(m);
    double previousDecrement = -1.0;
    int fullSteps = 0;
    for (int it = 0; it <= options.maxIterations; ++it) {
        const double e = f.evaluate(eps, w, &g, &h);
        if (!std::isfinite(e) || !g.allFinite() || !h.allFinite()) {
            r.message = "the energy is not finite at the object displacement (" + formatNumber(eps.x()) + ", " +
                        formatNumber(eps.y()) + ", " + formatNumber(eps.z()) + ")";
            return r;
        }
        r.w = w;
        r.energy = e;
        r.iterations = it;
        // Newton over the free coordinates w = T w_free (rolling and sticking contacts).
        const Eigen::MatrixXd& basis = f.freeBasis();
        const Eigen::Index mf = basis.cols();
        const Eigen::VectorXd gf = f.constrained() ? Eigen::VectorXd(basis.transpose() * g.tail(m)) : g.tail(m);
        r.gradient = f.constrained() ? Eigen::VectorXd(basis * gf) : gf;
        if (mf == 0) {
            r.converged = true;
            return r;
        }
        const Eigen::MatrixXd hf = f.constrained()
                                       ? Eigen::MatrixXd(basis.transpose() * h.bottomRightCorner(m, m) * basis)
                                       : Eigen::MatrixXd(h.bottomRightCorner(m, m));
        // Jacobi scaling: alpha (m) and beta (rad or m) on one footing.
        scale.resize(mf);
        for (Eigen::Index k = 0; k < mf; ++k) {
            const double d = std::abs(hf(k, k));
            scale(k) = d > 0.0 ? 1.0 / std::sqrt(d) : 1.0;
        }
        Eigen::MatrixXd hs = scale.asDiagonal() * hf * scale.asDiagonal();
        const Eigen::VectorXd gs = scale.cwiseProduct(gf);
        Eigen::LLT<Eigen::MatrixXd> llt(hs);
        for (double shift = tolerances::firstHessianShift; llt.info() != Eigen::Success && shift < 1e10;
             shift *= 10.0) {
            llt.compute(hs + shift * Eigen::MatrixXd::Identity(mf, mf)); // Levenberg-Marquardt shift
        }
        if (llt.info() != Eigen::Success) {
            r.message = "the finger Hessian U_ww cannot be made positive definite";
            return r;
        }
        const Eigen::VectorXd stepFree = -scale.cwiseProduct(llt.solve(gs));
        const Eigen::VectorXd step = f.constrained() ? Eigen::VectorXd(basis * stepFree) : stepFree;
        const double decrement = -gf.dot(stepFree);
        r.decrement = decrement;
        if (decrement <= tolerance) {
            r.converged = true;
            return r;
        }
        if (it == options.maxIterations) {
            break;
        }
        // Near the minimum the energy cannot see Newton's gain any more (its rounding is about
        // 1e-16 of the spring energies): there the full step is taken, as Newton converges
        // quadratically, and a decrement that no longer falls fourfold per step is the floor of
        // rounding.
        const double roundingLevel = options.roundingTolerance * f.energyScale();
        if (decrement <= roundingLevel) {
            // From 1e-12 of the energy scale two quadratic steps reach the rounding floor.
            if ((previousDecrement >= 0.0 && decrement > 0.25 * previousDecrement) || fullSteps >= 4) {
                r.converged = true;
                return r;
            }
            previousDecrement = decrement;
            ++fullSteps;
            w += step;
            continue;
        }
        previousDecrement = -1.0;
        fullSteps = 0;
        double t = 1.0;
        bool accepted = false;
        for (int halving = 0; halving < 40; ++halving, t *= 0.5) {
            trial = w + t * step;
            const double et = f.evaluate(eps, trial);
            if (std::isfinite(et) && et <= e - tolerances::armijo * t * decrement) {
                accepted = true;
                break;
            }
        }
        if (!accepted) {
            r.message = "the energy does not fall along Newton's step (decrement " + formatNumber(decrement) + " J)";
            return r;
        }
        w = trial;
    }
    r.message = "no minimum within " + std::to_string(options.maxIterations) + " Newton iterations (decrement " +
                formatNumber(r.decrement) + " J)";
    return r;
}

} // namespace prehensile
