// The optimiser (docs/design.md, "Optimisation"): the unit-free lambda_min and its gradient, the
// design it reaches against a brute-force grid, the constraints it keeps and how it reports a
// run that cannot meet them.

#include "design/Optimise.h"
#include "ExampleProjects.h"
#include "RandomGrasps.h"
#include "TestGrasps.h"
#include "collision/LayoutFinding.h"
#include "equilibrium/ForceBalance.h"
#include "io/DesignJson.h"
#include "mechanics/ParameterPath.h"
#include "quality/GraspQuality.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <atomic>
#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace prehensile;

namespace {

Grasp example(const std::string& name)
{
    for (auto& [file, grasp] : test::exampleGrasps()) {
        if (file == name) {
            return grasp;
        }
    }
    throw std::runtime_error("no project " + name);
}

double rhoOf(const Grasp& g)
{
    Eigen::Vector2d origin;
    double rho = 0.0;
    defaultQualityScale(g, {}, origin, rho);
    return rho;
}

/// The four contacts' field of the paper's grasp (two fingers of two links, a contact each).
std::vector<DesignParameter> fourContacts(const std::string& field, double lower, double upper)
{
    std::vector<DesignParameter> out;
    for (int f = 0; f < 2; ++f) {
        for (int j = 0; j < 2; ++j) {
            out.push_back({"fingers[" + std::to_string(f) + "].joints[" + std::to_string(j) + "].contacts[0]." + field,
                           lower, upper});
        }
    }
    return out;
}

/// unitFreeLambdaMin of the grasp with the values set (and balanced when asked): what the
/// optimiser must report for that design, computed without it.
double lambdaAt(const Grasp& g, const std::vector<DesignParameter>& params, const Eigen::VectorXd& values,
                bool rebalance, double rho)
{
    Grasp copy = g;
    for (std::size_t k = 0; k < params.size(); ++k) {
        ParameterResolution r = resolveParameter(copy, params[k].path);
        EXPECT_TRUE(r.ok()) << r.error;
        r.ref.set(values(static_cast<Eigen::Index>(k)));
    }
    if (rebalance) {
        ForceBalance b = balanceForces(copy);
        EXPECT_TRUE(b.balanced) << b.error;
        copy = *b.grasp;
    }
    AnalysisOptions o;
    o.sensitivities = false;
    return unitFreeLambdaMin(analyze(copy, o), rho);
}

} // namespace

// D H D with D = diag(1, 1, 1/rho), entry by entry, and its lambda_1 in closed form for a diagonal
// H^fs: min(h_xx, h_yy, h_zz / rho^2).
TEST(UnitFreeStiffness, DividesTheRotationRowsAndColumnsByRho)
{
    Eigen::Matrix3d h;
    h << 300.0, 20.0, 0.5, 20.0, 150.0, -0.25, 0.5, -0.25, 0.02;
    const double rho = 0.0125;
    const Eigen::Matrix3d u = unitFreeStiffness(h, rho);
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
            const double scale = (r == 2 ? 1.0 / rho : 1.0) * (c == 2 ? 1.0 / rho : 1.0);
            EXPECT_DOUBLE_EQ(u(r, c), h(r, c) * scale) << r << "," << c;
        }
    }
    Analysis a;
    a.verdict = Verdict::Stable;
    a.stiffness = Eigen::Vector3d(300.0, 150.0, 0.02).asDiagonal();
    // 0.02 / 0.0125^2 = 128 N/m: the rotation is now the weakest direction.
    Eigen::Vector3d v;
    EXPECT_NEAR(unitFreeLambdaMin(a, rho, &v), 128.0, 1e-12);
    // v is the eps whose (x, y, rho zeta) is a unit vector: a pure rotation of 1 / rho.
    EXPECT_NEAR(std::abs(v.z()) * rho, 1.0, 1e-15);
    EXPECT_NEAR(v.head<2>().norm(), 0.0, 1e-15);
    a.stiffness(2, 2) = 0.2; // 1280 N/m: x is the weakest again
    EXPECT_NEAR(unitFreeLambdaMin(a, rho), 150.0, 1e-12);
}

