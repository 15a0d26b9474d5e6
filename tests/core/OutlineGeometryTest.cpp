#include "LayoutTestGrasps.h"
#include "geometry/ConvexDecomposition.h"
#include "geometry/ObjectOutline.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <numbers>
#include <random>

using namespace prehensile;

namespace {

ObjectShape circle(double r)
{
    ObjectShape s;
    s.kind = OutlineKind::Circle;
    s.radius = r;
    return s;
}

ObjectShape ellipse(double a, double b)
{
    ObjectShape s;
    s.kind = OutlineKind::Ellipse;
    s.semiAxisX = a;
    s.semiAxisY = b;
    return s;
}

ObjectShape stadium(double length, double r)
{
    ObjectShape s;
    s.kind = OutlineKind::Stadium;
    s.length = length;
    s.radius = r;
    return s;
}

ObjectShape roundedSquare(double half, double r)
{
    ObjectShape s;
    s.kind = OutlineKind::RoundedPolygon;
    s.radius = r;
    s.vertices = {{-half, -half}, {half, -half}, {half, half}, {-half, half}};
    return s;
}

/// An L: the square [0, 0.04]^2 without [0.02, 0.04]^2; the reflex corner is at (0.02, 0.02).
ObjectShape roundedL(double r)
{
    ObjectShape s;
    s.kind = OutlineKind::RoundedPolygon;
    s.radius = r;
    s.vertices = {{0, 0}, {0.04, 0}, {0.04, 0.02}, {0.02, 0.02}, {0.02, 0.04}, {0, 0.04}};
    return s;
}

double polygonArea(const Polygon2& p)
{
    double a = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k) {
        const Eigen::Vector2d& u = p[k];
        const Eigen::Vector2d& v = p[(k + 1) % p.size()];
        a += u.x() * v.y() - u.y() * v.x();
    }
    return 0.5 * a;
}

} // namespace

TEST(OutlineCurvature, CircleIsOneOverRadiusEverywhere)
{
    const ObjectOutline o(circle(0.02), {0.01, -0.03, 0.4});
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.06, 0.06);
    for (int k = 0; k < 200; ++k) {
        const Eigen::Vector2d p(0.01 + u(rng), -0.03 + u(rng));
        const OutlinePoint c = o.closestPoint(p);
        EXPECT_NEAR(c.curvature, 50.0, 1e-12);
        EXPECT_NEAR(c.signedDistance, (p - Eigen::Vector2d(0.01, -0.03)).norm() - 0.02, 1e-15);
        EXPECT_NEAR((c.point - Eigen::Vector2d(0.01, -0.03)).norm(), 0.02, 1e-15);
        EXPECT_NEAR(c.normal.dot((c.point - Eigen::Vector2d(0.01, -0.03)) / 0.02), 1.0, 1e-12);
    }
}

TEST(OutlineCurvature, EllipseAtBothAxes)
{
    // At the ends of the a axis the ellipse is sharpest: kappa = a / b^2; at the ends of the b
    // axis flattest: kappa = b / a^2.
    const double a = 0.03;
    const double b = 0.01;
    const ObjectOutline o(ellipse(a, b), {});
    for (double sx : {-1.0, 1.0}) {
        const OutlinePoint end = o.closestPoint({sx * 0.05, 0.0});
        EXPECT_NEAR(end.curvature, a / (b * b), 1e-9);
        EXPECT_NEAR(end.point.x(), sx * a, 1e-15);
        EXPECT_NEAR(end.signedDistance, 0.02, 1e-15);
        EXPECT_NEAR(end.normal.x(), sx, 1e-15);
    }
    for (double sy : {-1.0, 1.0}) {
        const OutlinePoint side = o.closestPoint({0.0, sy * 0.02});
        EXPECT_NEAR(side.curvature, b / (a * a), 1e-9);
        EXPECT_NEAR(side.point.y(), sy * b, 1e-15);
        EXPECT_NEAR(side.signedDistance, 0.01, 1e-15);
    }
    // Same with the long axis along y.
    const ObjectOutline tall(ellipse(b, a), {});
    EXPECT_NEAR(tall.closestPoint({0.0, 0.1}).curvature, a / (b * b), 1e-9);
    EXPECT_NEAR(tall.closestPoint({0.1, 0.0}).curvature, b / (a * a), 1e-9);
}

