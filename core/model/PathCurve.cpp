#include "model/PathCurve.h"

#include "model/PathCrossing.h"
#include "model/Polygon.h"
#include "model/Tolerances.h"
#include "model/Validation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace prehensile {

namespace {

constexpr double twoPi = 2.0 * std::numbers::pi;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
    return a.x() * b.y() - a.y() * b.x();
}

Eigen::Vector2d direction(double angle)
{
    return {std::cos(angle), std::sin(angle)};
}

std::string pointText(const Eigen::Vector2d& p)
{
    return "(" + formatNumber(p.x()) + ", " + formatNumber(p.y()) + ") m";
}

std::string segmentName(std::size_t k)
{
    return "segment " + std::to_string(k);
}

/// The smallest speed |B'(t)| of a Bezier over [0, 1]: B' is a quadratic, sampled and then
/// narrowed by golden sections about the smallest sample.
double smallestSpeed(const PathSegment& s)
{
    constexpr int samples = 64;
    int best = 0;
    double bestSpeed = bezierFirst(s, 0.0).norm();
    for (int k = 1; k <= samples; ++k) {
        const double v = bezierFirst(s, static_cast<double>(k) / samples).norm();
        if (v < bestSpeed) {
            bestSpeed = v;
            best = k;
        }
    }
    double lo = std::max(0.0, (best - 1.0) / samples);
    double hi = std::min(1.0, (best + 1.0) / samples);
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int i = 0; i < 60; ++i) {
        const double a = hi - g * (hi - lo);
        const double b = lo + g * (hi - lo);
        if (bezierFirst(s, a).norm() < bezierFirst(s, b).norm()) {
            hi = b;
        } else {
            lo = a;
        }
    }
    return std::min(bestSpeed, bezierFirst(s, 0.5 * (lo + hi)).norm());
}

std::optional<PathFault> segmentFault(const PathSegment& s, std::size_t k)
{
    const bool finite = s.from.allFinite() && s.to.allFinite() && std::isfinite(s.sweep) && s.control1.allFinite() &&
                        s.control2.allFinite();
    if (!finite) {
        return PathFault{static_cast<int>(k), -1, "expected finite numbers"};
    }
    const double chord = (s.to - s.from).norm();
    switch (s.kind) {
    case PathSegmentKind::Line:
        if (chord <= pathJoinTolerance) {
            return PathFault{static_cast<int>(k), -1, "a line of no length, from and to are both " + pointText(s.from)};
        }
        break;
    case PathSegmentKind::Arc:
        if (chord <= pathJoinTolerance) {
            return PathFault{static_cast<int>(k), -1, "an arc of no length, from and to are both " + pointText(s.from)};
        }
        if (!(s.sweep != 0.0 && std::abs(s.sweep) < twoPi)) {
            return PathFault{static_cast<int>(k), -1,
                             "an arc's sweep must be between -2 pi and 2 pi rad and not 0, got " +
                                 formatNumber(s.sweep) + " rad"};
        }
        break;
    case PathSegmentKind::Bezier: {
        const double hull =
            (s.control1 - s.from).norm() + (s.control2 - s.control1).norm() + (s.to - s.control2).norm();
        if (hull <= pathJoinTolerance) {
            return PathFault{static_cast<int>(k), -1,
                             "a Bezier of no length, its four points are all " + pointText(s.from)};
        }
        // Relative to the control polygon: a speed this small is a cusp in rounding too.
        if (smallestSpeed(s) <= tolerances::cuspSpeed * hull) {
            return PathFault{static_cast<int>(k), -1,
                             "a Bezier with a cusp (its velocity vanishes, so it has no normal or "
                             "curvature there; a control point on its end point does this too)"};
        }
        break;
    }
    }
    return std::nullopt;
}

} // namespace

ArcCircle arcCircle(const PathSegment& arc)
{
    ArcCircle c;
    const Eigen::Vector2d chord = arc.to - arc.from;
    const double length = chord.norm();
    const Eigen::Vector2d left(-chord.y(), chord.x());
    const double half = 0.5 * arc.sweep;
    c.sweep = arc.sweep;
    c.radius = 0.5 * length / std::abs(std::sin(half));
    // The centre sits off the chord's midpoint by (L/2) / tan(sweep/2) to its left: to the right
    // for a clockwise arc or one of more than half a turn.
    c.centre = 0.5 * (arc.from + arc.to) + left * (0.5 / std::tan(half));
    const Eigen::Vector2d r = arc.from - c.centre;
    c.start = std::atan2(r.y(), r.x());
    return c;
}

Eigen::Vector2d bezierPoint(const PathSegment& s, double t)
{
    const double u = 1.0 - t;
    return u * u * u * s.from + 3.0 * u * u * t * s.control1 + 3.0 * u * t * t * s.control2 + t * t * t * s.to;
}

Eigen::Vector2d bezierFirst(const PathSegment& s, double t)
{
    const double u = 1.0 - t;
    return 3.0 *
           (u * u * (s.control1 - s.from) + 2.0 * u * t * (s.control2 - s.control1) + t * t * (s.to - s.control2));
}

Eigen::Vector2d bezierSecond(const PathSegment& s, double t)
{
    return 6.0 * ((1.0 - t) * (s.control2 - 2.0 * s.control1 + s.from) + t * (s.to - 2.0 * s.control2 + s.control1));
}

double signedCurvature(const Eigen::Vector2d& first, const Eigen::Vector2d& second)
{
    const double speed = first.norm();
    return speed > 0.0 ? cross(first, second) / (speed * speed * speed) : 0.0;
}

