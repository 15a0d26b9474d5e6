// DXF SPLINE to path segments (import/SplineBeziers.h): against the spline evaluated by de Boor's
// algorithm, exact for non-rational splines of degree 1 to 3, within 1 um otherwise; and SPLINE
// entities read from drawings.
#include "geometry/ObjectOutline.h"
#include "import/DxfOutline.h"
#include "import/SplineBeziers.h"
#include "model/PathCurve.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <random>
#include <sstream>

using namespace prehensile;

namespace {

/// The spline at u in [knots[p], knots[m - p]] by de Boor's algorithm, in homogeneous coordinates.
Eigen::Vector2d deBoor(const SplineCurve& s, double u)
{
    const int p = s.degree;
    const std::vector<double>& U = s.knots;
    const int last = static_cast<int>(U.size()) - 1 - p;
    int k = p;
    while (k + 1 < last && U[static_cast<std::size_t>(k + 1)] <= u) {
        ++k;
    }
    std::vector<Eigen::Vector3d> d;
    for (int j = 0; j <= p; ++j) {
        const std::size_t i = static_cast<std::size_t>(j + k - p);
        d.emplace_back(s.weights[i] * s.points[i].x(), s.weights[i] * s.points[i].y(), s.weights[i]);
    }
    for (int r = 1; r <= p; ++r) {
        for (int j = p; j >= r; --j) {
            const double lo = U[static_cast<std::size_t>(j + k - p)];
            const double hi = U[static_cast<std::size_t>(j + 1 + k - r)];
            const double a = (u - lo) / (hi - lo);
            d[static_cast<std::size_t>(j)] =
                (1.0 - a) * d[static_cast<std::size_t>(j - 1)] + a * d[static_cast<std::size_t>(j)];
        }
    }
    return d[static_cast<std::size_t>(p)].head<2>() / d[static_cast<std::size_t>(p)].z();
}

Eigen::Vector2d segmentAt(const PathSegment& s, double t)
{
    return s.kind == PathSegmentKind::Line ? Eigen::Vector2d((1.0 - t) * s.from + t * s.to) : bezierPoint(s, t);
}

/// A random spline of the degree: n points in a 40 mm square, knots in [0, 1] with repeats,
/// clamped or not; weights 1, or in [0.5, 2] for a rational one.
SplineCurve randomSpline(std::mt19937& rng, int degree, int n, bool rational, bool clamped)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    SplineCurve s;
    s.degree = degree;
    for (int k = 0; k < n; ++k) {
        s.points.emplace_back(0.04 * unit(rng), 0.04 * unit(rng));
        s.weights.push_back(rational ? 0.5 + 1.5 * unit(rng) : 1.0);
    }
    const int count = n + degree + 1;
    for (int k = 0; k < count; ++k) {
        s.knots.push_back(unit(rng));
    }
    std::sort(s.knots.begin(), s.knots.end());
    if (clamped) {
        for (int k = 0; k <= degree; ++k) {
            s.knots[static_cast<std::size_t>(k)] = 0.0;
            s.knots[static_cast<std::size_t>(count - 1 - k)] = 1.0;
        }
    }
    // Some interior knots repeated, at most `degree` times (more would break the curve).
    for (int k = degree + 1; k + degree + 1 < count; ++k) {
        const auto at = [&](int i) { return s.knots[static_cast<std::size_t>(i)]; };
        int run = 1;
        while (k - 1 - run >= 0 && at(k - 1 - run) == at(k - 1)) {
            ++run;
        }
        if (unit(rng) < 0.2 && run < degree) {
            s.knots[static_cast<std::size_t>(k)] = s.knots[static_cast<std::size_t>(k - 1)];
        }
    }
    return s;
}

