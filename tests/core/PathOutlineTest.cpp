#include "RandomPaths.h"
#include "TestGrasps.h"
#include "collision/CloseHand.h"
#include "collision/LayoutFinding.h"
#include "geometry/ContactGeometry.h"
#include "geometry/Kinematics.h"
#include "geometry/ObjectOutline.h"
#include "geometry/PlacedContacts.h"
#include "model/PathCurve.h"
#include "quality/GraspQuality.h"

#include <gtest/gtest.h>
#include <limits>
#include <numbers>
#include <random>

using namespace prehensile;
using prehensile::test::pathShape;
using prehensile::test::randomPath;

namespace {

/// A segment's point at u in [0, 1], from its definition (an arc by its angle).
Eigen::Vector2d segmentPoint(const PathSegment& s, double u)
{
    switch (s.kind) {
    case PathSegmentKind::Line:
        return s.from + u * (s.to - s.from);
    case PathSegmentKind::Arc: {
        const ArcCircle c = arcCircle(s);
        const double a = c.start + u * c.sweep;
        return c.centre + c.radius * Eigen::Vector2d(std::cos(a), std::sin(a));
    }
    case PathSegmentKind::Bezier:
        return bezierPoint(s, u);
    }
    return Eigen::Vector2d::Zero();
}

/// The brute-force nearest point: 20,001 points spread over the segments, the best of them
/// refined by golden sections over its neighbouring intervals (on its segment and, at an end,
/// the adjoining one); and the nearest sample more than 5 mm from it (another basin).
struct Reference {
    double distance = std::numeric_limits<double>::infinity();
    std::size_t segment = 0;
    double u = 0.0;
    double otherBasin = std::numeric_limits<double>::infinity();
};

/// The 20,001 points of the brute force, by segment: perSegment of them on each, from its start
/// to its end.
struct Samples {
    int perSegment = 0;
    std::vector<Eigen::Vector2d> points;
};

Samples samplesOf(const std::vector<PathSegment>& path)
{
    Samples s;
    s.perSegment = 20001 / static_cast<int>(path.size());
    for (const PathSegment& segment : path) {
        for (int j = 0; j < s.perSegment; ++j) {
            s.points.push_back(segmentPoint(segment, static_cast<double>(j) / (s.perSegment - 1)));
        }
    }
    return s;
}

Reference bruteForce(const std::vector<PathSegment>& path, const Samples& samples, const Eigen::Vector2d& p)
{
    const std::size_t n = path.size();
    const int perSegment = samples.perSegment;
    std::size_t bestSegment = 0;
    int bestJ = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < samples.points.size(); ++i) {
        const double d = (samples.points[i] - p).norm();
        if (d < best) {
            best = d;
            bestSegment = i / static_cast<std::size_t>(perSegment);
            bestJ = static_cast<int>(i % static_cast<std::size_t>(perSegment));
        }
    }
    Reference r;
    const auto refine = [&](std::size_t s, double lo, double hi) {
        const double g = 0.5 * (std::sqrt(5.0) - 1.0);
        const auto f = [&](double u) { return (segmentPoint(path[s], u) - p).norm(); };
        for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
            const double a = hi - g * (hi - lo);
            const double b = lo + g * (hi - lo);
            (f(a) < f(b) ? hi : lo) = f(a) < f(b) ? b : a;
        }
        for (const double u : {lo, hi, 0.5 * (lo + hi)}) {
            if (f(u) < r.distance) {
                r = {f(u), s, u, r.otherBasin};
            }
        }
    };
    const double step = 1.0 / (perSegment - 1);
    refine(bestSegment, std::max(0.0, (bestJ - 1) * step), std::min(1.0, (bestJ + 1) * step));
    if (bestJ == 0) {
        refine((bestSegment + n - 1) % n, 1.0 - step, 1.0);
    }
    if (bestJ == perSegment - 1) {
        refine((bestSegment + 1) % n, 0.0, step);
    }
    const Eigen::Vector2d foot = segmentPoint(path[r.segment], r.u);
    for (const Eigen::Vector2d& q : samples.points) {
        if ((q - foot).norm() > 5e-3) {
            r.otherBasin = std::min(r.otherBasin, (q - p).norm());
        }
    }
    return r;
}