TEST(OutlineClosestPoint, EllipseAgreesWithBruteForce)
{
    const double a = 0.03;
    const double b = 0.012;
    const ObjectOutline o(ellipse(a, b), {0.002, 0.001, -0.3});
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-0.05, 0.05);
    const std::vector<Eigen::Vector2d> dense = o.tessellate(1e-9);
    for (int k = 0; k < 100; ++k) {
        const Eigen::Vector2d p(u(rng), u(rng));
        const OutlinePoint c = o.closestPoint(p);
        double best = 1e9;
        for (std::size_t i = 0; i < dense.size(); ++i) {
            const Eigen::Vector2d& q0 = dense[i];
            const Eigen::Vector2d d = dense[(i + 1) % dense.size()] - q0;
            const double t = std::clamp((p - q0).dot(d) / d.squaredNorm(), 0.0, 1.0);
            best = std::min(best, (p - q0 - t * d).norm());
        }
        EXPECT_NEAR(std::abs(c.signedDistance), best, 5e-9); // chords of 1e-9 m
        // p - q is along the normal, and the sign says inside or outside.
        const Eigen::Vector2d d = p - c.point;
        EXPECT_NEAR(std::abs(d.x() * c.normal.y() - d.y() * c.normal.x()), 0.0, 1e-12);
        const Eigen::Matrix2d r = o.frame().topLeftCorner<2, 2>();
        const Eigen::Vector2d l = r.transpose() * (p - o.frame().topRightCorner<2, 1>());
        const bool inside = (l.x() / a) * (l.x() / a) + (l.y() / b) * (l.y() / b) < 1.0;
        EXPECT_EQ(c.signedDistance < 0.0, inside);
    }
}

TEST(OutlineCurvature, StadiumEndsAndFlats)
{
    const Grasp g = test::paperExampleWithOutline();
    const ObjectOutline o(g);
    const double yc = 0.015 * std::numbers::sqrt2;
    // Ends: 1/r = 100 1/m; c_1, c_2 are the end centres.
    for (double sx : {-1.0, 1.0}) {
        const OutlinePoint end = o.closestPoint({sx * 0.03, yc + 0.002});
        EXPECT_NEAR(end.curvature, 100.0, 1e-12);
        EXPECT_NEAR((end.point - Eigen::Vector2d(sx * 0.01, yc)).norm(), 0.01, 1e-15);
    }
    // Flats: 0, normal +-y, the outline 10 mm above and below the object frame origin.
    const OutlinePoint top = o.closestPoint({0.003, yc + 0.02});
    EXPECT_EQ(top.curvature, 0.0);
    EXPECT_NEAR(top.point.y(), yc + 0.01, 1e-15);
    EXPECT_NEAR(top.normal.y(), 1.0, 1e-15);
    EXPECT_NEAR(top.signedDistance, 0.01, 1e-15);
    const OutlinePoint bottom = o.closestPoint({-0.004, yc - 0.001});
    EXPECT_EQ(bottom.curvature, 0.0);
    EXPECT_NEAR(bottom.signedDistance, -0.009, 1e-15);
    EXPECT_NEAR(bottom.normal.y(), -1.0, 1e-15);
}

TEST(OutlineCurvature, RoundedPolygonCornersAndEdges)
{
    const ObjectOutline o(roundedSquare(0.02, 0.005), {});
    const OutlinePoint corner = o.closestPoint({0.03, 0.03});
    EXPECT_NEAR(corner.curvature, 200.0, 1e-12);
    // Corner centre at (15, 15) mm: distance sqrt2 * 15 mm - 5 mm.
    EXPECT_NEAR(corner.signedDistance, std::sqrt(2.0) * 0.015 - 0.005, 1e-15);
    const OutlinePoint edge = o.closestPoint({0.025, 0.004});
    EXPECT_EQ(edge.curvature, 0.0);
    EXPECT_NEAR(edge.signedDistance, 0.005, 1e-15);
    EXPECT_NEAR(o.closestPoint({0.0, 0.0}).signedDistance, -0.02, 1e-15);

    const ObjectOutline l(roundedL(0.004), {});
    EXPECT_FALSE(l.convex());
    // Reflex corner at (20, 20) mm: fillet centre at (24, 24) mm outside, curvature -1/r.
    const OutlinePoint reflex = l.closestPoint({0.023, 0.023});
    EXPECT_NEAR(reflex.curvature, -250.0, 1e-12);
    // (23, 23) mm lies sqrt2 mm from the fillet centre, inside the fillet circle: outside the object.
    EXPECT_NEAR(reflex.signedDistance, 0.004 - std::sqrt(2.0) * 0.001, 1e-15);
    // A sharp polygon (radius 0): corners are points, the sign holds round them.
    const ObjectOutline sharp(roundedSquare(0.01, 0.0), {});
    EXPECT_NEAR(sharp.closestPoint({0.02, 0.02}).signedDistance, std::sqrt(2.0) * 0.01, 1e-15);
    EXPECT_NEAR(sharp.closestPoint({0.009, 0.0095}).signedDistance, -0.0005, 1e-15);
}

