#include "geometry/ObjectOutline.h"

#include <algorithm>
#include <cmath>

namespace prehensile {

namespace {

/// Root s of F(s) = (r0 z0 / (s + r0))^2 + (z1 / (s + 1))^2 - 1, as in Eberly's robust method;
/// e0 >= e1, z = y / e in the first quadrant. F is convex and decreasing on the bracket
/// [z1 - 1, hypot(r0 z0, z1) - 1] (F >= 0 at its left end), so Newton's iterates from the left
/// end rise monotonically to the root without passing it: some 6 steps instead of bisection's 64.
/// Bisection takes over if rounding ever sends an iterate out of the bracket.
double ellipseRoot(double r0, double z0, double z1, double g)
{
    const double n0 = r0 * z0;
    double s0 = z1 - 1.0;
    double s1 = g < 0.0 ? 0.0 : std::hypot(n0, z1) - 1.0;
    const auto value = [&](double s, double* slope) {
        const double ratio0 = n0 / (s + r0);
        const double ratio1 = z1 / (s + 1.0);
        if (slope != nullptr) {
            *slope = -2.0 * (ratio0 * ratio0 / (s + r0) + ratio1 * ratio1 / (s + 1.0));
        }
        return ratio0 * ratio0 + ratio1 * ratio1 - 1.0;
    };
    double s = s0;
    for (int i = 0; i < 60; ++i) {
        double slope = 0.0;
        const double f = value(s, &slope);
        if (!(f > 0.0)) {
            return s; // at the root, to rounding
        }
        const double next = s - f / slope;
        if (!(next > s) || !(next <= s1)) {
            s0 = s;
            break; // rounding: finish by bisection from here
        }
        s = next;
    }
    for (int i = 0; i < 1100; ++i) {
        s = 0.5 * (s0 + s1);
        if (s == s0 || s == s1) {
            break;
        }
        const double f = value(s, nullptr);
        if (f > 0.0) {
            s0 = s;
        } else if (f < 0.0) {
            s1 = s;
        } else {
            break;
        }
    }
    return s;
}

/// Closest point (x0, x1) to (y0, y1) >= 0 on the ellipse with semi-axes e0 >= e1 > 0.
Eigen::Vector2d firstQuadrantClosest(double e0, double e1, double y0, double y1)
{
    if (y1 > 0.0) {
        if (y0 > 0.0) {
            const double z0 = y0 / e0;
            const double z1 = y1 / e1;
            const double g = z0 * z0 + z1 * z1 - 1.0;
            if (g == 0.0) {
                return {y0, y1};
            }
            const double r0 = (e0 / e1) * (e0 / e1);
            const double s = ellipseRoot(r0, z0, z1, g);
            return {r0 * y0 / (s + r0), y1 / (s + 1.0)};
        }
        return {0.0, e1};
    }
    const double numer0 = e0 * y0;
    const double denom0 = e0 * e0 - e1 * e1;
    if (numer0 < denom0) {
        const double xde0 = numer0 / denom0;
        return {e0 * xde0, e1 * std::sqrt(std::max(0.0, 1.0 - xde0 * xde0))};
    }
    return {e0, 0.0};
}

} // namespace

OutlinePoint closestPointOnEllipse(double a, double b, const Eigen::Vector2d& p)
{
    // Reduce to the first quadrant with the longer semi-axis first.
    const bool swap = b > a;
    const double e0 = swap ? b : a;
    const double e1 = swap ? a : b;
    const double u = swap ? p.y() : p.x();
    const double v = swap ? p.x() : p.y();
    const Eigen::Vector2d q = firstQuadrantClosest(e0, e1, std::abs(u), std::abs(v));
    Eigen::Vector2d x(std::copysign(q.x(), u), std::copysign(q.y(), v));
    if (swap) {
        x = Eigen::Vector2d(x.y(), x.x());
    }
    OutlinePoint out;
    out.point = x;
    // Outward normal: the gradient of x^2/a^2 + y^2/b^2.
    const Eigen::Vector2d gradient(x.x() / (a * a), x.y() / (b * b));
    out.normal = gradient.normalized();
    // kappa = 1 / (a^2 b^2 (x^2/a^4 + y^2/b^4)^(3/2)): a/b^2 at (+-a, 0), b/a^2 at (0, +-b).
    out.curvature = 1.0 / (a * a * b * b * std::pow(gradient.squaredNorm(), 1.5));
    const double inside = (p.x() / a) * (p.x() / a) + (p.y() / b) * (p.y() / b) - 1.0;
    out.signedDistance = std::copysign((p - x).norm(), inside);
    return out;
}

} // namespace prehensile
