#include "design/Optimise.h"

#include "collision/LayoutFinding.h"
#include "design/Halton.h"
#include "design/detail/OptimiseRun.h"
#include "model/Tolerances.h"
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

namespace prehensile {

using namespace detail; // the run and its words (design/detail/OptimiseRun.h)

namespace {

std::string checkOptions(const Grasp& grasp, const std::vector<DesignParameter>& parameters,
                         const OptimiseOptions& options)
{
    if (parameters.empty()) {
        return "param: no parameter to optimise (give at least one PATH LOWER UPPER)";
    }
    if (parameters.size() > static_cast<std::size_t>(maxDesignParameters)) {
        return "param: at most " + std::to_string(maxDesignParameters) + " parameters, got " +
               std::to_string(parameters.size());
    }
    for (const DesignParameter& p : parameters) {
        if (!std::isfinite(p.lower) || !std::isfinite(p.upper) || !std::isfinite(p.upper - p.lower)) {
            return p.path + ": expected finite bounds whose span is finite, got " + formatNumber(p.lower) + " and " +
                   formatNumber(p.upper);
        }
        if (!(p.lower < p.upper)) {
            return p.path + ": expected a lower bound below the upper bound, got " + formatNumber(p.lower) + " and " +
                   formatNumber(p.upper);
        }
    }
    std::vector<std::string> paths;
    for (const DesignParameter& p : parameters) {
        paths.push_back(p.path);
    }
    if (std::string why = checkDesignParameters(grasp, paths, options.steps); !why.empty()) {
        return why;
    }
    for (const DesignParameter& p : parameters) {
        if (options.steps.reclose && p.path.ends_with(".normal_force")) {
            return p.path +
                   ": re-closing the hand balances and scales every normal force anew, so this one would "
                   "not stay within its bounds; optimise it with re-balancing alone, which keeps it within them";
        }
    }
    if (options.minimumNormalForce &&
        !(std::isfinite(*options.minimumNormalForce) && *options.minimumNormalForce >= 1e-9)) {
        return "minimum normal force: expected at least 1e-9 N (a force that presses), got " +
               formatNumber(*options.minimumNormalForce);
    }
    if (options.maxEvaluations < 1 || options.maxEvaluations > maxOptimiserEvaluations) {
        return "evaluations: expected 1 to " + std::to_string(maxOptimiserEvaluations) + ", got " +
               std::to_string(options.maxEvaluations);
    }
    if (!(options.tolerance > 0.0 && options.tolerance < 1.0)) {
        return "tolerance: expected a share of each range between 0 and 1, got " + formatNumber(options.tolerance);
    }
    if (options.method == OptimiserMethod::Multistart && (options.starts < 1 || options.starts > 1000)) {
        return "starts: expected 1 to 1000, got " + std::to_string(options.starts);
    }
    if (options.characteristicLength &&
        !(*options.characteristicLength >= 1e-9 && *options.characteristicLength <= 1e3)) {
        return "characteristic length: expected a length from 1e-9 to 1000 m, got " +
               formatNumber(*options.characteristicLength);
    }
    return {};
}

/// rho of the unit-free stiffness: the options' or epsilon's for the grasp given.
double characteristicLengthOf(const Grasp& grasp, const OptimiseOptions& options)
{
    if (options.characteristicLength) {
        return *options.characteristicLength;
    }
    Eigen::Vector2d origin;
    double rho = 0.0;
    defaultQualityScale(grasp, {}, origin, rho);
    return rho;
}

constexpr const char* noCharacteristicLength =
    "characteristic length: the grasp has none (no outline and no contact away from the object origin); give one";

/// Where most of a run's evaluations left the equilibrium (forces or geometry changed without
/// re-balancing), the search saw a barrier everywhere but at the start: say what would help.
void appendEquilibriumHint(OptimiseResult& result, const OptimiseOptions& options)
{
    if (options.steps.rebalance || options.steps.reclose) {
        return;
    }
    const auto off =
        std::count_if(result.evaluations.begin(), result.evaluations.end(),
                      [](const OptimiseEvaluation& e) { return e.violation.starts_with("not in equilibrium"); });
    if (2 * off > static_cast<long>(result.evaluations.size())) {
        result.message += ". " + std::to_string(off) + " of " + std::to_string(result.evaluations.size()) +
                          " evaluations were not in equilibrium: re-balance the forces at every step";
    }
}

/// The better of two evaluations: feasible over not; then the larger objective (feasible), or
/// the larger smallest normal force (not feasible); ties keep the earlier.
bool better(const OptimiseEvaluation& a, const OptimiseEvaluation& b)
{
    if (a.feasible != b.feasible) {
        return a.feasible;
    }
    if (a.feasible) {
        return a.objective > b.objective;
    }
    const double fa = std::isfinite(a.minimumNormalForce) ? a.minimumNormalForce : -1.0;
    const double fb = std::isfinite(b.minimumNormalForce) ? b.minimumNormalForce : -1.0;
    return fa > fb;
}

/// Runs NLopt from u0 and, for a multistart, from the Halton points after it, sharing the
/// evaluations left between the starts still to run; sets the stop reason, or cancelled.
void searchFromStarts(Run& run, const std::vector<double>& u0, const OptimiseOptions& options, OptimiseResult& result)
{
    const std::size_t n = u0.size();
    const bool smooth = options.objective == DesignObjective::LambdaMin;
    const auto algorithmOf = [&](OptimiserMethod m) {
        switch (m) {
        case OptimiserMethod::Gradient:
            return nlopt::LD_MMA;
        case OptimiserMethod::Slsqp:
            return nlopt::LD_SLSQP;
        case OptimiserMethod::DerivativeFree:
            return nlopt::LN_COBYLA;
        case OptimiserMethod::Multistart:
            return smooth ? nlopt::LD_MMA : nlopt::LN_COBYLA;
        }
        return nlopt::LD_MMA;
    };

    std::vector<std::vector<double>> starts{u0};
    if (options.method == OptimiserMethod::Multistart) {
        const std::array<int, maxDesignParameters> bases = haltonBases<maxDesignParameters>();
        for (int s = 1; s < std::min(options.starts, options.maxEvaluations); ++s) {
            std::vector<double> u(n);
            for (std::size_t k = 0; k < n; ++k) {
                u[k] = radicalInverse(s, bases[k]);
            }
            starts.push_back(std::move(u));
        }
    }
    try {
        for (std::size_t s = 0; s < starts.size(); ++s) {
            // What is left of the evaluations, shared between the starts still to run.
            const int left = options.maxEvaluations - static_cast<int>(run.evaluations().size());
            if (left <= 0) {
                break;
            }
            const int budget = std::max(1, left / static_cast<int>(starts.size() - s));
            run.start = static_cast<int>(s);
            nlopt::opt opt(algorithmOf(options.method), static_cast<unsigned>(n));
            opt.set_lower_bounds(std::vector<double>(n, 0.0));
            opt.set_upper_bounds(std::vector<double>(n, 1.0));
            opt.set_max_objective([](const std::vector<double>& u, std::vector<double>& grad,
                                     void* data) { return static_cast<Run*>(data)->objective(u, grad); },
                                  &run);
            if (options.minimumNormalForce) {
                opt.add_inequality_constraint(
                    [](const std::vector<double>& u, std::vector<double>& grad, void* data) {
                        return static_cast<Run*>(data)->forceConstraint(u, grad);
                    },
                    &run, tolerances::relativeZero);
            }
            opt.set_xtol_abs(options.tolerance);
            opt.set_ftol_rel(tolerances::rounding);
            opt.set_maxeval(budget);
            if (algorithmOf(options.method) == nlopt::LN_COBYLA) {
                opt.set_initial_step(0.1);
            }
            std::vector<double> u = starts[s];
            double value = 0.0;
            try {
                const nlopt::result r = opt.optimize(u, value);
                result.stopReason = nloptResultWords(r);
            } catch (const nlopt::roundoff_limited&) {
                result.stopReason = nloptResultWords(nlopt::ROUNDOFF_LIMITED);
            } catch (const std::invalid_argument& e) {
                result.stopReason = std::string("the search could not start: ") + e.what();
            } catch (const std::runtime_error& e) {
                if (dynamic_cast<const nlopt::forced_stop*>(&e) != nullptr) {
                    throw;
                }
                result.stopReason = std::string("the search failed: ") + e.what();
            }
        }
    } catch (const nlopt::forced_stop&) {
        result.cancelled = true;
        result.stopReason = "cancelled";
    }
}

/// The message of a run that evaluated something: how the best design compares with the start,
/// and its layout's errors; the best design's grasp when it is feasible.
void describeOutcome(Run& run, const OptimiseOptions& options, const std::string& clampNote, OptimiseResult& result)
{
    const std::string unit = objectiveUnit(options.objective);
    const std::string name = options.objective == DesignObjective::LambdaMin    ? "unit-free lambda_min"
                             : options.objective == DesignObjective::LoadMargin ? "the load margin"
                                                                                : "epsilon L1";
    const int count = static_cast<int>(result.evaluations.size());
    if (result.cancelled) {
        result.message = "cancelled after " + std::to_string(count) + " evaluations; nothing applied";
        return;
    }
    result.feasible = result.best.feasible;
    if (!result.feasible) {
        result.message = "no design within the bounds meets the constraints in " + std::to_string(count) +
                         " evaluations; nothing to apply. The closest: " + result.best.violation + clampNote;
        appendEquilibriumHint(result, options);
        return;
    }
    result.grasp = run.designAt(result.best.setValues);
    if (result.start.feasible) {
        result.message =
            result.best.index == result.start.index
                ? name + " " + shortNumber(result.start.objective) + " " + unit +
                      ": no better design found within the bounds in " + std::to_string(count) + " evaluations"
                : name + " raised from " + shortNumber(result.start.objective) + " to " +
                      shortNumber(result.best.objective) + " " + unit + " in " + std::to_string(count) + " evaluations";
    } else {
        result.message = "the design given breaks a constraint (" + result.start.violation + "); the best found has " +
                         name + " " + shortNumber(result.best.objective) + " " + unit + " and meets every one, in " +
                         std::to_string(count) + " evaluations";
    }
    result.message += clampNote;
    appendEquilibriumHint(result, options);
    if (result.grasp && !options.cleanLayout) {
        // The verdict is about the grasp that exists: say when the best design's layout is not one.
        const std::vector<LayoutFinding> findings = checkLayout(*result.grasp);
        const auto first = std::find_if(findings.begin(), findings.end(),
                                        [](const LayoutFinding& f) { return f.severity == FindingSeverity::Error; });
        result.layoutErrors = summarizeLayout(findings).errors;
        if (result.layoutErrors > 0 && first != findings.end()) {
            result.message += ". Its layout has " + std::to_string(result.layoutErrors) + " error" +
                              (result.layoutErrors == 1 ? "" : "s") + " (" + first->message +
                              "): the clean-layout constraint or re-closing keeps the design one that can exist";
        }
    }
}

} // namespace

std::string optimiseInputError(const Grasp& grasp, const std::vector<DesignParameter>& parameters,
                               const OptimiseOptions& options)
{
    return checkOptions(grasp, parameters, options);
}

ObjectiveGradient objectiveGradient(const Grasp& grasp, const std::vector<DesignParameter>& parameters,
                                    const OptimiseOptions& options)
{
    ObjectiveGradient result;
    if (std::string why = checkOptions(grasp, parameters, options); !why.empty()) {
        result.error = why;
        return result;
    }
    const double rho = characteristicLengthOf(grasp, options);
    if (!(std::isfinite(rho) && rho > 0.0)) {
        result.error = noCharacteristicLength;
        return result;
    }
    const std::function<void(const OptimiseEvaluation&)> quiet;
    Run run(grasp, parameters, options, quiet, rho);
    const DesignWorkspace probe(grasp, Run::pathsOf(parameters));
    std::vector<double> u(parameters.size());
    for (std::size_t k = 0; k < parameters.size(); ++k) {
        const DesignParameter& d = parameters[k];
        u[k] = (probe.parameters()[k].ref.value() - d.lower) / (d.upper - d.lower);
    }
    std::vector<double> grad(parameters.size(), 0.0);
    result.value = run.rawObjective(u, grad);
    result.gradient.resize(static_cast<Eigen::Index>(parameters.size()));
    for (std::size_t k = 0; k < parameters.size(); ++k) {
        result.gradient(static_cast<Eigen::Index>(k)) = grad[k] / (parameters[k].upper - parameters[k].lower);
    }
    result.analytic = run.analytic();
    result.ok = true;
    return result;
}

const char* designObjectiveName(DesignObjective objective)
{
    return nameOf(objectiveNames, objective, objectiveNames[0].name);
}

std::optional<DesignObjective> designObjectiveFromName(std::string_view name)
{
    return valueOf<DesignObjective>(objectiveNames, name);
}

const char* optimiserMethodName(OptimiserMethod method)
{
    return nameOf(methodNames, method, methodNames[0].name);
}

std::optional<OptimiserMethod> optimiserMethodFromName(std::string_view name)
{
    return valueOf<OptimiserMethod>(methodNames, name);
}

Eigen::Matrix3d unitFreeStiffness(const Eigen::Matrix3d& stiffness, double rho)
{
    const Eigen::DiagonalMatrix<double, 3> d(1.0, 1.0, 1.0 / rho);
    return d * stiffness * d;
}

double unitFreeLambdaMin(const Analysis& analysis, double rho, Eigen::Vector3d* eigenvector)
{
    const int allowed = 3 - analysis.immobilised;
    if (allowed <= 0) {
        if (eigenvector != nullptr) {
            eigenvector->setZero();
        }
        return std::numeric_limits<double>::infinity();
    }
    // The displacements still allowed, in the scaled coordinates (x, y, rho zeta), orthonormal.
    const Eigen::DiagonalMatrix<double, 3> d(1.0, 1.0, 1.0 / rho);
    const Eigen::DiagonalMatrix<double, 3> dInverse(1.0, 1.0, rho);
    Eigen::Matrix3d basis = Eigen::Matrix3d::Identity();
    if (analysis.immobilised > 0) {
        const Eigen::MatrixXd spanned = dInverse * analysis.eigenvectors.leftCols(allowed);
        const Eigen::HouseholderQR<Eigen::MatrixXd> qr(spanned);
        basis.leftCols(allowed) = (qr.householderQ() * Eigen::MatrixXd::Identity(3, allowed));
    }
    const Eigen::MatrixXd q = basis.leftCols(allowed);
    const Eigen::MatrixXd reduced = q.transpose() * unitFreeStiffness(analysis.stiffness, rho) * q;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(0.5 * (reduced + reduced.transpose()));
    if (solver.info() != Eigen::Success) {
        return none;
    }
    if (eigenvector != nullptr) {
        *eigenvector = d * (q * solver.eigenvectors().col(0));
    }
    return solver.eigenvalues()(0);
}

OptimiseResult optimiseDesign(const Grasp& grasp, const std::vector<DesignParameter>& parameters,
                              const OptimiseOptions& options,
                              const std::function<void(const OptimiseEvaluation&)>& progress)
{
    OptimiseResult result;
    result.objective = options.objective;
    result.method = options.method;
    result.parameters = parameters;
    if (std::string why = checkOptions(grasp, parameters, options); !why.empty()) {
        result.error = why;
        return result;
    }
    const double rho = characteristicLengthOf(grasp, options);
    if (!(std::isfinite(rho) && rho > 0.0)) {
        result.error = noCharacteristicLength;
        return result;
    }
    result.characteristicLength = rho;
    result.ok = true;

    Run run(grasp, parameters, options, progress, rho);
    const std::size_t n = parameters.size();
    std::vector<double> u0(n);
    Eigen::VectorXd p0(static_cast<Eigen::Index>(n));
    std::string clampNote;
    {
        const DesignWorkspace probe(grasp, Run::pathsOf(parameters));
        for (std::size_t k = 0; k < n; ++k) {
            result.units.push_back(probe.parameters()[k].unit);
            const double v = probe.parameters()[k].ref.value();
            const DesignParameter& d = parameters[k];
            const double clamped = std::clamp(v, d.lower, d.upper);
            // Outside by rounding only (a re-balanced force a hair below its bound): no note.
            if (std::abs(clamped - v) > tolerances::relativeZero * std::max(std::abs(v), std::abs(clamped)) &&
                clampNote.empty()) {
                clampNote = " (" + d.path + " = " + shortNumber(v) +
                            " lies outside its bounds: the search started at " + shortNumber(clamped) + ")";
            }
            u0[k] = std::clamp((clamped - d.lower) / (d.upper - d.lower), 0.0, 1.0);
            p0(static_cast<Eigen::Index>(k)) = clamped;
        }
    }
    run.setStart(u0, p0);

    searchFromStarts(run, u0, options, result);
    result.evaluations = run.evaluations();
    if (result.evaluations.empty()) {
        result.cancelled = true;
        result.message = "cancelled before the first evaluation; nothing to apply";
        return result;
    }
    result.start = result.evaluations.front();
    result.best = result.start;
    for (const OptimiseEvaluation& e : result.evaluations) {
        if (better(e, result.best)) {
            result.best = e;
        }
    }
    if (result.start.feasible && result.best.feasible &&
        result.best.objective - result.start.objective <= run.significantGain()) {
        result.best = result.start; // no gain beyond rounding: the design given stays
    }
    describeOutcome(run, options, clampNote, result);
    return result;
}

} // namespace prehensile