/// Largest distance, at 101 points of each segment, from the segments to the spline at the same
/// parameter (the segments cover the knot spans in order, each span's parameter mapped linearly).
double largestDeviation(const SplineCurve& s, const std::vector<PathSegment>& segments, bool exact)
{
    const int p = s.degree;
    std::vector<std::pair<double, double>> spans;
    for (std::size_t i = static_cast<std::size_t>(p); i + static_cast<std::size_t>(p) + 1 < s.knots.size(); ++i) {
        if (s.knots[i] < s.knots[i + 1]) {
            spans.emplace_back(s.knots[i], s.knots[i + 1]);
        }
    }
    double worst = 0.0;
    if (exact) {
        EXPECT_EQ(segments.size(), spans.size());
        for (std::size_t k = 0; k < std::min(segments.size(), spans.size()); ++k) {
            for (int j = 0; j <= 100; ++j) {
                const double t = j / 100.0;
                const double u = spans[k].first + t * (spans[k].second - spans[k].first);
                worst = std::max(worst, (segmentAt(segments[k], t) - deBoor(s, u)).norm());
            }
        }
        return worst;
    }
    // Approximated: each Bezier point against the nearest point of the spline (the nearest of
    // 20,001 samples, then golden sections in the parameter between its neighbours).
    std::vector<Eigen::Vector2d> curve;
    const double a = spans.front().first;
    const double b = spans.back().second;
    const auto param = [&](int j) { return a + (b - a) * std::clamp(j, 0, 20000) / 20000.0; };
    for (int j = 0; j <= 20000; ++j) {
        curve.push_back(deBoor(s, param(j)));
    }
    for (const PathSegment& seg : segments) {
        for (int j = 0; j <= 20; ++j) {
            const Eigen::Vector2d q = segmentAt(seg, j / 20.0);
            int near = 0;
            for (int i = 1; i <= 20000; ++i) {
                if ((curve[static_cast<std::size_t>(i)] - q).squaredNorm() <
                    (curve[static_cast<std::size_t>(near)] - q).squaredNorm()) {
                    near = i;
                }
            }
            double lo = param(near - 1);
            double hi = param(near + 1);
            const double g = 0.5 * (std::sqrt(5.0) - 1.0);
            for (int it = 0; it < 80; ++it) {
                const double x = hi - g * (hi - lo);
                const double y = lo + g * (hi - lo);
                if ((deBoor(s, x) - q).norm() < (deBoor(s, y) - q).norm()) {
                    hi = y;
                } else {
                    lo = x;
                }
            }
            worst = std::max(worst, (deBoor(s, 0.5 * (lo + hi)) - q).norm());
        }
    }
    return worst;
}

} // namespace

// Degrees 1 to 3, non-rational, clamped and not: the segments are the spline (to rounding,
// 1e-15 m on a 40 mm drawing: knot insertion and raising the degree are exact).
TEST(SplineImport, NonRationalSplinesAreExactBeziers)
{
    std::mt19937 rng(35);
    for (int trial = 0; trial < 150; ++trial) {
        const int degree = 1 + trial % 3;
        const SplineCurve s = randomSpline(rng, degree, degree + 1 + trial % 9, false, trial % 2 == 0);
        const SplineSegments r = splineSegments(s, 1e-6);
        ASSERT_TRUE(r.error.empty()) << r.error;
        EXPECT_TRUE(r.exact);
        for (const PathSegment& seg : r.segments) {
            EXPECT_EQ(seg.kind, degree == 1 ? PathSegmentKind::Line : PathSegmentKind::Bezier);
        }
        EXPECT_LE(largestDeviation(s, r.segments, true), 1e-15) << "trial " << trial;
    }
}

// Rational splines and degrees 4 and 5: cubic Beziers within the stated 1 um of the curve
// (distance to the nearest point of the spline, found to 1e-12 m).
TEST(SplineImport, RationalAndHighDegreeSplinesWithinOneMicrometre)
{
    std::mt19937 rng(36);
    for (int trial = 0; trial < 12; ++trial) {
        const int degree = trial % 3 == 0 ? 2 : 3 + trial % 3;
        const SplineCurve s =
            randomSpline(rng, degree, degree + 2 + trial % 4, trial % 2 == 0 || degree <= 3, trial % 4 < 2);
        const SplineSegments r = splineSegments(s, 1e-6);
        ASSERT_TRUE(r.error.empty()) << r.error;
        EXPECT_FALSE(r.exact);
        EXPECT_LE(largestDeviation(s, r.segments, false), 1e-6) << "trial " << trial;
    }
}

