#pragma once

// The optimiser's run: the state its NLopt callbacks share, and the words and names it uses.
// Included by design/Optimise.cpp alone (which the file would otherwise take past 700 lines).

#include "design/Optimise.h"
#include "model/EnumNames.h"
#include "model/Tolerances.h"

#include "collision/LayoutFinding.h"
#include "model/Validation.h"
#include "quality/GraspQuality.h"
#include "quality/LoadMargin.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlopt.hpp>

namespace prehensile::detail {

constexpr double none = std::numeric_limits<double>::quiet_NaN();

/// A number for a message: six significant digits (the file keeps every digit).
inline std::string shortNumber(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return buffer;
}

template <typename E> using Named = EnumName<E>;

constexpr std::array<Named<DesignObjective>, 3> objectiveNames{{{DesignObjective::LambdaMin, "lambda_min"},
                                                                {DesignObjective::LoadMargin, "margin"},
                                                                {DesignObjective::EpsilonL1, "epsilon"}}};
constexpr std::array<Named<OptimiserMethod>, 4> methodNames{{{OptimiserMethod::Gradient, "mma"},
                                                             {OptimiserMethod::Slsqp, "slsqp"},
                                                             {OptimiserMethod::DerivativeFree, "cobyla"},
                                                             {OptimiserMethod::Multistart, "multistart"}}};

inline const char* objectiveUnit(DesignObjective objective)
{
    static constexpr EnumName<DesignObjective> names[] = {
        {DesignObjective::LambdaMin, "N/m"}, {DesignObjective::LoadMargin, "N"}, {DesignObjective::EpsilonL1, "N/N"}};
    return nameOf(names, objective, "");
}

/// The smallest normal force of a grasp and where it is.
inline double smallestNormalForce(const Grasp& g, std::string* where)
{
    double smallest = std::numeric_limits<double>::infinity();
    for (std::size_t f = 0; f < g.fingers.size(); ++f) {
        const Finger& finger = g.fingers[f];
        const std::string fp = "fingers[" + std::to_string(f) + "]";
        for (std::size_t k = 0; k < finger.baseContacts.size(); ++k) {
            if (finger.baseContacts[k].normalForce < smallest) {
                smallest = finger.baseContacts[k].normalForce;
                if (where != nullptr) {
                    *where = fp + ".contacts[" + std::to_string(k) + "]";
                }
            }
        }
        for (std::size_t j = 0; j < finger.joints.size(); ++j) {
            for (std::size_t k = 0; k < finger.joints[j].link.contacts.size(); ++k) {
                if (finger.joints[j].link.contacts[k].normalForce < smallest) {
                    smallest = finger.joints[j].link.contacts[k].normalForce;
                    if (where != nullptr) {
                        *where = fp + ".joints[" + std::to_string(j) + "].contacts[" + std::to_string(k) + "]";
                    }
                }
            }
        }
    }
    return smallest;
}

inline std::string nloptResultWords(nlopt::result r)
{
    switch (r) {
    case nlopt::SUCCESS:
        return "converged";
    case nlopt::STOPVAL_REACHED:
        return "the objective reached its target";
    case nlopt::FTOL_REACHED:
        return "the objective stopped changing";
    case nlopt::XTOL_REACHED:
        return "the parameters stopped changing";
    case nlopt::MAXEVAL_REACHED:
        return "the most evaluations allowed were spent";
    case nlopt::MAXTIME_REACHED:
        return "the time allowed was spent";
    case nlopt::ROUNDOFF_LIMITED:
        return "rounding errors stopped the search";
    case nlopt::FORCED_STOP:
        return "stopped";
    default:
        return "the search failed";
    }
}

/// One run's state, shared by the NLopt callbacks.
class Run {
public:
    Run(const Grasp& grasp, const std::vector<DesignParameter>& parameters, const OptimiseOptions& options,
        const std::function<void(const OptimiseEvaluation&)>& progress, double rho)
        : workspace_(grasp, pathsOf(parameters)), parameters_(parameters), options_(options), progress_(progress),
          rho_(rho)
    {
        // A force the optimiser sets stays within its bounds through the re-balance.
        std::vector<std::pair<double, double>> bounds;
        for (const DesignParameter& p : parameters) {
            bounds.emplace_back(p.lower, p.upper);
        }
        workspace_.boundForces(bounds);
        // Analytic d lambda / dp needs the same contacts and the same S_p everywhere: re-closing
        // can move or create contacts (with the first contact's surface), so then every
        // derivative is a central difference.
        analytic_.assign(parameters.size(), false);
        if (options.objective == DesignObjective::LambdaMin && !options.steps.reclose) {
            AnalysisOptions o;
            std::optional<Grasp> moved;
            std::vector<double> values;
            for (const ParameterResolution& r : workspace_.parameters()) {
                values.push_back(r.ref.value());
            }
            if (const Grasp* g = workspace_.apply(values, options.steps, moved)) {
                const Analysis a = analyze(*g, o);
                for (std::size_t k = 0; k < parameters.size(); ++k) {
                    for (const Sensitivity& s : a.sensitivities) {
                        analytic_[k] = analytic_[k] || parameterPath(s) == parameters[k].path;
                    }
                }
            }
        }
        // Which parameters can move a normal force: the forces themselves, and any of them when
        // the steps re-close or re-balance.
        forceDependent_.assign(parameters.size(), options.steps.reclose || options.steps.rebalance);
        for (std::size_t k = 0; k < parameters.size(); ++k) {
            forceDependent_[k] = forceDependent_[k] || parameters[k].path.ends_with(".normal_force");
        }
    }

