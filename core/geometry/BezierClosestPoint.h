#pragma once

#include "model/ObjectShape.h"

#include <Eigen/Core>
#include <vector>

namespace prehensile {

/// The exact nearest point of a cubic Bezier segment (model/ObjectShape.h, PathSegment) to a
/// query point. The curve is cut once into parts over which its control polygon turns by at most
/// pi / 8, each bounded by a disc; a query skips the parts whose disc is farther than the best
/// point found, and on each other part brackets the roots of (B(t) - p) . B'(t) = 0 in four
/// steps and solves each by Newton's method kept inside its bracket (bisection when a step
/// leaves it). The ends are candidates too.
class BezierClosestPoint {
public:
    BezierClosestPoint() = default;
    explicit BezierClosestPoint(const PathSegment& curve);

    /// The parameter t in [0, 1] of the point nearest p and its squared distance.
    struct Nearest {
        double t = 0.0;
        double distance2 = 0.0;
    };
    Nearest nearest(const Eigen::Vector2d& p) const;

private:
    struct Part {
        double t0 = 0.0;
        double t1 = 1.0;
        Eigen::Vector2d centre = Eigen::Vector2d::Zero(); ///< the curve's point at the middle of [t0, t1]
        double radius = 0.0;                              ///< the part lies within this of centre
    };
    void split(double t0, double t1, int depth);
    void searchPart(const Part& part, const Eigen::Vector2d& p, Nearest& best) const;

    PathSegment curve_;
    std::vector<Part> parts_;
};

} // namespace prehensile