TEST(SplineImport, MalformedSplinesAreRefusedNamingTheField)
{
    SplineCurve s;
    s.degree = 3;
    s.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    s.weights = {1, 1, 1, 1};
    s.knots = {0, 0, 0, 0, 1, 1, 1};
    EXPECT_EQ(splineSegments(s, 1e-6).error, "knots: expected 8 (control points + degree + 1), got 7");
    s.knots = {0, 0, 0, 0, 1, 1, 0.5, 1};
    EXPECT_EQ(splineSegments(s, 1e-6).error, "knots: expected non-decreasing values, knot 6 is 0.5 after 1");
    s.knots = {0, 0, 0, 0, 1, 1, 1, 1};
    s.weights[2] = 0.0;
    EXPECT_EQ(splineSegments(s, 1e-6).error, "weights: expected positive numbers, weight 2 is 0");
    s.weights[2] = 1.0;
    s.degree = 1;
    s.knots = {0, 0, 0.5, 0.5, 1, 1};
    EXPECT_EQ(splineSegments(s, 1e-6).error,
              "knots: knot 3 (0.5) repeats 2 times, more than the degree: the curve breaks apart there");
    s.degree = 0;
    EXPECT_EQ(splineSegments(s, 1e-6).error, "degree: expected 1 to 25, got 0");
}

namespace {

/// A drawing (in mm) of one SPLINE with the flags, degree, knots, control points and weights.
std::string splineDrawing(int flags, int degree, const std::vector<double>& knots,
                          const std::vector<Eigen::Vector2d>& points, const std::vector<double>& weights)
{
    std::ostringstream d;
    d.precision(17);
    d << "0\nSECTION\n2\nHEADER\n9\n$INSUNITS\n70\n4\n0\nENDSEC\n0\nSECTION\n2\nENTITIES\n0\nSPLINE\n8\n0\n";
    d << "70\n" << flags << "\n71\n" << degree << "\n72\n" << knots.size() << "\n73\n" << points.size() << "\n74\n0\n";
    for (double k : knots) {
        d << "40\n" << k << "\n";
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
        d << "10\n" << points[i].x() << "\n20\n" << points[i].y() << "\n30\n0.0\n";
        if (!weights.empty()) {
            d << "41\n" << weights[i] << "\n";
        }
    }
    d << "0\nENDSEC\n0\nEOF\n";
    return d.str();
}

} // namespace

// A closed rational quadratic (the NURBS circle of radius 20 mm: 9 points, weights 1 and
// sqrt(2)/2): within 1 um of the circle, so its curvature is 50 1/m to 1 %.
TEST(SplineImport, DxfNurbsCircleIsAPathWithinOneMicrometre)
{
    const double r = 20.0;
    const double w = std::sqrt(0.5);
    const std::vector<Eigen::Vector2d> p{{r, 0}, {r, r}, {0, r}, {-r, r}, {-r, 0}, {-r, -r}, {0, -r}, {r, -r}, {r, 0}};
    std::istringstream drawing(
        splineDrawing(1 | 4 | 8, 2, {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4}, p, {1, w, 1, w, 1, w, 1, w, 1}));
    const OutlineImport imported = importDxfOutline(drawing);
    ASSERT_TRUE(imported.shape) << imported.error;
    EXPECT_EQ(imported.shape->kind, OutlineKind::Path);
    EXPECT_NE(imported.elements.front().find("SPLINE ("), std::string::npos);
    EXPECT_NE(imported.elements.front().find("within 1 um"), std::string::npos);
    const ObjectOutline outline(*imported.shape, Pose2{});
    for (int k = 0; k < 360; ++k) {
        const double a = 2.0 * std::numbers::pi * (k + 0.37) / 360.0;
        const OutlinePoint q = outline.closestPoint({0.03 * std::cos(a), 0.03 * std::sin(a)});
        EXPECT_NEAR(q.point.norm(), 0.02, 1e-6);
        EXPECT_NEAR(q.curvature, 50.0, 0.5);
    }
}