    static std::vector<std::string> pathsOf(const std::vector<DesignParameter>& parameters)
    {
        std::vector<std::string> paths;
        for (const DesignParameter& p : parameters) {
            paths.push_back(p.path);
        }
        return paths;
    }

    std::size_t size() const { return parameters_.size(); }
    const std::vector<OptimiseEvaluation>& evaluations() const { return evaluations_; }
    int start = 0;
    double penalty = -1.0;

    /// The start in u and its exact values: u maps back to them bit for bit (lower + u (upper -
    /// lower) would round a value of a wide range).
    void setStart(const std::vector<double>& u, const Eigen::VectorXd& p)
    {
        startU_ = u;
        startP_ = p;
    }

    Eigen::VectorXd valuesOf(const std::vector<double>& u) const
    {
        if (u == startU_) {
            return startP_;
        }
        Eigen::VectorXd p(static_cast<Eigen::Index>(u.size()));
        for (std::size_t k = 0; k < u.size(); ++k) {
            const DesignParameter& d = parameters_[k];
            const double uk = std::clamp(u[k], 0.0, 1.0);
            p(static_cast<Eigen::Index>(k)) = uk >= 1.0 ? d.upper : d.lower + uk * (d.upper - d.lower);
        }
        return p;
    }

    /// The design at values p: the steps, analyze() and the constraints. The grasp analysed is
    /// kept in `kept` when given.
    OptimiseEvaluation evaluate(const Eigen::VectorXd& p, Analysis* analysisOut = nullptr,
                                std::optional<Grasp>* kept = nullptr)
    {
        if (options_.cancel != nullptr && options_.cancel->load(std::memory_order_relaxed)) {
            throw nlopt::forced_stop();
        }
        OptimiseEvaluation e;
        e.start = start;
        e.values = p;
        e.setValues = p;
        e.objective = none;
        e.lambdaMin = none;
        e.minimumNormalForce = none;
        std::optional<Grasp> moved;
        std::string why;
        const Grasp* g = workspace_.apply(std::span<const double>(p.data(), static_cast<std::size_t>(p.size())),
                                          options_.steps, moved, &why);
        if (g == nullptr) {
            e.violation = why;
            return e;
        }
        if (moved) {
            // Re-balancing or re-closing may have moved a parameter (a force): report the design's.
            for (std::size_t k = 0; k < parameters_.size(); ++k) {
                const ParameterResolution r = resolveParameter(*moved, parameters_[k].path);
                if (r.ok()) {
                    e.values(static_cast<Eigen::Index>(k)) = r.ref.value();
                }
            }
        }
        std::string weakest;
        e.minimumNormalForce = smallestNormalForce(*g, &weakest);
        AnalysisOptions ao;
        ao.sensitivities = analysisOut != nullptr;
        Analysis a = analyze(*g, ao);
        e.verdict = a.verdict;
        if (a.valid()) {
            e.lambdaMin = unitFreeLambdaMin(a, rho_);
            const double largest = unitFreeStiffness(a.stiffness, rho_).cwiseAbs().maxCoeff();
            if (options_.objective == DesignObjective::LambdaMin && std::isfinite(largest)) {
                scale_ = std::max(scale_, largest);
            }
        }
        switch (options_.objective) {
        case DesignObjective::LambdaMin:
            e.objective = e.lambdaMin;
            break;
        case DesignObjective::LoadMargin: {
            if (a.valid()) {
                const LoadMargin m = loadMargin(*g, a, 360);
                e.objective = m.ok ? m.weakest.margin : none;
                if (!m.ok) {
                    why = "no load margin: " + m.error;
                }
            }
            break;
        }
        case DesignObjective::EpsilonL1:
            e.objective = graspQuality(*g).epsilonL1;
            break;
        }
        // The constraints, the first that fails named.
        if (!a.valid()) {
            e.violation = "no analysis: " + a.reason;
        } else if (!a.inEquilibrium) {
            e.violation = "not in equilibrium (G^fs = (" + shortNumber(a.wrench.x()) + " N, " +
                          shortNumber(a.wrench.y()) + " N, " + shortNumber(a.wrench.z()) +
                          " Nm)): re-balance the forces at every step";
        } else if (options_.minimumNormalForce &&
                   e.minimumNormalForce < *options_.minimumNormalForce * (1.0 - tolerances::relativeZero)) {
            e.violation = "the normal force at " + weakest + " is " + shortNumber(e.minimumNormalForce) +
                          " N, below the minimum " + shortNumber(*options_.minimumNormalForce) + " N";
        } else if (!std::isfinite(e.objective) && !(std::isinf(e.objective) && e.objective > 0.0)) {
            e.violation = why.empty() ? std::string("no value of the objective there") : why;
        } else if (options_.cleanLayout) {
            const std::vector<LayoutFinding> findings = checkLayout(*g);
            const LayoutSummary s = summarizeLayout(findings);
            if (s.errors > 0 || s.incomplete) {
                const auto first = std::find_if(findings.begin(), findings.end(), [](const LayoutFinding& f) {
                    return f.severity == FindingSeverity::Error;
                });
                e.violation = "layout: " + (first != findings.end() ? first->message : std::string("not checked"));
            }
        }
        e.feasible = e.violation.empty();
        if (options_.objective != DesignObjective::LambdaMin && std::isfinite(e.objective)) {
            scale_ = std::max(scale_, std::abs(e.objective));
        }
        if (analysisOut != nullptr) {
            *analysisOut = std::move(a);
        }
        if (kept != nullptr) {
            *kept = moved ? std::move(moved) : std::optional<Grasp>(*g);
        }
        return e;
    }

