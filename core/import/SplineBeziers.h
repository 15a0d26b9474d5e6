#pragma once
// A DXF SPLINE (a B-spline or NURBS curve: degree, knots, control points, weights) as the
// segments of a path outline: lines and cubic Beziers.

#include "model/ObjectShape.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace prehensile {

struct SplineCurve {
    int degree = 3;
    /// Non-decreasing, as many as points + degree + 1; the curve runs over
    /// [knots[degree], knots[knots.size() - 1 - degree]] (clamped or not).
    std::vector<double> knots;
    std::vector<Eigen::Vector2d> points;
    /// One per point, positive; all 1 for a non-rational spline.
    std::vector<double> weights;
};

/// The spline as path segments, or the reason it is none (`error`, naming the field and value).
/// Exact where it can be: a non-rational spline of degree 1 becomes lines, of degree 2 or 3 cubic
/// Beziers, by inserting every knot inside the curve's range until it splits into Bezier pieces
/// (degree 2 raised to 3, which is exact). A rational spline or one of degree above 3 becomes
/// cubic Beziers that match the curve's point and tangent at their ends (Hermite), halved until
/// each strays from the curve by at most `tolerance` (its unit, measured at the same parameter at
/// 17 points of each Bezier and asked of half the tolerance).
struct SplineSegments {
    std::vector<PathSegment> segments;
    std::string error;
    /// Whether the segments are the curve itself (no approximation).
    bool exact = true;
};
SplineSegments splineSegments(const SplineCurve& spline, double tolerance);

} // namespace prehensile
