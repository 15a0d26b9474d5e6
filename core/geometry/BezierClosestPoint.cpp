#include "geometry/BezierClosestPoint.h"

#include "model/PathCurve.h"
#include "model/Tolerances.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace prehensile {

namespace {

/// The control points of the curve's piece over [t0, t1] (blossoming: each control point of the
/// piece is the curve's polar form at t0 and t1 repeated).
std::array<Eigen::Vector2d, 4> pieceControls(const PathSegment& s, double t0, double t1)
{
    const auto blossom = [&s](double a, double b, double c) {
        // de Casteljau with three different parameters
        const Eigen::Vector2d p01 = (1 - a) * s.from + a * s.control1;
        const Eigen::Vector2d p12 = (1 - a) * s.control1 + a * s.control2;
        const Eigen::Vector2d p23 = (1 - a) * s.control2 + a * s.to;
        const Eigen::Vector2d q0 = (1 - b) * p01 + b * p12;
        const Eigen::Vector2d q1 = (1 - b) * p12 + b * p23;
        return Eigen::Vector2d((1 - c) * q0 + c * q1);
    };
    return {blossom(t0, t0, t0), blossom(t0, t0, t1), blossom(t0, t1, t1), blossom(t1, t1, t1)};
}

/// How far the direction turns along the control polygon (an upper bound of the curve's turning).
double polygonTurning(const std::array<Eigen::Vector2d, 4>& c)
{
    double turning = 0.0;
    Eigen::Vector2d previous = Eigen::Vector2d::Zero();
    for (int k = 0; k < 3; ++k) {
        const Eigen::Vector2d leg = c[k + 1] - c[k];
        if (leg.squaredNorm() == 0.0) {
            continue;
        }
        if (previous.squaredNorm() > 0.0) {
            turning += std::abs(std::atan2(previous.x() * leg.y() - previous.y() * leg.x(), previous.dot(leg)));
        }
        previous = leg;
    }
    return turning;
}

} // namespace

BezierClosestPoint::BezierClosestPoint(const PathSegment& curve) : curve_(curve)
{
    split(0.0, 1.0, 0);
}

void BezierClosestPoint::split(double t0, double t1, int depth)
{
    const std::array<Eigen::Vector2d, 4> c = pieceControls(curve_, t0, t1);
    if (depth < 8 && polygonTurning(c) > std::numbers::pi / 8.0) {
        const double mid = 0.5 * (t0 + t1);
        split(t0, mid, depth + 1);
        split(mid, t1, depth + 1);
        return;
    }
    Part part;
    part.t0 = t0;
    part.t1 = t1;
    part.centre = bezierPoint(curve_, 0.5 * (t0 + t1));
    // The piece lies in the convex hull of its control points.
    for (const Eigen::Vector2d& q : c) {
        part.radius = std::max(part.radius, (q - part.centre).norm());
    }
    parts_.push_back(part);
}

void BezierClosestPoint::searchPart(const Part& part, const Eigen::Vector2d& p, Nearest& best) const
{
    const auto consider = [&](double t) {
        const double d2 = (bezierPoint(curve_, t) - p).squaredNorm();
        if (d2 < best.distance2) {
            best = {t, d2};
        }
    };
    // g(t) = (B(t) - p) . B'(t), half the derivative of the squared distance.
    const auto g = [&](double t) { return (bezierPoint(curve_, t) - p).dot(bezierFirst(curve_, t)); };
    constexpr int steps = 4;
    double lo = part.t0;
    double gLo = g(lo);
    consider(lo);
    for (int k = 1; k <= steps; ++k) {
        const double hi = k == steps ? part.t1 : part.t0 + (part.t1 - part.t0) * k / steps;
        const double gHi = g(hi);
        consider(hi);
        if (gLo < 0.0 && gHi > 0.0) {
            // A minimum of the distance inside [lo, hi]: Newton in its bracket.
            double a = lo;
            double b = hi;
            double t = 0.5 * (a + b);
            for (int i = 0; i < 100; ++i) {
                const Eigen::Vector2d r = bezierPoint(curve_, t) - p;
                const Eigen::Vector2d d1 = bezierFirst(curve_, t);
                const double value = r.dot(d1);
                if (value == 0.0) {
                    break;
                }
                (value < 0.0 ? a : b) = t;
                const double slope = d1.squaredNorm() + r.dot(bezierSecond(curve_, t));
                double next = slope > 0.0 ? t - value / slope : 0.5 * (a + b);
                if (!(next > a && next < b)) {
                    next = 0.5 * (a + b);
                }
                const bool done =
                    std::abs(next - t) <= tolerances::bezierParameter || b - a <= tolerances::bezierParameter;
                t = next;
                if (done) {
                    break;
                }
            }
            consider(t);
        }
        lo = hi;
        gLo = gHi;
    }
}

BezierClosestPoint::Nearest BezierClosestPoint::nearest(const Eigen::Vector2d& p) const
{
    Nearest best{0.0, std::numeric_limits<double>::infinity()};
    // The nearest centre first: it bounds the distance, so that most parts are skipped.
    std::size_t first = 0;
    double firstD2 = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < parts_.size(); ++k) {
        const double d2 = (parts_[k].centre - p).squaredNorm();
        if (d2 < firstD2) {
            firstD2 = d2;
            first = k;
        }
    }
    if (parts_.empty()) {
        return {0.0, (curve_.from - p).squaredNorm()};
    }
    searchPart(parts_[first], p, best);
    for (std::size_t k = 0; k < parts_.size(); ++k) {
        if (k == first) {
            continue;
        }
        const double reach = std::sqrt(best.distance2) + parts_[k].radius;
        if ((parts_[k].centre - p).squaredNorm() <= reach * reach) {
            searchPart(parts_[k], p, best);
        }
    }
    return best;
}

} // namespace prehensile