// A congruence keeps the inertia (Sylvester): the unit-free lambda_1 has the sign of lambda_1 on
// every random grasp, and every example project, rigid ones included (their allowed subspace).
TEST(UnitFreeStiffness, KeepsTheSignOfLambdaMin)
{
    int positive = 0;
    int negative = 0;
    const auto check = [&](const Grasp& g, const std::string& name) {
        const Analysis a = analyze(g);
        if (!a.valid() || std::isinf(a.eigenvalues(0))) {
            return;
        }
        const double tolerance = 1e-9 * a.eigenvalues.cwiseAbs().cwiseMin(1e300).maxCoeff();
        if (std::abs(a.eigenvalues(0)) <= tolerance) {
            return; // zero: no sign to keep
        }
        const double u = unitFreeLambdaMin(a, rhoOf(g));
        EXPECT_EQ(u > 0.0, a.eigenvalues(0) > 0.0) << name << ": " << u << " against " << a.eigenvalues(0);
        (a.eigenvalues(0) > 0.0 ? positive : negative) += 1;
    };
    for (std::uint32_t seed = 1; seed <= 200; ++seed) {
        check(test::randomGrasp(seed), "seed " + std::to_string(seed));
    }
    for (const auto& [name, g] : test::exampleGrasps()) {
        check(g, name);
    }
    // Both signs were seen, so the check could fail either way.
    EXPECT_GT(positive, 20);
    EXPECT_GT(negative, 20);
}

// The analytic gradient c (b . v)^2 of the unit-free lambda_1 against central differences of
// analyze() on random grasps, for every curvature and stiffness the sensitivities cover.
// Tolerance 1e-6 of the derivative plus 1e-9 of lambda_max / |p|: with h = 1e-5 |p| the
// truncation error is about h^2 relative (1e-10) and the rounding error of analyze()'s ~13 digits
// over 2h about 1e-13 lambda_max / h (measured: at most 8e-8 relative over 691 parameters; a
// gradient off by 1e-4 fails). A grasp whose
// two smallest unit-free eigenvalues lie within 1e-3 of each other has no derivative there (the
// minimum of two crossing eigenvalues) and is not compared; at least 40 of 60 are.
TEST(ObjectiveGradient, AnalyticMatchesCentralDifferencesOnRandomGrasps)
{
    int compared = 0;
    int analyticParameters = 0;
    for (std::uint32_t seed = 1; seed <= 60; ++seed) {
        const Grasp g = test::randomGrasp(seed);
        const Analysis a = analyze(g);
        if (!a.valid() || a.immobilised > 0) {
            continue;
        }
        const double rho = rhoOf(g);
        const Eigen::Matrix3d u = unitFreeStiffness(a.stiffness, rho);
        const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(u).eigenvalues();
        if (ev(1) - ev(0) <= 1e-3 * ev.cwiseAbs().maxCoeff()) {
            continue;
        }
        std::vector<DesignParameter> params;
        for (const Sensitivity& s : a.sensitivities) {
            Grasp copy = g;
            const double p = resolveParameter(copy, parameterPath(s)).ref.value();
            const double w = std::max(std::abs(p), 1.0);
            params.push_back({parameterPath(s), p - w, p + w});
            if (params.size() == 12) {
                break;
            }
        }
        OptimiseOptions o;
        o.characteristicLength = rho;
        const ObjectiveGradient grad = objectiveGradient(g, params, o);
        ASSERT_TRUE(grad.ok) << grad.error;
        EXPECT_NEAR(grad.value, ev(0), 1e-12 * ev.cwiseAbs().maxCoeff());
        for (std::size_t k = 0; k < params.size(); ++k) {
            EXPECT_TRUE(grad.analytic[k]) << params[k].path;
            analyticParameters += grad.analytic[k] ? 1 : 0;
            Grasp copy = g;
            const ParameterResolution r = resolveParameter(copy, params[k].path);
            const double p = r.ref.value();
            // Five-point central difference: truncation O(h^4) ~ 1e-16 relative at h = 1e-4 p, and the
            // rounding of lambda_1 (a few units in the last place of ||H||, as the analysis keeps 10 to
            // 16 digits) enters divided by h, not by a ten times smaller step.
            const double h = 1e-4 * std::max(std::abs(p), 1.0);
            auto lambdaAt = [&](double value) {
                r.ref.set(value);
                return unitFreeLambdaMin(analyze(copy), rho);
            };
            const double fd =
                (-lambdaAt(p + 2.0 * h) + 8.0 * lambdaAt(p + h) - 8.0 * lambdaAt(p - h) + lambdaAt(p - 2.0 * h)) /
                (12.0 * h);
            const double g = grad.gradient(static_cast<Eigen::Index>(k));
            const double scale = ev.cwiseAbs().maxCoeff() / std::max(std::abs(p), 1.0);
            EXPECT_NEAR(g, fd, 1e-6 * std::abs(g) + 1e-9 * scale) << "seed " << seed << " " << params[k].path;
        }
        ++compared;
    }
    EXPECT_GE(compared, 40);
    EXPECT_GE(analyticParameters, 200);
}