    /// The evaluation NLopt asks for, recorded and reported.
    const OptimiseEvaluation& record(const std::vector<double>& u, Analysis* analysis)
    {
        OptimiseEvaluation e = evaluate(valuesOf(u), analysis);
        e.index = static_cast<int>(evaluations_.size());
        evaluations_.push_back(std::move(e));
        lastU_ = u;
        if (progress_) {
            progress_(evaluations_.back());
        }
        return evaluations_.back();
    }

    /// The value NLopt maximises: the objective, or where the design has none or breaks a
    /// constraint other than the force's (which NLopt handles), the penalty: a value below any
    /// the run has seen, so that the search turns back.
    double objective(const std::vector<double>& u, std::vector<double>& grad)
    {
        if (std::any_of(u.begin(), u.end(), [](double v) { return !std::isfinite(v); })) {
            std::fill(grad.begin(), grad.end(), 0.0); // a step NLopt could not take: turn back
            return penaltyValue();
        }
        Analysis a;
        const OptimiseEvaluation& e = record(u, grad.empty() ? nullptr : &a);
        const bool forceOnly = e.violation.starts_with("the normal force at");
        double value = e.objective;
        if (std::isinf(value) && value > 0.0) {
            // Immobilised at first order: nothing to raise further.
            value = std::numeric_limits<double>::max();
        }
        const bool usable = std::isfinite(value) && (e.feasible || forceOnly);
        if (usable) {
            lowest_ = std::min(lowest_, value);
        }
        if (!grad.empty()) {
            gradients(u, e, a, grad, usable);
        }
        return usable ? value : penaltyValue();
    }

    /// The objective at u and its gradient in u, whether or not the design meets the constraints.
    double rawObjective(const std::vector<double>& u, std::vector<double>& grad)
    {
        Analysis a;
        const OptimiseEvaluation& e = record(u, &a);
        gradients(u, e, a, grad, std::isfinite(e.objective));
        return e.objective;
    }

    const std::vector<bool>& analytic() const { return analytic_; }
    /// A gain below this is rounding, not a better design: 1e-9 of the objective's scale (the
    /// verdict's own zero band for eigenvalues).
    double significantGain() const { return tolerances::relativeZero * scale_; }

