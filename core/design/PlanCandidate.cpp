#include "design/GraspPlanner.h"

#include "collision/CloseHand.h"
#include "collision/LayoutFinding.h"
#include "geometry/PlaceContact.h"
#include "geometry/PlacedContacts.h"
#include "model/Validation.h"
#include "quality/GraspQuality.h"
#include "quality/LoadMargin.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

// One candidate of the grasp planner, its ranking and the planner's input checks.
namespace prehensile {

namespace {

constexpr double none = std::numeric_limits<double>::quiet_NaN();

} // namespace

bool betterCandidate(const PlanCandidate& a, const PlanCandidate& b)
{
    if (a.feasible != b.feasible) {
        return a.feasible;
    }
    if (a.stable != b.stable) {
        return a.stable;
    }
    const double fa = std::isnan(a.objective) ? -std::numeric_limits<double>::infinity() : a.objective;
    const double fb = std::isnan(b.objective) ? -std::numeric_limits<double>::infinity() : b.objective;
    if (fa != fb) {
        return fa > fb;
    }
    return a.index < b.index;
}

double planCharacteristicLength(const Grasp& grasp, const PlanOptions& options)
{
    if (options.characteristicLength) {
        return *options.characteristicLength;
    }
    Eigen::Vector2d origin;
    double rho = none;
    defaultQualityScale(grasp, {}, origin, rho);
    return std::isfinite(rho) && rho > 0.0 ? rho : none;
}

std::string planInputError(const Grasp& grasp, const PlanOptions& options)
{
    if (grasp.objectShape.kind == OutlineKind::None) {
        return "object: it has no outline to place and close the hand onto";
    }
    if (options.candidates < 1 || options.candidates > maxPlanCandidates) {
        return "candidates: expected 1 to " + std::to_string(maxPlanCandidates) + ", got " +
               std::to_string(options.candidates);
    }
    const std::array<const char*, 3> axes{"x", "y", "theta"};
    const std::array<double, 3> lower{options.lowerOffset.x, options.lowerOffset.y, options.lowerOffset.theta};
    const std::array<double, 3> upper{options.upperOffset.x, options.upperOffset.y, options.upperOffset.theta};
    const std::array<double, 3> widest{1.0, 1.0, 2.0 * std::numbers::pi};
    for (std::size_t k = 0; k < 3; ++k) {
        if (!std::isfinite(lower[k]) || !std::isfinite(upper[k]) || lower[k] > upper[k]) {
            return std::string("bounds of ") + axes[k] +
                   ": expected finite offsets, the lower not above the upper, got " + formatNumber(lower[k]) + " and " +
                   formatNumber(upper[k]);
        }
        if (upper[k] - lower[k] > widest[k]) {
            return std::string("bounds of ") + axes[k] + ": the range searched is at most " + formatNumber(widest[k]) +
                   (k < 2 ? " m" : " rad") + ", got " + formatNumber(upper[k] - lower[k]);
        }
    }
    if (options.squeezeLower.has_value() != options.squeezeUpper.has_value()) {
        return "squeeze: give both bounds or neither";
    }
    if (options.squeezeLower && !(std::isfinite(*options.squeezeLower) && std::isfinite(*options.squeezeUpper) &&
                                  *options.squeezeLower > 0.0 && *options.squeezeLower <= *options.squeezeUpper)) {
        return "squeeze: expected bounds > 0 N, the lower not above the upper, got " +
               formatNumber(*options.squeezeLower) + " and " + formatNumber(*options.squeezeUpper);
    }
    if (options.threads < 0) {
        return "threads: expected 0 (one per hardware thread) or more, got " + std::to_string(options.threads);
    }
    if (options.keep < 0 || options.keep > 1000) {
        return "keep: expected 0 to 1000, got " + std::to_string(options.keep);
    }
    if (options.characteristicLength &&
        !(*options.characteristicLength >= 1e-9 && *options.characteristicLength <= 1e3)) {
        return "characteristic length: expected a length from 1e-9 to 1000 m, got " +
               formatNumber(*options.characteristicLength);
    }
    if (!std::isfinite(planCharacteristicLength(grasp, options))) {
        return "characteristic length: the grasp has none; give one";
    }
    return {};
}

PlanCandidate evaluatePlanCandidate(const Grasp& grasp, const Pose2& pose, double squeeze, DesignObjective objective,
                                    double rho, Grasp* closed)
{
    PlanCandidate c;
    c.pose = pose;
    c.squeeze = squeeze;
    c.objective = none;
    c.lambdaMin = none;
    Grasp placed = grasp;
    placed.objectPose = pose;
    CloseHandOptions co;
    co.squeeze = squeeze;
    CloseHandResult r = closeHand(placed, co);
    if (!r.grasp) {
        c.violation = r.problems.empty() ? std::string("the hand does not close") : r.problems.front();
        return c;
    }
    const Grasp& g = *r.grasp;
    for (const PlacedContact& pc : placedContacts(g)) {
        c.reachGap = std::max(c.reachGap, placeContactOnOutline(g, pc.ref).touch.gap);
    }
    AnalysisOptions ao;
    ao.sensitivities = false;
    const Analysis a = analyze(g, ao);
    c.verdict = a.verdict;
    c.stable = a.stable();
    if (a.valid()) {
        c.lambdaMin = unitFreeLambdaMin(a, rho);
    }
    std::string noValue;
    switch (objective) {
    case DesignObjective::LambdaMin:
        c.objective = c.lambdaMin;
        break;
    case DesignObjective::LoadMargin:
        if (a.stable()) {
            const LoadMargin m = loadMargin(g, a, 360);
            c.objective = m.ok ? m.weakest.margin : none;
            noValue = m.ok ? "" : "no load margin: " + m.error;
        } else {
            noValue = "no load margin: the grasp is not stable";
        }
        break;
    case DesignObjective::EpsilonL1:
        c.objective = graspQuality(g).epsilonL1;
        break;
    }
    if (!r.problems.empty()) {
        c.violation = "closing: " + r.problems.front();
    } else if (!a.valid()) {
        c.violation = "no analysis: " + a.reason;
    } else if (!a.inEquilibrium) {
        c.violation = "not in equilibrium";
    } else if (std::isnan(c.objective)) {
        c.violation = noValue.empty() ? std::string("no value of the objective") : noValue;
    } else {
        const std::vector<LayoutFinding> findings = checkLayout(g);
        const LayoutSummary s = summarizeLayout(findings);
        if (s.errors > 0 || s.incomplete) {
            const auto first = std::find_if(findings.begin(), findings.end(), [](const LayoutFinding& f) {
                return f.severity == FindingSeverity::Error;
            });
            c.violation = "layout: " + (first != findings.end() ? first->message : std::string("not checked"));
        }
    }
    c.feasible = c.violation.empty();
    if (closed != nullptr) {
        *closed = std::move(*r.grasp);
    }
    return c;
}

} // namespace prehensile