TEST(OutlineTessellation, ChordsStayWithinTolerance)
{
    const double tol = 1e-6;
    const std::vector<ObjectOutline> outlines{
        ObjectOutline(circle(0.02), {0.01, 0.0, 0.0}), ObjectOutline(ellipse(0.04, 0.01), {0.0, 0.02, 0.3}),
        ObjectOutline(stadium(0.02, 0.01), {0.0, 0.02, 0.0}), ObjectOutline(roundedSquare(0.02, 0.004), {}),
        ObjectOutline(roundedL(0.004), {})};
    for (const ObjectOutline& o : outlines) {
        const std::vector<Eigen::Vector2d> poly = o.tessellate(tol);
        ASSERT_GE(poly.size(), 8u);
        EXPECT_GT(polygonArea(poly), 0.0); // counter-clockwise
        for (std::size_t k = 0; k < poly.size(); ++k) {
            const Eigen::Vector2d& p = poly[k];
            const Eigen::Vector2d& q = poly[(k + 1) % poly.size()];
            EXPECT_NEAR(o.signedDistance(p), 0.0, 1e-12);
            EXPECT_LE(std::abs(o.signedDistance(0.5 * (p + q))), 1.0001 * tol);
        }
    }
    // Circle area to the tessellation error.
    const std::vector<Eigen::Vector2d> c = outlines[0].tessellate(tol);
    EXPECT_NEAR(polygonArea(c), std::numbers::pi * 0.02 * 0.02, 2.0 * std::numbers::pi * 0.02 * tol);
}

TEST(OutlineTessellation, PointAtLiesOnTheOutline)
{
    const std::vector<ObjectOutline> outlines{ObjectOutline(ellipse(0.04, 0.01), {0.0, 0.02, 0.3}),
                                              ObjectOutline(stadium(0.02, 0.01), {0.0, 0.02, 0.0}),
                                              ObjectOutline(roundedL(0.004), {})};
    for (const ObjectOutline& o : outlines) {
        for (double t = 0.0; t < o.parameterEnd(); t += 0.037) {
            const OutlinePoint p = o.pointAt(t);
            const OutlinePoint c = o.closestPoint(p.point + 1e-4 * p.normal);
            EXPECT_NEAR(c.signedDistance, 1e-4, 1e-12);
            EXPECT_NEAR((c.point - p.point).norm(), 0.0, 1e-12);
        }
    }
}

TEST(ConvexDecomposition, PiecesAreConvexSmallAndCoverThePolygon)
{
    for (const ObjectOutline& o : {ObjectOutline(stadium(0.02, 0.01), {}), ObjectOutline(roundedL(0.004), {}),
                                   ObjectOutline(ellipse(0.05, 0.005), {})}) {
        const Polygon2 poly = o.tessellate(1e-6);
        const std::vector<Polygon2> pieces = convexPieces(poly, 8);
        double area = 0.0;
        for (const Polygon2& piece : pieces) {
            EXPECT_LE(piece.size(), 8u);
            EXPECT_GE(piece.size(), 3u);
            EXPECT_TRUE(isConvexPolygon(piece));
            EXPECT_GT(polygonArea(piece), 0.0);
            area += polygonArea(piece);
        }
        EXPECT_NEAR(area, polygonArea(poly), 1e-12 * polygonArea(poly) * static_cast<double>(pieces.size()));
    }
}