    /// c(u) = (f_min - smallest normal force) / f_min <= 0.
    double forceConstraint(const std::vector<double>& u, std::vector<double>& grad)
    {
        const OptimiseEvaluation* e = nullptr;
        if (!evaluations_.empty() && u == lastU_) {
            e = &evaluations_.back();
        } else {
            e = &record(u, nullptr);
        }
        const double fmin = *options_.minimumNormalForce;
        const double smallest = std::isfinite(e->minimumNormalForce) ? e->minimumNormalForce : 0.0;
        if (!grad.empty()) {
            const std::vector<double> g = forceGradient(u);
            for (std::size_t k = 0; k < grad.size(); ++k) {
                grad[k] = -g[k] / fmin;
            }
        }
        return (fmin - smallest) / fmin;
    }

private:
    double penaltyValue() const
    {
        const double floor = std::isfinite(lowest_) ? lowest_ : 0.0;
        return floor - 10.0 * (1.0 + std::abs(floor));
    }

    /// The step of a central difference in u (a share of each range): the truncation error
    /// h^2 f''' / 6 and the rounding error eps |f| / h balance near 1e-5 for these smooth,
    /// O(1)-scaled functions.
    static constexpr double step = 1e-5;

    /// Probes at u with u_k moved by +-step (one-sided at a bound): the objective's and the
    /// smallest force's differences along k.
    void probe(const std::vector<double>& u, std::size_t k, double& dObjective, double& dForce)
    {
        std::vector<double> lo = u;
        std::vector<double> hi = u;
        hi[k] = std::min(1.0, u[k] + step);
        lo[k] = std::max(0.0, u[k] - step);
        const OptimiseEvaluation a = evaluate(valuesOf(lo));
        const OptimiseEvaluation b = evaluate(valuesOf(hi));
        const double du = hi[k] - lo[k];
        dObjective = du > 0.0 && std::isfinite(a.objective) && std::isfinite(b.objective)
                         ? (b.objective - a.objective) / du
                         : 0.0;
        dForce = du > 0.0 && std::isfinite(a.minimumNormalForce) && std::isfinite(b.minimumNormalForce)
                     ? (b.minimumNormalForce - a.minimumNormalForce) / du
                     : 0.0;
    }

    void gradients(const std::vector<double>& u, const OptimiseEvaluation& e, const Analysis& a,
                   std::vector<double>& grad, bool usable)
    {
        std::fill(grad.begin(), grad.end(), 0.0);
        if (!usable) {
            return; // the penalty is flat
        }
        Eigen::Vector3d v = Eigen::Vector3d::Zero();
        const bool analyticHere = options_.objective == DesignObjective::LambdaMin && a.valid() && a.immobilised == 0 &&
                                  std::isfinite(unitFreeLambdaMin(a, rho_, &v));
        for (std::size_t k = 0; k < size(); ++k) {
            const double range = parameters_[k].upper - parameters_[k].lower;
            bool done = false;
            if (analyticHere && analytic_[k]) {
                for (const Sensitivity& s : a.sensitivities) {
                    if (parameterPath(s) == parameters_[k].path) {
                        grad[k] = s.eigenvalueDerivative(v) * range;
                        done = true;
                        break;
                    }
                }
            }
            if (!done) {
                double dForce = 0.0;
                probe(u, k, grad[k], dForce);
            }
        }
        (void)e;
    }

    std::vector<double> forceGradient(const std::vector<double>& u)
    {
        std::vector<double> g(size(), 0.0);
        for (std::size_t k = 0; k < size(); ++k) {
            if (forceDependent_[k]) {
                double dObjective = 0.0;
                probe(u, k, dObjective, g[k]);
            }
        }
        return g;
    }

    DesignWorkspace workspace_;
    const std::vector<DesignParameter>& parameters_;
    const OptimiseOptions& options_;
    const std::function<void(const OptimiseEvaluation&)>& progress_;
    double rho_;
    std::vector<bool> analytic_;
    std::vector<bool> forceDependent_;
    std::vector<OptimiseEvaluation> evaluations_;
    std::vector<double> lastU_;
    std::vector<double> startU_;
    double scale_ = 0.0; ///< the largest |entry| of a unit-free H^fs seen (or |objective|)
    Eigen::VectorXd startP_;
    double lowest_ = std::numeric_limits<double>::infinity();

public:
    /// The design at the values with the steps applied (for the result).
    std::optional<Grasp> designAt(const Eigen::VectorXd& p)
    {
        std::optional<Grasp> kept;
        evaluate(p, nullptr, &kept);
        return kept;
    }
};

} // namespace prehensile::detail
