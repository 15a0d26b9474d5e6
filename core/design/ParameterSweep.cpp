#include "design/ParameterSweep.h"

#include "geometry/ContactGeometry.h"
#include "geometry/OutlineContacts.h"
#include "mechanics/EigenvalueSign.h"
#include "mechanics/ParameterPath.h"
#include "model/Validation.h"
#include "quality/GraspQuality.h"
#include "quality/LoadMargin.h"

#include <algorithm>
#include <cmath>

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
    resolved.ref.stopFollowing(); // a swept value is set by hand
    result.ok = true;
    result.points.reserve(static_cast<std::size_t>(steps));
    for (int k = 0; k < steps; ++k) {
        if (options.cancel != nullptr && options.cancel->load(std::memory_order_relaxed)) {
            result.cancelled = true;
            break;
        }
        SweepPoint p;
        // Exact ends: from at k = 0 and to at k = steps - 1.
        const double t = static_cast<double>(k) / (steps - 1);
        p.value = k == steps - 1 ? to : from + (to - from) * t;
        resolved.ref.set(p.value);
        if (resolved.outline && !validateObjectShape(work.objectShape).empty()) {
            result.points.push_back(p); // no outline of that size (a radius <= 0): no analysis
            continue;
        }
        // An outline value reaches the analysis only through the contacts that follow it.
        if (options.followOutline || resolved.outline) {
            deriveContactGeometry(work);
        }
        const Analysis a = analyze(work, options.analysis);
        p.verdict = a.verdict;
        p.valid = a.valid();
        if (p.valid) {
            p.eigenvalues = a.eigenvalues;
            p.wrench = a.wrench;
        }
        if (options.measures) {
            const GraspQuality q = graspQuality(work);
            p.forceClosed = q.forceClosure;
            p.epsilonL1 = q.epsilonL1;
            const LoadMargin m = loadMargin(work, a, 360);
            if (m.ok) {
                p.marginWeakest = m.weakest.margin;
                p.marginCounterClockwise = m.counterClockwise.margin;
                p.marginClockwise = m.clockwise.margin;
            }
        }
        result.points.push_back(p);
    }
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