Eigen::Vector2d startTangent(const PathSegment& s)
{
    switch (s.kind) {
    case PathSegmentKind::Line:
        return s.to - s.from;
    case PathSegmentKind::Arc: {
        const ArcCircle c = arcCircle(s);
        const Eigen::Vector2d r = s.from - c.centre;
        return s.sweep > 0.0 ? Eigen::Vector2d(-r.y(), r.x()) : Eigen::Vector2d(r.y(), -r.x());
    }
    case PathSegmentKind::Bezier:
        return bezierFirst(s, 0.0);
    }
    return Eigen::Vector2d::Zero();
}

Eigen::Vector2d endTangent(const PathSegment& s)
{
    switch (s.kind) {
    case PathSegmentKind::Line:
        return s.to - s.from;
    case PathSegmentKind::Arc: {
        const ArcCircle c = arcCircle(s);
        const Eigen::Vector2d r = s.to - c.centre;
        return s.sweep > 0.0 ? Eigen::Vector2d(-r.y(), r.x()) : Eigen::Vector2d(r.y(), -r.x());
    }
    case PathSegmentKind::Bezier:
        return bezierFirst(s, 1.0);
    }
    return Eigen::Vector2d::Zero();
}

int segmentSteps(const PathSegment& s, double tolerance)
{
    double steps = 1.0;
    if (s.kind == PathSegmentKind::Arc) {
        const ArcCircle c = arcCircle(s);
        if (c.radius > tolerance) {
            // The sagitta of a chord over an angle d is r (1 - cos(d / 2)).
            const double step = 2.0 * std::acos(1.0 - tolerance / c.radius);
            steps = std::ceil(std::abs(s.sweep) / step);
        }
    } else if (s.kind == PathSegmentKind::Bezier) {
        // A chord over a step h in t strays from the curve by at most h^2 max|B''| / 8, and B''
        // is linear in t: its largest length is at an end.
        const double second = std::max(bezierSecond(s, 0.0).norm(), bezierSecond(s, 1.0).norm());
        steps = std::ceil(std::sqrt(second / (8.0 * tolerance)));
    }
    // Clamped as a double: a count that rounds to infinity would be undefined as an int.
    return !(steps >= 1.0) ? 1 : steps >= 4096.0 ? 4096 : static_cast<int>(steps);
}

std::vector<Eigen::Vector2d> segmentPolyline(const PathSegment& s, double tolerance)
{
    const int n = segmentSteps(s, tolerance);
    std::vector<Eigen::Vector2d> out;
    out.reserve(static_cast<std::size_t>(n) + 1);
    out.push_back(s.from);
    if (s.kind == PathSegmentKind::Arc) {
        const ArcCircle c = arcCircle(s);
        for (int k = 1; k < n; ++k) {
            out.push_back(c.centre + c.radius * direction(c.start + c.sweep * k / n));
        }
    } else if (s.kind == PathSegmentKind::Bezier) {
        for (int k = 1; k < n; ++k) {
            out.push_back(bezierPoint(s, static_cast<double>(k) / n));
        }
    }
    out.push_back(s.to);
    return out;
}

double pathTwiceArea(const std::vector<PathSegment>& path)
{
    double twice = 0.0;
    for (const PathSegment& s : path) {
        switch (s.kind) {
        case PathSegmentKind::Line:
            twice += cross(s.from, s.to);
            break;
        case PathSegmentKind::Arc: {
            // The integral of x dy - y dx along c + r u(theta): cross(c, to - from) + r^2 sweep.
            const ArcCircle c = arcCircle(s);
            twice += cross(c.centre, s.to - s.from) + c.radius * c.radius * s.sweep;
            break;
        }
        case PathSegmentKind::Bezier: {
            // cross(B, B') is of degree 5 in t: three Gauss-Legendre points integrate it exactly.
            const double x = std::sqrt(0.6);
            const double nodes[3] = {0.5 * (1.0 - x), 0.5, 0.5 * (1.0 + x)};
            const double weights[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
            for (int k = 0; k < 3; ++k) {
                twice += weights[k] * cross(bezierPoint(s, nodes[k]), bezierFirst(s, nodes[k]));
            }
            break;
        }
        }
    }
    return twice;
}

std::vector<PathSegment> reversedPath(const std::vector<PathSegment>& path)
{
    std::vector<PathSegment> out(path.rbegin(), path.rend());
    for (PathSegment& s : out) {
        std::swap(s.from, s.to);
        std::swap(s.control1, s.control2);
        s.sweep = -s.sweep;
    }
    return out;
}

std::optional<PathFault> pathFault(const std::vector<PathSegment>& path)
{
    const std::size_t n = path.size();
    if (n == 0) {
        return PathFault{0, -1, "a path needs at least one segment, got none"};
    }
    for (std::size_t k = 0; k < n; ++k) {
        if (std::optional<PathFault> fault = segmentFault(path[k], k)) {
            return fault;
        }
    }
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t next = (k + 1) % n;
        if ((path[k].to - path[next].from).norm() > pathJoinTolerance) {
            return PathFault{static_cast<int>(k), static_cast<int>(next),
                             "the path is open: " + segmentName(k) + " ends at " + pointText(path[k].to) + " but " +
                                 segmentName(next) + " starts at " + pointText(path[next].from) +
                                 "; each segment must start where the one before it ends"};
        }
    }
    if (const auto pair = firstPathCrossing(pathCrossingPolylines(path))) {
        const auto [i, j] = *pair;
        const std::string what =
            i == j ? segmentName(i) + " crosses itself" : segmentName(i) + " crosses or touches " + segmentName(j);
        return PathFault{static_cast<int>(i), i == j ? -1 : static_cast<int>(j),
                         "the path crosses itself: " + what + "; a path must run once round the outline"};
    }
    return std::nullopt;
}

} // namespace prehensile