// A geometric parameter has no analytic sensitivity: its derivative is a central difference of
// the steps and analyze(), here with the forces re-balanced at every point. It agrees with a
// difference of ten times the step to 1e-5 of the gradient's scale (the truncation errors of
// the two differ by a factor 100; both are below 1e-8 relative for this smooth function).
TEST(ObjectiveGradient, GeometricParametersTakeCentralDifferences)
{
    const Grasp g = test::paperExample();
    const double rho = rhoOf(g);
    std::vector<DesignParameter> params = fourContacts("position", 0.005, 0.035);
    OptimiseOptions o;
    o.steps.rebalance = true;
    const ObjectiveGradient grad = objectiveGradient(g, params, o);
    ASSERT_TRUE(grad.ok) << grad.error;
    for (std::size_t k = 0; k < params.size(); ++k) {
        EXPECT_FALSE(grad.analytic[k]);
        Eigen::VectorXd values(4);
        for (std::size_t m = 0; m < 4; ++m) {
            Grasp copy = g;
            values(static_cast<Eigen::Index>(m)) = resolveParameter(copy, params[m].path).ref.value();
        }
        const double h = 10.0 * 1e-5 * (params[k].upper - params[k].lower);
        Eigen::VectorXd hi = values;
        Eigen::VectorXd lo = values;
        hi(static_cast<Eigen::Index>(k)) += h;
        lo(static_cast<Eigen::Index>(k)) -= h;
        const double fd = (lambdaAt(g, params, hi, true, rho) - lambdaAt(g, params, lo, true, rho)) / (2.0 * h);
        EXPECT_NEAR(grad.gradient(static_cast<Eigen::Index>(k)), fd, 1e-5 * grad.gradient.cwiseAbs().maxCoeff())
            << params[k].path;
    }
    EXPECT_GT(grad.gradient.cwiseAbs().maxCoeff(), 0.0);
}