/// Curvature of a segment at u by central differences of its points (step 1e-4 in u: the
/// truncation error is ~1e-8 of the curvature's scale, the rounding ~1e-16 / 1e-8 relative).
double curvatureByDifferences(const PathSegment& s, double u)
{
    const double h = 1e-4;
    const Eigen::Vector2d a = segmentPoint(s, u - h);
    const Eigen::Vector2d b = segmentPoint(s, u);
    const Eigen::Vector2d c = segmentPoint(s, u + h);
    return signedCurvature((c - a) / (2.0 * h), (c - 2.0 * b + a) / (h * h));
}

PathSegment line(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
    PathSegment s;
    s.from = a;
    s.to = b;
    return s;
}

PathSegment arc(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double sweep)
{
    PathSegment s = line(a, b);
    s.kind = PathSegmentKind::Arc;
    s.sweep = sweep;
    return s;
}

PathSegment bezier(const Eigen::Vector2d& a, const Eigen::Vector2d& c1, const Eigen::Vector2d& c2,
                   const Eigen::Vector2d& b)
{
    PathSegment s = line(a, b);
    s.kind = PathSegmentKind::Bezier;
    s.control1 = c1;
    s.control2 = c2;
    return s;
}

/// The paper example's stadium (end radius r, end centres at +-h) as a path.
std::vector<PathSegment> stadiumPath(double h, double r)
{
    const double pi = std::numbers::pi;
    return {line({-h, -r}, {h, -r}), arc({h, -r}, {h, r}, pi), line({h, r}, {-h, r}), arc({-h, r}, {-h, -r}, pi)};
}

/// A circle of radius r as four cubic Beziers (the usual k = 4 (sqrt(2) - 1) / 3).
std::vector<PathSegment> bezierCircle(double r)
{
    const double k = 4.0 * (std::sqrt(2.0) - 1.0) / 3.0 * r;
    return {bezier({r, 0}, {r, k}, {k, r}, {0, r}), bezier({0, r}, {-k, r}, {-r, k}, {-r, 0}),
            bezier({-r, 0}, {-r, -k}, {-k, -r}, {0, -r}), bezier({0, -r}, {k, -r}, {r, -k}, {r, 0})};
}

} // namespace

// The acceptance test of the path kind: on 300 random paths (3 to 12 segments), 20 query points
// each, the distance (and its sign) agrees with the brute force to 1e-10 m. Where the nearest
// point is one basin (no other sample within 1e-7 m of the distance) and lies off the joints,
// the point agrees to 1e-8 m and the curvature to 1e-5 of the path's scale (1/(20 mm)) with
// central differences.
TEST(PathOutline, ClosestPointAndCurvatureMatchBruteForce)
{
    std::mt19937 rng(35);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int compared = 0;
    int queries = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const std::vector<PathSegment> path = randomPath(rng, 3 + trial % 10);
        const ObjectOutline outline(pathShape(path), Pose2{});
        const Samples samples = samplesOf(path);
        for (int q = 0; q < 20; ++q) {
            Eigen::Vector2d p;
            if (q % 2 == 0) {
                p = Eigen::Vector2d(0.14 * unit(rng) - 0.07, 0.14 * unit(rng) - 0.07);
            } else {
                // Near the outline, either side.
                const PathSegment& s = path[static_cast<std::size_t>(rng() % path.size())];
                const double u = unit(rng);
                const Eigen::Vector2d d = (segmentPoint(s, std::min(u + 1e-6, 1.0)) - segmentPoint(s, u)).normalized();
                p = segmentPoint(s, u) + (unit(rng) - 0.5) * 0.01 * Eigen::Vector2d(d.y(), -d.x());
            }
            ++queries;
            const Reference ref = bruteForce(path, samples, p);
            const OutlinePoint got = outline.closestPoint(p);
            const PathSegment& s = path[ref.segment];
            const Eigen::Vector2d foot = segmentPoint(s, ref.u);
            const double h = 1e-7;
            const Eigen::Vector2d tangent =
                segmentPoint(s, std::min(ref.u + h, 1.0)) - segmentPoint(s, std::max(ref.u - h, 0.0));
            const double side = (p - foot).dot(Eigen::Vector2d(tangent.y(), -tangent.x()));
            ASSERT_NEAR(std::abs(got.signedDistance), ref.distance, 1e-10) << "path " << trial << " query " << q;
            if (ref.otherBasin - ref.distance > 1e-7 && ref.u > 1e-3 && ref.u < 1.0 - 1e-3) {
                // Off the joints (where a sharp corner's normal is no segment's): the side too.
                if (ref.distance > 1e-9) {
                    EXPECT_EQ(got.signedDistance > 0.0, side > 0.0) << "path " << trial << " query " << q;
                }
                ++compared;
                EXPECT_LT((got.point - foot).norm(), 1e-8) << "path " << trial << " query " << q;
                const double kappa = curvatureByDifferences(s, ref.u);
                EXPECT_NEAR(got.curvature, kappa, 1e-5 * std::max(std::abs(kappa), 50.0))
                    << "path " << trial << " query " << q;
            }
        }
    }
    EXPECT_GT(compared, queries * 8 / 10);
}

