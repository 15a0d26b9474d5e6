#include "import/SplineBeziers.h"

#include "model/Grasp.h"
#include "model/Validation.h"

#include <algorithm>
#include <cmath>

namespace prehensile {

namespace {

/// Control points in homogeneous form (w x, w y, w).
using Homogeneous = std::vector<Eigen::Vector3d>;

/// Boehm's insertion of the knot u once into knots U and points P of degree p, for u inside
/// [U[p], U[m - p]] and of multiplicity below p.
void insertKnot(std::vector<double>& U, Homogeneous& P, int p, double u)
{
    const long k = static_cast<long>(std::upper_bound(U.begin(), U.end(), u) - U.begin()) - 1;
    const long s = static_cast<long>(std::count(U.begin(), U.end(), u));
    Homogeneous out;
    out.reserve(P.size() + 1);
    for (long i = 0; i <= k - p; ++i) {
        out.push_back(P[static_cast<std::size_t>(i)]);
    }
    for (long i = k - p + 1; i <= k - s; ++i) {
        const double a = (u - U[static_cast<std::size_t>(i)]) /
                         (U[static_cast<std::size_t>(i + p)] - U[static_cast<std::size_t>(i)]);
        out.push_back((1.0 - a) * P[static_cast<std::size_t>(i - 1)] + a * P[static_cast<std::size_t>(i)]);
    }
    for (long i = k - s + 1; i <= static_cast<long>(P.size()); ++i) {
        out.push_back(P[static_cast<std::size_t>(i - 1)]);
    }
    P = std::move(out);
    U.insert(U.begin() + k + 1, u);
}

/// A rational Bezier of any degree (homogeneous points) at t: the point and its derivative in t.
void bezierAt(const Homogeneous& q, double t, Eigen::Vector2d& point, Eigen::Vector2d& tangent)
{
    Homogeneous b = q;
    const std::size_t p = q.size() - 1;
    for (std::size_t r = 1; r < p; ++r) {
        for (std::size_t i = 0; i + r <= p; ++i) {
            b[i] = (1.0 - t) * b[i] + t * b[i + 1];
        }
    }
    // b[0], b[1] are the last two points of de Casteljau's triangle.
    const Eigen::Vector3d h = (1.0 - t) * b[0] + t * b[1];
    const Eigen::Vector3d dh = static_cast<double>(p) * (b[1] - b[0]);
    point = h.head<2>() / h.z();
    tangent = (dh.head<2>() - dh.z() * point) / h.z();
}

PathSegment cubic(const Eigen::Vector2d& a, const Eigen::Vector2d& c1, const Eigen::Vector2d& c2,
                  const Eigen::Vector2d& b)
{
    PathSegment s;
    s.kind = PathSegmentKind::Bezier;
    s.from = a;
    s.control1 = c1;
    s.control2 = c2;
    s.to = b;
    return s;
}

/// The Bezier piece q over [t0, t1] as Hermite cubics within `tolerance`, appended to `out`;
/// false when it would take more segments than a path may have.
bool approximate(const Homogeneous& q, double t0, double t1, double tolerance, int depth, std::vector<PathSegment>& out)
{
    Eigen::Vector2d a, da, b, db;
    bezierAt(q, t0, a, da);
    bezierAt(q, t1, b, db);
    const double h = (t1 - t0) / 3.0;
    const PathSegment c = cubic(a, a + h * da, b - h * db, b);
    double worst = 0.0;
    for (int k = 1; k < 16; ++k) {
        const double t = static_cast<double>(k) / 16.0;
        Eigen::Vector2d exact, unused;
        bezierAt(q, t0 + t * (t1 - t0), exact, unused);
        const double u = 1.0 - t;
        const Eigen::Vector2d mine =
            u * u * u * c.from + 3.0 * u * u * t * c.control1 + 3.0 * u * t * t * c.control2 + t * t * t * c.to;
        worst = std::max(worst, (mine - exact).norm());
    }
    if (!(worst > 0.5 * tolerance) || depth >= 20) {
        if (out.size() >= GraspLimits::maxPathSegments) {
            return false;
        }
        out.push_back(c);
        return true;
    }
    const double mid = 0.5 * (t0 + t1);
    return approximate(q, t0, mid, tolerance, depth + 1, out) && approximate(q, mid, t1, tolerance, depth + 1, out);
}

std::string checked(const SplineCurve& s)
{
    const std::size_t n = s.points.size();
    if (s.degree < 1 || s.degree > 25) {
        return "degree: expected 1 to 25, got " + std::to_string(s.degree);
    }
    if (n < static_cast<std::size_t>(s.degree) + 1 || n > GraspLimits::maxPathSegments) {
        return "control points: expected " + std::to_string(s.degree + 1) + " to " +
               std::to_string(GraspLimits::maxPathSegments) + " for degree " + std::to_string(s.degree) + ", got " +
               std::to_string(n);
    }
    if (s.knots.size() != n + static_cast<std::size_t>(s.degree) + 1) {
        return "knots: expected " + std::to_string(n + static_cast<std::size_t>(s.degree) + 1) +
               " (control points + degree + 1), got " + std::to_string(s.knots.size());
    }
    for (std::size_t k = 0; k + 1 < s.knots.size(); ++k) {
        if (!(s.knots[k] <= s.knots[k + 1])) {
            return "knots: expected non-decreasing values, knot " + std::to_string(k + 1) + " is " +
                   formatNumber(s.knots[k + 1]) + " after " + formatNumber(s.knots[k]);
        }
    }
    const std::size_t p = static_cast<std::size_t>(s.degree);
    if (!(s.knots[p] < s.knots[s.knots.size() - 1 - p])) {
        return "knots: the curve's range is empty (knot " + std::to_string(p) + " equals knot " +
               std::to_string(s.knots.size() - 1 - p) + ")";
    }
    // Inside the range a knot may repeat at most `degree` times (a corner); more breaks the curve.
    for (std::size_t k = p + 1, run = 1; k < s.knots.size() - 1 - p; ++k) {
        run = s.knots[k] == s.knots[k - 1] ? run + 1 : 1;
        if (run > p && s.knots[k] > s.knots[p]) {
            return "knots: knot " + std::to_string(k) + " (" + formatNumber(s.knots[k]) + ") repeats " +
                   std::to_string(run) + " times, more than the degree: the curve breaks apart there";
        }
    }
    for (std::size_t k = 0; k < n; ++k) {
        if (!(s.weights[k] > 0.0) || !std::isfinite(s.weights[k])) {
            return "weights: expected positive numbers, weight " + std::to_string(k) + " is " +
                   formatNumber(s.weights[k]);
        }
    }
    return {};
}

} // namespace

SplineSegments splineSegments(const SplineCurve& spline, double tolerance)
{
    SplineSegments out;
    out.error = checked(spline);
    if (!out.error.empty()) {
        return out;
    }
    const int p = spline.degree;
    const bool rational = std::any_of(spline.weights.begin(), spline.weights.end(), [](double w) { return w != 1.0; });
    std::vector<double> U = spline.knots;
    Homogeneous P;
    for (std::size_t k = 0; k < spline.points.size(); ++k) {
        P.emplace_back(spline.weights[k] * spline.points[k].x(), spline.weights[k] * spline.points[k].y(),
                       spline.weights[k]);
    }
    // Every knot in the range to multiplicity p (the range's ends too): the curve falls apart
    // into Bezier pieces whose points are p + 1 consecutive control points.
    const double a = U[static_cast<std::size_t>(p)];
    const double b = U[U.size() - 1 - static_cast<std::size_t>(p)];
    std::vector<double> values;
    for (double u : spline.knots) {
        if (u >= a && u <= b && (values.empty() || values.back() != u)) {
            values.push_back(u);
        }
    }
    for (double u : values) {
        while (std::count(U.begin(), U.end(), u) < p) {
            insertKnot(U, P, p, u);
        }
    }
    const std::size_t m = U.size() - 1;
    for (std::size_t i = static_cast<std::size_t>(p); i + static_cast<std::size_t>(p) < m; ++i) {
        if (!(U[i] < U[i + 1])) {
            continue;
        }
        const Homogeneous q(P.begin() + static_cast<long>(i) - p, P.begin() + static_cast<long>(i) + 1);
        if (out.segments.size() >= GraspLimits::maxPathSegments) {
            out.error = "more than " + std::to_string(GraspLimits::maxPathSegments) +
                        " Bezier pieces, more than an outline may have";
            out.segments.clear();
            return out;
        }
        const auto at = [&](std::size_t k) { return Eigen::Vector2d(q[k].head<2>() / q[k].z()); };
        if (!rational && p == 1) {
            PathSegment s;
            s.from = at(0);
            s.to = at(1);
            out.segments.push_back(s);
        } else if (!rational && p == 2) {
            // Raised to degree 3 exactly: the controls two thirds of the way to the middle point.
            out.segments.push_back(
                cubic(at(0), at(0) + 2.0 / 3.0 * (at(1) - at(0)), at(2) + 2.0 / 3.0 * (at(1) - at(2)), at(2)));
        } else if (!rational && p == 3) {
            out.segments.push_back(cubic(at(0), at(1), at(2), at(3)));
        } else {
            out.exact = false;
            if (!approximate(q, 0.0, 1.0, tolerance, 0, out.segments)) {
                out.error = "more than " + std::to_string(GraspLimits::maxPathSegments) + " Beziers within " +
                            formatNumber(tolerance) + " of the curve, more than an outline may have";
                out.segments.clear();
                return out;
            }
        }
    }
    // The pieces meet exactly: each starts where the one before ends.
    for (std::size_t k = 1; k < out.segments.size(); ++k) {
        out.segments[k].from = out.segments[k - 1].to;
    }
    return out;
}

} // namespace prehensile