// "squeezed too hard": with its four normal forces between 0.5 N and 4 N, re-balanced at every
// step, the optimiser finds a stable design, in equilibrium, within the bounds, and what it
// reports of it is what analyze() says of the grasp it would apply.
TEST(Optimiser, MakesTheUnstableSqueezeStable)
{
    const Grasp g = example("unstable-squeeze.grasp.json");
    ASSERT_EQ(analyze(g).verdict, Verdict::Unstable);
    const std::vector<DesignParameter> params = fourContacts("normal_force", 0.5, 4.0);
    for (const OptimiserMethod method : {OptimiserMethod::Gradient, OptimiserMethod::Slsqp,
                                         OptimiserMethod::DerivativeFree, OptimiserMethod::Multistart}) {
        OptimiseOptions o;
        o.method = method;
        o.steps.rebalance = true;
        const OptimiseResult r = optimiseDesign(g, params, o);
        ASSERT_TRUE(r.ok) << r.error;
        SCOPED_TRACE(optimiserMethodName(method));
        EXPECT_TRUE(r.feasible) << r.message;
        ASSERT_TRUE(r.grasp.has_value());
        const Analysis end = analyze(*r.grasp);
        EXPECT_EQ(end.verdict, Verdict::Stable) << r.message;
        EXPECT_LT(end.wrench.norm(), 1e-9);
        EXPECT_GT(r.best.objective, 0.0);
        EXPECT_EQ(r.best.objective, unitFreeLambdaMin(end, r.characteristicLength));
        EXPECT_LT(r.start.objective, 0.0);
        // The forces as the balance left them: within the bounds, which the balance keeps.
        for (std::size_t k = 0; k < params.size(); ++k) {
            EXPECT_GE(r.best.values(static_cast<Eigen::Index>(k)), 0.5);
            EXPECT_LE(r.best.values(static_cast<Eigen::Index>(k)), 4.0);
            EXPECT_GE(r.best.setValues(static_cast<Eigen::Index>(k)), 0.5);
            EXPECT_LE(r.best.setValues(static_cast<Eigen::Index>(k)), 4.0);
        }
    }
}

// `optimise unstable-squeeze --rebalance --param fingers[0].joints[0].contacts[0].normal_force 3 3.5`
// reported a feasible design and wrote 3.628 N: the re-balance moved the very force being
// optimised out of its bounds. The balance keeps it within them.
TEST(Optimiser, ARebalancedForceStaysWithinItsBounds)
{
    const Grasp g = example("unstable-squeeze.grasp.json");
    const std::string path = "fingers[0].joints[0].contacts[0].normal_force";
    OptimiseOptions o;
    o.steps.rebalance = true;
    const OptimiseResult r = optimiseDesign(g, {{path, 3.0, 3.5}}, o);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_TRUE(r.feasible) << r.message;
    ASSERT_TRUE(r.grasp.has_value());
    Grasp written = *r.grasp;
    const double force = resolveParameter(written, path).ref.value();
    EXPECT_GE(force, 3.0);
    EXPECT_LE(force, 3.5);
    EXPECT_TRUE(analyze(written).inEquilibrium);
    // Re-closing sets every force anew: refused, naming the force.
    OptimiseOptions reclose;
    reclose.steps.reclose = true;
    const OptimiseResult refused = optimiseDesign(example("paper-example.grasp.json"), {{path, 1.0, 3.0}}, reclose);
    EXPECT_FALSE(refused.ok);
    EXPECT_EQ(refused.error.rfind(path + ": re-closing the hand balances and scales every normal force anew", 0), 0u)
        << refused.error;
}