// pointAt runs along the pieces: on a Bezier the point, normal and curvature at parameter u are
// the curve's own, and closestPoint of that point returns it (distance 0, the same normal and
// curvature to rounding).
TEST(PathOutline, PointAtAgreesWithClosestPoint)
{
    std::mt19937 rng(8);
    for (int trial = 0; trial < 50; ++trial) {
        const ObjectOutline outline(pathShape(randomPath(rng, 6)), Pose2{0.01, -0.02, 0.7});
        for (double t = 0.05; t < outline.parameterEnd(); t += 0.1) {
            const OutlinePoint a = outline.pointAt(t);
            const OutlinePoint b = outline.closestPoint(a.point);
            EXPECT_LT(std::abs(b.signedDistance), 1e-12);
            // A sharp corner's piece turns the normal over one point: closestPoint gives that
            // point the next segment's normal (the joint rule), pointAt the turning one.
            const ObjectOutline::Piece& piece = outline.pieces()[static_cast<std::size_t>(t)];
            if (!(piece.arc && piece.radius == 0.0)) {
                EXPECT_LT((a.normal - b.normal).norm(), 1e-6) << t;
                EXPECT_NEAR(a.curvature, b.curvature, 1e-9 * std::max(1.0, std::abs(a.curvature))) << t;
            }
        }
    }
}

// Closed forms: a circle of two arcs has curvature 1/r everywhere and the area pi r^2; four
// Beziers (k = 0.5523 r) stray from the circle by 2.73e-4 r (outward: their area is 2.8e-4
// larger), and their curvature is within 3 % of 1/r (the known bound of this approximation:
// between 0.98 and 1.02 of 1/r); their area is Green's integral, exact.
TEST(PathOutline, CirclesOfArcsAndBeziers)
{
    const double r = 0.02;
    const ObjectShape arcs =
        pathShape({arc({r, 0}, {-r, 0}, std::numbers::pi), arc({-r, 0}, {r, 0}, std::numbers::pi)});
    const ObjectOutline a(arcs, Pose2{});
    const ObjectOutline b(pathShape(bezierCircle(r)), Pose2{});
    EXPECT_TRUE(a.convex());
    EXPECT_TRUE(b.convex());
    EXPECT_NEAR(regionMoments(arcs).area, std::numbers::pi * r * r, 1e-18);
    // The Beziers' region against the shoelace area of their polygon of 4096 chords a curve
    // (each within 7.5e-10 m: the polygon misses under 1e-10 m^2).
    const std::vector<Eigen::Vector2d> polygon = b.tessellate(1e-12);
    double shoelace = 0.0;
    for (std::size_t k = 0; k < polygon.size(); ++k) {
        const Eigen::Vector2d& u = polygon[k];
        const Eigen::Vector2d& v = polygon[(k + 1) % polygon.size()];
        shoelace += 0.5 * (u.x() * v.y() - u.y() * v.x());
    }
    EXPECT_EQ(polygon.size(), 4u * 4096u);
    EXPECT_NEAR(regionMoments(pathShape(bezierCircle(r))).area, shoelace, 1e-10);
    EXPECT_NEAR(regionMoments(pathShape(bezierCircle(r))).area, std::numbers::pi * r * r,
                3e-4 * std::numbers::pi * r * r);
    for (double t = 0.0; t < 4.0; t += 0.01) {
        const double angle = 0.5 * std::numbers::pi * t;
        const Eigen::Vector2d p = 0.03 * Eigen::Vector2d(std::cos(angle), std::sin(angle));
        EXPECT_NEAR(a.closestPoint(p).curvature, 50.0, 1e-9);
        EXPECT_NEAR(b.closestPoint(p).curvature, 50.0, 0.03 * 50.0);
        EXPECT_NEAR(b.closestPoint(p).signedDistance, 0.01, 2.8e-4 * r);
    }
}

