#include "design/ParameterSweep.h"

#include "design/DesignLoop.h"

#include "mechanics/EigenvalueSign.h"
#include "mechanics/ParameterPath.h"
#include "model/Validation.h"
#include "quality/GraspQuality.h"
#include "quality/LoadMargin.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>

namespace prehensile {

SweepResult sweepParameter(const Grasp& grasp, const std::string& path, double from, double to, int steps,
                           const SweepOptions& options)
{
    SweepResult result;
    result.path = path;
    Grasp work = grasp;
    const ParameterResolution resolved = resolveParameter(work, path);
    if (!resolved.ok()) {
        result.error = resolved.error;
        return result;
    }
    if (!std::isfinite(from) || !std::isfinite(to)) {
        result.error = "sweep range: expected finite numbers, got " + formatNumber(from) + " to " + formatNumber(to);
        return result;
    }
    if (steps < 2 || steps > maxSweepSteps) {
        result.error =
            "steps: expected 2 to " + std::to_string(maxSweepSteps) + " points, got " + std::to_string(steps);
        return result;
    }
    if (resolved.outline && work.objectShape.kind == OutlineKind::None) {
        result.error = path + ": the object has no outline";
        return result;
    }
    result.unit = resolved.unit;
    result.currentValue = resolved.ref.value();
    result.ok = true;
    result.points.reserve(static_cast<std::size_t>(steps));
    // One design a step, on this thread, in order: the workspace sets the value (a swept value is
    // set by hand: it stops following the outline) and, with followOutline or for a value of the
    // outline (which reaches the analysis only through the contacts that follow it), applies the
    // outline's curvatures; a step at which the outline is not valid has no analysis.
    DesignLoopOptions loop;
    loop.designs = static_cast<std::size_t>(steps);
    loop.threads = 1;
    loop.cancel = options.cancel;
    DesignSteps designSteps;
    designSteps.followOutline = options.followOutline;
    const auto step = [&](std::size_t k, DesignWorkspace& w) {
        SweepPoint p;
        // Exact ends: from at k = 0 and to at k = steps - 1.
        const double t = static_cast<double>(k) / (steps - 1);
        p.value = k == static_cast<std::size_t>(steps - 1) ? to : from + (to - from) * t;
        std::optional<Grasp> moved;
        const Grasp* g = w.apply(std::span<const double>(&p.value, 1), designSteps, moved);
        if (g == nullptr) {
            result.points.push_back(p); // no outline of that size (a radius <= 0): no analysis
            return;
        }
        const Analysis a = analyze(*g, options.analysis);
        p.verdict = a.verdict;
        p.valid = a.valid();
        if (p.valid) {
            p.eigenvalues = a.eigenvalues;
            p.wrench = a.wrench;
        }
        if (options.measures) {
            const GraspQuality q = graspQuality(*g);
            p.forceClosed = q.forceClosure;
            p.epsilonL1 = q.epsilonL1;
            const LoadMargin m = loadMargin(*g, a, 360);
            if (m.ok) {
                p.marginWeakest = m.weakest.margin;
                p.marginCounterClockwise = m.counterClockwise.margin;
                p.marginClockwise = m.clockwise.margin;
            }
        }
        result.points.push_back(p);
    };
    result.cancelled = forEachDesign(grasp, {path}, loop, [&step] { return step; });
    result.zeroCrossings = eigenvalueZeroCrossings(result.points, options.analysis.tolerances.relativeEigenvalue);
    return result;
}

std::vector<ZeroCrossing> eigenvalueZeroCrossings(const std::vector<SweepPoint>& points, double relativeZero)
{
    // The sign of lambda_1 by the rule the map's contour follows too.
    auto sign = [relativeZero](const SweepPoint& p) { return eigenvalueSign(p.eigenvalues, 0, relativeZero); };
    std::vector<ZeroCrossing> crossings;
    const SweepPoint* lastSigned = nullptr;
    for (const SweepPoint& p : points) {
        if (!p.valid) {
            lastSigned = nullptr; // no crossing is claimed across a step without analysis
            continue;
        }
        const int s = sign(p);
        if (s == 0) {
            continue;
        }
        if (lastSigned != nullptr && sign(*lastSigned) != s) {
            const double l0 = lastSigned->eigenvalues(0);
            const double l1 = p.eigenvalues(0);
            ZeroCrossing z;
            // lambda_1 linear between the steps: zero at v0 + (v1 - v0) l0 / (l0 - l1)
            z.value = lastSigned->value + (p.value - lastSigned->value) * (l0 / (l0 - l1));
            z.stabilityLost = s < 0;
            crossings.push_back(z);
        }
        lastSigned = &p;
    }
    return crossings;
}

} // namespace prehensile