// The property: over random bounds on random sets of forces, no evaluated and no written value
// lies outside its bounds.
TEST(Optimiser, NoValueEverLeavesItsBounds)
{
    std::mt19937 rng(20261222);
    auto uni = [&rng](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    const std::vector<Grasp> grasps{example("unstable-squeeze.grasp.json"), example("paper-example.grasp.json")};
    const std::vector<DesignParameter> forces = fourContacts("normal_force", 0.0, 0.0);
    int checked = 0;
    int written = 0;
    for (int trial = 0; trial < 40; ++trial) {
        const Grasp& g = grasps[static_cast<std::size_t>(trial) % grasps.size()];
        std::vector<DesignParameter> params;
        for (const DesignParameter& f : forces) {
            if (params.empty() || uni(0.0, 1.0) < 0.4) {
                const double lower = uni(0.1, 4.0);
                params.push_back({f.path, lower, lower + uni(0.01, 3.0)});
            }
        }
        if (uni(0.0, 1.0) < 0.5) {
            params.push_back({"fingers[0].joints[1].contacts[0].kappa_f", 50.0, 400.0});
        }
        OptimiseOptions o;
        o.steps.rebalance = true;
        o.method = trial % 2 == 0 ? OptimiserMethod::Gradient : OptimiserMethod::DerivativeFree;
        o.maxEvaluations = 25;
        const OptimiseResult r = optimiseDesign(g, params, o);
        ASSERT_TRUE(r.ok) << r.error;
        for (const OptimiseEvaluation& e : r.evaluations) {
            for (std::size_t k = 0; k < params.size(); ++k) {
                const double v = e.values(static_cast<Eigen::Index>(k));
                ASSERT_GE(v, params[k].lower) << "trial " << trial << ", " << params[k].path;
                ASSERT_LE(v, params[k].upper) << "trial " << trial << ", " << params[k].path;
                ++checked;
            }
        }
        if (r.grasp) {
            Grasp out = *r.grasp;
            for (const DesignParameter& p : params) {
                const double v = resolveParameter(out, p.path).ref.value();
                ASSERT_GE(v, p.lower) << "trial " << trial << ", " << p.path;
                ASSERT_LE(v, p.upper) << "trial " << trial << ", " << p.path;
            }
            ++written;
        }
    }
    EXPECT_GE(checked, 500);
    EXPECT_GE(written, 10);
}

// The paper's grasp over its four kappa_f, 50 to 400 1/m: the optimiser reaches the largest
// unit-free lambda_min that a brute-force grid (8 values per axis, both ends included: 4096
// analyses) finds, to 1e-3 relative, and no grid point beats it by more.
TEST(Optimiser, ReachesTheBruteForceOptimumOfThePaperExample)
{
    const Grasp g = test::paperExample();
    const std::vector<DesignParameter> params = fourContacts("kappa_f", 50.0, 400.0);
    const double rho = rhoOf(g);
    double gridBest = -std::numeric_limits<double>::infinity();
    const int n = 8;
    Eigen::VectorXd v(4);
    for (int i = 0; i < n * n * n * n; ++i) {
        int rest = i;
        for (int k = 0; k < 4; ++k) {
            v(k) = 50.0 + 350.0 * (rest % n) / (n - 1);
            rest /= n;
        }
        gridBest = std::max(gridBest, lambdaAt(g, params, v, false, rho));
    }
    ASSERT_TRUE(std::isfinite(gridBest));
    for (const OptimiserMethod method :
         {OptimiserMethod::Gradient, OptimiserMethod::Slsqp, OptimiserMethod::Multistart}) {
        OptimiseOptions o;
        o.method = method;
        const OptimiseResult r = optimiseDesign(g, params, o);
        ASSERT_TRUE(r.ok) << r.error;
        SCOPED_TRACE(optimiserMethodName(method));
        EXPECT_TRUE(r.feasible) << r.message;
        EXPECT_NEAR(r.best.objective, gridBest, 1e-3 * std::abs(gridBest));
        EXPECT_GE(r.best.objective, gridBest * (1.0 - 1e-3));
        EXPECT_GT(r.best.objective, r.start.objective);
        EXPECT_NEAR(r.best.objective, lambdaAt(g, params, r.best.values, false, rho), 1e-12 * std::abs(gridBest));
    }
}

// Minimum normal force 5 N with every force at most 4 N: no design meets it. The report says so
// and names the constraint with its numbers; every evaluation is infeasible; no grasp to apply.
// A load margin of a grasp that is unstable wherever the bounds allow is reported the same way.
TEST(Optimiser, ReportsConstraintsThatCannotBeMet)
{
    const Grasp g = example("unstable-squeeze.grasp.json");
    OptimiseOptions o;
    o.steps.rebalance = true;
    o.minimumNormalForce = 5.0;
    const OptimiseResult r = optimiseDesign(g, fourContacts("normal_force", 0.5, 4.0), o);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_FALSE(r.feasible);
    EXPECT_FALSE(r.grasp.has_value());
    EXPECT_NE(r.message.find("nothing to apply"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("below the minimum 5 N"), std::string::npos) << r.message;
    for (const OptimiseEvaluation& e : r.evaluations) {
        EXPECT_FALSE(e.feasible);
    }
    const nlohmann::ordered_json report = optimiseReport(r);
    EXPECT_EQ(report["feasible"], false);
    EXPECT_EQ(report["applied"], false);
    EXPECT_EQ(report["end"]["violation"], r.best.violation);

    // Forces changed without re-balancing leave the equilibrium at almost every evaluation: the
    // report says what would help.
    OptimiseOptions unbalanced;
    unbalanced.method = OptimiserMethod::DerivativeFree;
    std::vector<DesignParameter> forces = fourContacts("normal_force", 0.5, 4.0);
    forces.pop_back();
    const OptimiseResult u = optimiseDesign(g, forces, unbalanced);
    ASSERT_TRUE(u.ok) << u.error;
    EXPECT_NE(u.message.find("were not in equilibrium: re-balance the forces at every step"), std::string::npos)
        << u.message;

    OptimiseOptions margin;
    margin.objective = DesignObjective::LoadMargin;
    margin.method = OptimiserMethod::DerivativeFree;
    const OptimiseResult m = optimiseDesign(g, fourContacts("kappa_f", 150.0, 250.0), margin);
    ASSERT_TRUE(m.ok) << m.error;
    EXPECT_FALSE(m.feasible);
    EXPECT_FALSE(m.grasp.has_value());
    EXPECT_NE(m.best.violation.find("no load margin"), std::string::npos) << m.best.violation;
}

// Each evaluation is the design at its values: the steps, then analyze(), bit for bit; the run
// is the same twice; the progress callback sees every evaluation in order; the JSON report
// lists them all.
TEST(Optimiser, EveryEvaluationIsTheDesignAtItsValues)
{
    const Grasp g = test::paperExample();
    const std::vector<DesignParameter> params = fourContacts("position", 0.005, 0.035);
    OptimiseOptions o;
    o.steps.rebalance = true;
    std::vector<int> seen;
    const OptimiseResult a =
        optimiseDesign(g, params, o, [&](const OptimiseEvaluation& e) { seen.push_back(e.index); });
    const OptimiseResult b = optimiseDesign(g, params, o);
    ASSERT_TRUE(a.ok && b.ok) << a.error;
    ASSERT_EQ(a.evaluations.size(), b.evaluations.size());
    ASSERT_EQ(seen.size(), a.evaluations.size());
    for (std::size_t k = 0; k < a.evaluations.size(); ++k) {
        EXPECT_EQ(seen[k], static_cast<int>(k));
        EXPECT_EQ(a.evaluations[k].values, b.evaluations[k].values);
        EXPECT_EQ(a.evaluations[k].objective, b.evaluations[k].objective);
    }
    for (std::size_t k = 0; k < a.evaluations.size(); k += 3) {
        EXPECT_EQ(a.evaluations[k].objective,
                  lambdaAt(g, params, a.evaluations[k].values, true, a.characteristicLength));
    }
    EXPECT_TRUE(a.feasible) << a.message;
    EXPECT_GT(a.best.objective, a.start.objective);
    EXPECT_EQ(optimiseReport(a)["evaluations"].size(), a.evaluations.size());
    // Contacts slid along their links leave the outline: the result says its layout is not one
    // that exists; under the clean-layout constraint the best design's layout has no error.
    EXPECT_GT(a.layoutErrors, 0);
    EXPECT_NE(a.message.find("Its layout has"), std::string::npos) << a.message;
    o.cleanLayout = true;
    const OptimiseResult clean = optimiseDesign(g, params, o);
    ASSERT_TRUE(clean.ok) << clean.error;
    ASSERT_TRUE(clean.feasible) << clean.message;
    EXPECT_EQ(summarizeLayout(checkLayout(*clean.grasp)).errors, 0);
    EXPECT_EQ(clean.layoutErrors, 0);
    EXPECT_LE(clean.best.objective, a.best.objective);
}

// Cancelled from the progress callback after three evaluations: the run stops there, says so,
// and has nothing to apply.
TEST(Optimiser, CancelStopsWithNothingApplied)
{
    std::atomic<bool> cancel{false};
    OptimiseOptions o;
    o.cancel = &cancel;
    o.method = OptimiserMethod::DerivativeFree;
    int count = 0;
    const OptimiseResult r =
        optimiseDesign(test::paperExample(), fourContacts("kappa_f", 50.0, 400.0), o, [&](const OptimiseEvaluation&) {
            if (++count == 3) {
                cancel = true;
            }
        });
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(r.cancelled);
    EXPECT_EQ(r.evaluations.size(), 3u);
    EXPECT_FALSE(r.grasp.has_value());
    EXPECT_NE(r.message.find("cancelled"), std::string::npos);
}

// Bad input is refused before any evaluation, naming the parameter or the option and the value.
TEST(Optimiser, RefusesBadInputNamingIt)
{
    const Grasp g = test::paperExample();
    const std::string kf = "fingers[0].joints[0].contacts[0].kappa_f";
    Grasp bare = g;
    bare.objectShape = ObjectShape{}; // no outline
    const auto error = [&](const std::vector<DesignParameter>& p, const OptimiseOptions& o = {}) {
        const OptimiseResult r =
            optimiseDesign(p.size() == 1 && (p[0].path == "object.outline.radius" || o.steps.reclose) ? bare : g, p, o);
        EXPECT_FALSE(r.ok);
        EXPECT_TRUE(r.evaluations.empty());
        return r.error;
    };
    EXPECT_EQ(error({}).rfind("param: no parameter", 0), 0u);
    EXPECT_EQ(error({{kf, 400.0, 50.0}}), kf + ": expected a lower bound below the upper bound, got 400 and 50");
    EXPECT_EQ(error({{kf, NAN, 50.0}}).rfind(kf + ": expected finite bounds", 0), 0u);
    EXPECT_EQ(error({{kf, -1e308, 1e308}}).rfind(kf + ": expected finite bounds whose span is finite", 0), 0u);
    EXPECT_EQ(error({{kf, 50.0, 400.0}, {kf, 1.0, 2.0}}), kf + ": given twice");
    EXPECT_EQ(error({{"fingers[5].base.x", 0.0, 1.0}}).rfind("fingers[5]", 0), 0u);
    EXPECT_EQ(error({{"object.outline.radius", 0.01, 0.02}}), "object.outline.radius: the object has no outline");
    OptimiseOptions o;
    o.minimumNormalForce = -1.0;
    EXPECT_EQ(error({{kf, 50.0, 400.0}}, o),
              "minimum normal force: expected at least 1e-9 N (a force that presses), got -1");
    o.minimumNormalForce = 1e-310; // subnormal: (f_min - f) / f_min would overflow
    EXPECT_EQ(error({{kf, 50.0, 400.0}}, o).rfind("minimum normal force: expected at least 1e-9 N", 0), 0u);
    o = {};
    o.characteristicLength = 1e-300; // H / rho^2 would overflow
    EXPECT_EQ(error({{kf, 50.0, 400.0}}, o).rfind("characteristic length: expected a length from 1e-9 to 1000 m", 0),
              0u);
    EXPECT_EQ(error({{"object.outline.semi_axis_x", 0.01, 0.02}}),
              "object.outline.semi_axis_x: the outline has no such value (its values: radius, length, placement.x, "
              "placement.y, placement.theta)");
    o = {};
    o.maxEvaluations = 0;
    EXPECT_EQ(error({{kf, 50.0, 400.0}}, o).rfind("evaluations: expected 1 to", 0), 0u);
    o = {};
    o.steps.reclose = true;
    EXPECT_EQ(error({{kf, 50.0, 400.0}}, o), "reclose: the object has no outline to close the hand on");
    std::vector<DesignParameter> many;
    for (int k = 0; k <= maxDesignParameters; ++k) {
        many.push_back({kf, 0.0, 1.0});
    }
    EXPECT_EQ(error(many).rfind("param: at most 64 parameters, got 65", 0), 0u);
}

// The parameters the Optimise dock offers all exist: every path of designParameterPaths resolves
// in every example project (and names a value the grasp holds, set and read back).
TEST(DesignParameterPaths, EveryPathResolvesInEveryExample)
{
    for (auto& [name, g] : test::exampleGrasps()) {
        const std::vector<std::string> paths = designParameterPaths(g);
        EXPECT_GT(paths.size(), 6u) << name;
        EXPECT_EQ(checkDesignParameters(g, paths, {}), "") << name;
        for (const std::string& path : paths) {
            Grasp copy = g;
            const ParameterResolution r = resolveParameter(copy, path);
            ASSERT_TRUE(r.ok()) << name << ": " << path << ": " << r.error;
            r.ref.set(r.ref.value() + 0.25);
            EXPECT_EQ(resolveParameter(copy, path).ref.value(), r.ref.value()) << name << ": " << path;
        }
    }
}

// A range wider than the value's digits: the design given is evaluated with its own values, bit for
// bit (lower + u (upper - lower) would round 10 to 16 over +-1e17); a huge range says nothing odd.
// The multistart keeps to the evaluations allowed, however many starts it is given.
TEST(Optimiser, KeepsTheStartExactAndTheEvaluationBudget)
{
    const Grasp g = test::paperExample();
    OptimiseOptions o;
    o.method = OptimiserMethod::DerivativeFree;
    o.maxEvaluations = 5;
    const OptimiseResult wide = optimiseDesign(g, {{"fingers[0].joints[0].stiffness", -1e17, 1e17}}, o);
    ASSERT_TRUE(wide.ok) << wide.error;
    EXPECT_EQ(wide.start.values(0), 10.0);
    AnalysisOptions quiet;
    quiet.sensitivities = false;
    EXPECT_EQ(wide.start.objective, unitFreeLambdaMin(analyze(g, quiet), wide.characteristicLength));
    OptimiseOptions many;
    many.method = OptimiserMethod::Multistart;
    many.starts = 100;
    many.maxEvaluations = 50;
    const OptimiseResult m = optimiseDesign(g, fourContacts("kappa_f", 50.0, 400.0), many);
    ASSERT_TRUE(m.ok) << m.error;
    EXPECT_LE(m.evaluations.size(), 50u);
}

// A gain below the rounding of the analysis is not a better design: on the marginal
// three-finger disc (lambda_1 = 0 to rounding) the design given stays the best.
TEST(Optimiser, RoundingIsNoGain)
{
    const Grasp g = example("three-finger-disc.grasp.json");
    OptimiseOptions o;
    o.method = OptimiserMethod::Slsqp;
    o.steps.rebalance = true;
    const OptimiseResult r = optimiseDesign(g,
                                            {{"fingers[0].joints[0].contacts[0].kappa_f", 0.0, 400.0},
                                             {"fingers[0].joints[1].contacts[0].kappa_f", 0.0, 400.0}},
                                            o);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_TRUE(r.feasible) << r.message;
    EXPECT_EQ(r.best.index, r.start.index) << r.message;
    EXPECT_NE(r.message.find("no better design found"), std::string::npos) << r.message;
}