// The paper example's stadium as a path is the stadium: distance, normal and curvature agree
// (to rounding) everywhere but exactly at the four joints, where the path takes the curvature
// of the piece that starts there, counter-clockwise (docs/file-format.md, Version 8).
TEST(PathOutline, StadiumPathIsTheStadiumAndJointsTakeTheNextPiece)
{
    ObjectShape stadium;
    stadium.kind = OutlineKind::Stadium;
    stadium.radius = 0.01;
    stadium.length = 0.04;
    const ObjectOutline exact(stadium, Pose2{0.003, 0.001, 0.3});
    const ObjectOutline path(pathShape(stadiumPath(0.02, 0.01)), Pose2{0.003, 0.001, 0.3});
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> unit(-0.05, 0.05);
    for (int k = 0; k < 2000; ++k) {
        const Eigen::Vector2d p(unit(rng), unit(rng));
        const OutlinePoint e = exact.closestPoint(p);
        const OutlinePoint g = path.closestPoint(p);
        EXPECT_NEAR(g.signedDistance, e.signedDistance, 1e-15);
        EXPECT_LT((g.normal - e.normal).norm(), 1e-12);
        EXPECT_EQ(g.curvature, e.curvature);
    }
    const ObjectOutline local(pathShape(stadiumPath(0.02, 0.01)), Pose2{});
    EXPECT_EQ(local.closestPoint({0.02, -0.01}).curvature, 100.0); // line -> end arc: the arc's
    EXPECT_EQ(local.closestPoint({0.02, 0.01}).curvature, 0.0);    // end arc -> line: the line's
    EXPECT_EQ(local.closestPoint({-0.02, 0.01}).curvature, 100.0); // line -> arc
    EXPECT_EQ(local.closestPoint({-0.02, -0.01}).curvature, 0.0);  // arc -> the first line (wraps)
    EXPECT_EQ(local.closestPoint({0.02, -0.02}).curvature, 100.0); // off the outline, foot on the joint
}

// A clockwise path is the same outline: it is reversed, its normals point out, its corners and
// arcs keep their sense (a path with a notch is not convex).
TEST(PathOutline, ClockwisePathIsReversed)
{
    std::mt19937 rng(3);
    const std::vector<PathSegment> ccw = randomPath(rng, 7);
    const ObjectOutline a(pathShape(ccw), Pose2{});
    const ObjectOutline b(pathShape(reversedPath(ccw)), Pose2{});
    EXPECT_EQ(a.convex(), b.convex());
    for (int k = 0; k < 200; ++k) {
        const Eigen::Vector2d p = 0.001 * k * Eigen::Vector2d(std::cos(0.37 * k), std::sin(0.37 * k));
        EXPECT_NEAR(a.closestPoint(p).signedDistance, b.closestPoint(p).signedDistance, 1e-15);
        EXPECT_NEAR(a.closestPoint(p).curvature, b.closestPoint(p).curvature, 1e-9);
    }
    const ObjectOutline notch(pathShape({line({-0.02, -0.02}, {0.02, -0.02}), line({0.02, -0.02}, {0.02, 0.02}),
                                         arc({0.02, 0.02}, {-0.02, 0.02}, -1.0), line({-0.02, 0.02}, {-0.02, -0.02})}),
                              Pose2{});
    EXPECT_FALSE(notch.convex());
    EXPECT_NEAR(notch.closestPoint({0.0, 0.0}).curvature,
                -1.0 / arcCircle(arc({0.02, 0.02}, {-0.02, 0.02}, -1.0)).radius, 1e-9);
}

