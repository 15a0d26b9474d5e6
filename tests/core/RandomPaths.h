#pragma once
// Random closed paths of lines, arcs and cubic Beziers round the origin, for the path outline's
// tests and benchmarks.

#include "model/ObjectShape.h"
#include "model/PathCurve.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace prehensile::test {

/// A star-shaped closed path through `n` points at increasing angles (radii 20 to 50 mm), each
/// edge a line, an arc (|sweep| up to 0.6 rad) or a Bezier whose controls lie off the chord by up
/// to a quarter of it, counter-clockwise; drawn again until pathFault accepts it.
inline std::vector<PathSegment> randomPath(std::mt19937& rng, int n)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (;;) {
        std::vector<Eigen::Vector2d> points;
        for (int k = 0; k < n; ++k) {
            const double angle = 2.0 * std::numbers::pi * (k + 0.2 + 0.6 * unit(rng)) / n;
            const double radius = 0.02 + 0.03 * unit(rng);
            points.emplace_back(radius * std::cos(angle), radius * std::sin(angle));
        }
        std::vector<PathSegment> path;
        for (int k = 0; k < n; ++k) {
            PathSegment s;
            s.from = points[static_cast<std::size_t>(k)];
            s.to = points[static_cast<std::size_t>((k + 1) % n)];
            const Eigen::Vector2d chord = s.to - s.from;
            const Eigen::Vector2d left(-chord.y(), chord.x());
            const double pick = unit(rng);
            if (pick < 0.25) {
                s.kind = PathSegmentKind::Line;
            } else if (pick < 0.5) {
                s.kind = PathSegmentKind::Arc;
                s.sweep = (unit(rng) < 0.5 ? -1.0 : 1.0) * (0.05 + 0.55 * unit(rng));
            } else {
                s.kind = PathSegmentKind::Bezier;
                s.control1 = s.from + chord * (0.2 + 0.2 * unit(rng)) + left * (0.5 * unit(rng) - 0.25);
                s.control2 = s.from + chord * (0.6 + 0.2 * unit(rng)) + left * (0.5 * unit(rng) - 0.25);
            }
            path.push_back(s);
        }
        if (!pathFault(path)) {
            return path;
        }
    }
}

/// A smooth closed path (no sharp corner: tangent-continuous at every joint) of n Beziers through
/// points at increasing angles (radii 20 to 50 mm), the tangents as in a Catmull-Rom spline.
inline std::vector<PathSegment> smoothRandomPath(std::mt19937& rng, int n)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (;;) {
        std::vector<Eigen::Vector2d> points;
        for (int k = 0; k < n; ++k) {
            const double angle = 2.0 * std::numbers::pi * (k + 0.3 + 0.4 * unit(rng)) / n;
            const double radius = 0.02 + 0.03 * unit(rng);
            points.emplace_back(radius * std::cos(angle), radius * std::sin(angle));
        }
        const auto at = [&](int k) { return points[static_cast<std::size_t>((k % n + n) % n)]; };
        std::vector<PathSegment> path;
        for (int k = 0; k < n; ++k) {
            PathSegment s;
            s.kind = PathSegmentKind::Bezier;
            s.from = at(k);
            s.to = at(k + 1);
            s.control1 = at(k) + (at(k + 1) - at(k - 1)) / 6.0;
            s.control2 = at(k + 1) - (at(k + 2) - at(k)) / 6.0;
            path.push_back(s);
        }
        if (!pathFault(path)) {
            return path;
        }
    }
}

inline ObjectShape pathShape(std::vector<PathSegment> path)
{
    ObjectShape s;
    s.kind = OutlineKind::Path;
    s.path = std::move(path);
    return s;
}

} // namespace prehensile::test