// A closed periodic cubic written the way CAD programs do (uniform knots, the first three points
// repeated at the end): exact Beziers, a closed path whose points are de Boor's.
TEST(SplineImport, DxfPeriodicCubicIsAnExactClosedPath)
{
    std::vector<Eigen::Vector2d> p;
    for (int k = 0; k < 8; ++k) {
        const double a = 2.0 * std::numbers::pi * k / 8.0;
        const double radius = k % 2 == 0 ? 25.0 : 18.0;
        p.emplace_back(radius * std::cos(a), radius * std::sin(a));
    }
    for (int k = 0; k < 3; ++k) {
        p.push_back(p[static_cast<std::size_t>(k)]);
    }
    std::vector<double> knots;
    for (int k = 0; k < 15; ++k) {
        knots.push_back(k);
    }
    std::istringstream drawing(splineDrawing(1 | 2 | 8, 3, knots, p, {}));
    const OutlineImport imported = importDxfOutline(drawing);
    ASSERT_TRUE(imported.shape) << imported.error;
    ASSERT_EQ(imported.shape->path.size(), 8u);
    SplineCurve s;
    s.degree = 3;
    s.knots = knots;
    for (const Eigen::Vector2d& q : p) {
        s.points.push_back(q * 1e-3);
        s.weights.push_back(1.0);
    }
    EXPECT_LE(largestDeviation(s, imported.shape->path, true), 1e-15);
    // The same without the wrapped points (knots for 8 + 2 x 3 + 1): read as the same curve.
    p.resize(8);
    std::istringstream unwrapped(splineDrawing(1 | 2 | 8, 3, knots, p, {}));
    const OutlineImport again = importDxfOutline(unwrapped);
    ASSERT_TRUE(again.shape) << again.error;
    EXPECT_TRUE(*again.shape == *imported.shape);
}

// An open SPLINE closed by a LINE is one LINE, ARC and SPLINE loop; a SPLINE of fit points only
// is refused naming it.
TEST(SplineImport, DxfOpenSplineJoinsLinesAndFitPointsAreRefused)
{
    std::string text = splineDrawing(8, 2, {0, 0, 0, 1, 1, 1}, {{0, 0}, {20, 30}, {40, 0}}, {});
    text.replace(text.rfind("0\nENDSEC"), 0, "0\nLINE\n8\n0\n10\n40.0\n20\n0.0\n11\n0.0\n21\n0.0\n");
    std::istringstream drawing(text);
    const OutlineImport imported = importDxfOutline(drawing);
    ASSERT_TRUE(imported.shape) << imported.error;
    EXPECT_EQ(imported.shape->path.size(), 2u);
    std::istringstream fit(
        "0\nSECTION\n2\nENTITIES\n0\nSPLINE\n8\n0\n70\n8\n71\n3\n72\n0\n73\n0\n74\n2\n11\n0\n21\n0\n31\n0\n11\n1\n21\n"
        "1\n31\n0\n0\nENDSEC\n0\nEOF\n");
    EXPECT_EQ(importDxfOutline(fit).error,
              "SPLINE 1 (counting from 1): has fit points only, which are not read; save it with its control points");
}

// The drawings of tests/data/import (seeds of the DXF fuzzer too): the NURBS circle of radius
// 20 mm within 1 um of it at its Beziers' ends and middles; the periodic cubic exact and closed.
TEST(SplineImport, DrawingFilesImport)
{
    const std::string folder = std::string(PREHENSILE_SOURCE_DIR) + "/tests/data/import/";
    const OutlineImport circle = importDxfOutline(folder + "nurbs-circle.dxf");
    ASSERT_TRUE(circle.shape) << circle.error;
    for (const PathSegment& s : circle.shape->path) {
        for (double t : {0.0, 0.25, 0.5, 0.75}) {
            EXPECT_NEAR(bezierPoint(s, t).norm(), 0.02, 1e-6);
        }
    }
    const OutlineImport periodic = importDxfOutline(folder + "periodic-cubic.dxf");
    ASSERT_TRUE(periodic.shape) << periodic.error;
    EXPECT_EQ(periodic.shape->path.size(), 8u);
    EXPECT_EQ(periodic.elements.front(), "0: SPLINE (8 segments)");
}