// kappa_o of contacts that follow a path outline is the rate at which the outline's normal turns
// along it: d(angle of n)/ds by central differences of closest points 1e-6 m to each side of
// the contact's nearest point along the tangent (truncation ~1e-12 relative, rounding of the
// angle ~1e-16 / 1e-6), to 1e-5 of 50 1/m.
TEST(PathOutline, KappaAtContactsMatchesTurningOfTheNormal)
{
    std::mt19937 rng(12);
    for (int trial = 0; trial < 20; ++trial) {
        Grasp g = test::paperExample();
        g.objectShape = pathShape(test::smoothRandomPath(rng, 5 + trial % 4));
        for (Finger& f : g.fingers) {
            for (Joint& j : f.joints) {
                for (Contact& c : j.link.contacts) {
                    c.kappaObjectFromOutline = true;
                }
            }
        }
        deriveContactGeometry(g);
        const ObjectOutline outline(g);
        for (const PlacedContact& pc : placedContacts(g)) {
            const OutlinePoint at = outline.closestPoint(pc.point());
            const Eigen::Vector2d tangent(-at.normal.y(), at.normal.x());
            const double h = 1e-6;
            const OutlinePoint before = outline.closestPoint(at.point - h * tangent);
            const OutlinePoint after = outline.closestPoint(at.point + h * tangent);
            const double turn = std::atan2(before.normal.x() * after.normal.y() - before.normal.y() * after.normal.x(),
                                           before.normal.dot(after.normal));
            const double arcLength = (after.point - before.point).norm();
            EXPECT_NEAR(pc.contact->kappaObject, turn / arcLength, 1e-5 * 50.0 + 1e-5 * std::abs(turn / arcLength))
                << "trial " << trial;
        }
    }
}

// Everything that takes an outline takes a path: the paper example opened 20 degrees at every
// joint closes onto its stadium drawn as a path exactly as onto the stadium (joint angles to
// 1e-9 rad, the same contacts), keeps closed after the object moves 0.2 mm alike, and the layout
// checks find the same.
TEST(PathOutline, CloseHandAndKeepClosedOnTheStadiumPathMatchTheStadium)
{
    Grasp stadium = test::paperExample();
    for (Finger& f : stadium.fingers) {
        for (std::size_t j = 0; j < f.joints.size(); ++j) {
            f.joints[j].initialValue -= closingDirection(f, j) * 20.0 * std::numbers::pi / 180.0;
        }
    }
    Grasp path = stadium;
    path.objectShape = pathShape(stadiumPath(0.01, 0.01));
    const CloseHandResult a = closeHand(stadium);
    const CloseHandResult b = closeHand(path);
    ASSERT_TRUE(a.ok());
    ASSERT_TRUE(b.ok());
    const auto expectSameJoints = [](const Grasp& x, const Grasp& y) {
        for (std::size_t f = 0; f < x.fingers.size(); ++f) {
            ASSERT_EQ(x.fingers[f].joints.size(), y.fingers[f].joints.size());
            for (std::size_t j = 0; j < x.fingers[f].joints.size(); ++j) {
                EXPECT_NEAR(x.fingers[f].joints[j].initialValue, y.fingers[f].joints[j].initialValue, 1e-9);
                EXPECT_EQ(x.fingers[f].joints[j].link.contacts.size(), y.fingers[f].joints[j].link.contacts.size());
            }
        }
    };
    expectSameJoints(*a.grasp, *b.grasp);
    EXPECT_EQ(checkLayout(*a.grasp).size(), checkLayout(*b.grasp).size());
    Grasp movedA = *a.grasp;
    Grasp movedB = *b.grasp;
    movedA.objectPose.x += 0.0002;
    movedB.objectPose.x += 0.0002;
    const CloseHandResult ka = keepFingersClosed(movedA);
    const CloseHandResult kb = keepFingersClosed(movedB);
    ASSERT_EQ(ka.ok(), kb.ok());
    ASSERT_TRUE(ka.grasp.has_value() && kb.grasp.has_value());
    expectSameJoints(*ka.grasp, *kb.grasp);
}
