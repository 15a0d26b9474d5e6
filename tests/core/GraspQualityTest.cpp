// Force closure and Ferrari and Canny's epsilon against published cases and independent brute
// force, and the outline's region moments against closed forms.
#include "quality/GraspQuality.h"

#include "ExampleProjects.h"
#include "TestGrasps.h"
#include "equilibrium/ContactWrenches.h"
#include "geometry/ObjectOutline.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <numbers>
#include <random>

using namespace prehensile;

namespace {

constexpr double pi = std::numbers::pi;

/// A contact on a surface whose outward normal is at `outwardAngle`: the force pushes inwards.
PlanarContact onSurface(double x, double y, double outwardAngle, double mu = 0.0)
{
    return {Eigen::Vector2d(x, y), -Eigen::Vector2d(std::cos(outwardAngle), std::sin(outwardAngle)), mu, {}};
}

/// The edge wrenches of contacts, as contactQuality builds them (written out again here).
std::vector<std::vector<Eigen::Vector3d>> cones(const std::vector<PlanarContact>& contacts, double rho)
{
    std::vector<std::vector<Eigen::Vector3d>> out;
    for (const PlanarContact& c : contacts) {
        const Eigen::Vector2d t(-c.normal.y(), c.normal.x());
        std::vector<Eigen::Vector3d> cone;
        for (const double s : c.friction > 0.0 ? std::vector<double>{1.0, -1.0} : std::vector<double>{0.0}) {
            const Eigen::Vector2d f = c.normal + s * c.friction * t;
            cone.emplace_back(f.x(), f.y(), (c.point.x() * f.y() - c.point.y() * f.x()) / rho);
        }
        out.push_back(cone);
    }
    return out;
}

/// The distance from the origin to the boundary of the convex hull of `points`, by enumerating
/// every plane through three of them and keeping those with all points on one side: no hull
/// algorithm, O(n^4). 0 when the origin is not strictly inside.
double bruteForceEpsilon(const std::vector<Eigen::Vector3d>& points)
{
    double best = INFINITY;
    bool any = false;
    const std::size_t n = points.size();
    for (std::size_t a = 0; a < n; ++a) {
        for (std::size_t b = a + 1; b < n; ++b) {
            for (std::size_t c = b + 1; c < n; ++c) {
                Eigen::Vector3d normal = (points[b] - points[a]).cross(points[c] - points[a]);
                if (normal.norm() < 1e-12) {
                    continue;
                }
                normal.normalize();
                const double d = normal.dot(points[a]);
                double lo = INFINITY;
                double hi = -INFINITY;
                for (const Eigen::Vector3d& p : points) {
                    lo = std::min(lo, normal.dot(p) - d);
                    hi = std::max(hi, normal.dot(p) - d);
                }
                const double slack = 1e-12;
                if (hi <= slack && lo >= -slack) {
                    return 0.0; // every point on one plane: a flat hull holds no ball
                }
                if (hi <= slack) { // every point below: a supporting plane, outward normal
                    best = std::min(best, d);
                    any = true;
                } else if (lo >= -slack) { // every point above: outward normal is -normal
                    best = std::min(best, -d);
                    any = true;
                }
            }
        }
    }
    return any ? std::max(best, 0.0) : 0.0;
}

/// The Minkowski sum of the cones cut at unit normal force: every choice of 0 or one edge per contact.
std::vector<Eigen::Vector3d> minkowskiPoints(const std::vector<std::vector<Eigen::Vector3d>>& cones)
{
    std::vector<Eigen::Vector3d> sums{Eigen::Vector3d::Zero()};
    for (const auto& cone : cones) {
        std::vector<Eigen::Vector3d> next;
        for (const Eigen::Vector3d& s : sums) {
            next.push_back(s);
            for (const Eigen::Vector3d& w : cone) {
                next.push_back(s + w);
            }
        }
        sums = std::move(next);
    }
    return sums;
}

/// min over sampled unit directions u of the support value max_k u . points_k: an upper bound of
/// epsilon that approaches it as the samples grow dense.
double sampledEpsilon(const std::vector<Eigen::Vector3d>& points, int samples)
{
    double best = INFINITY;
    const double golden = pi * (3.0 - std::sqrt(5.0));
    for (int k = 0; k < samples; ++k) {
        const double z = 1.0 - 2.0 * (k + 0.5) / samples;
        const double r = std::sqrt(1.0 - z * z);
        const Eigen::Vector3d u(r * std::cos(golden * k), r * std::sin(golden * k), z);
        double h = -INFINITY;
        for (const Eigen::Vector3d& p : points) {
            h = std::max(h, u.dot(p));
        }
        best = std::min(best, h);
    }
    return best;
}

} // namespace

TEST(RegionMoments, AgreeWithClosedForms)
{
    ObjectShape circle;
    circle.kind = OutlineKind::Circle;
    circle.radius = 0.02;
    RegionMoments m = regionMoments(circle);
    EXPECT_NEAR(m.area, pi * 4e-4, 1e-18);
    EXPECT_NEAR(m.radiusOfGyration(), 0.02 / std::sqrt(2.0), 1e-16);
    EXPECT_LT(m.centroid().norm(), 1e-16);

    ObjectShape ellipse;
    ellipse.kind = OutlineKind::Ellipse;
    ellipse.semiAxisX = 0.03;
    ellipse.semiAxisY = 0.01;
    m = regionMoments(ellipse);
    EXPECT_DOUBLE_EQ(m.radiusOfGyration(), std::sqrt((0.03 * 0.03 + 0.01 * 0.01) / 4.0));

    // A stadium: a rectangle 2r x L and a disc of radius r.
    ObjectShape stadium;
    stadium.kind = OutlineKind::Stadium;
    stadium.radius = 0.01;
    stadium.length = 0.02;
    m = regionMoments(stadium);
    const double r = 0.01;
    const double l = 0.02;
    const double area = 2.0 * r * l + pi * r * r;
    // Polar moment: rectangle (2r x L) about its centre, plus two half discs at +-L/2.
    const double rect = (2.0 * r * l) * (l * l + 4.0 * r * r) / 12.0;
    const double halfDiscs = pi * r * r * r * r / 2.0 + pi * r * r * (l * l / 4.0) +
                             2.0 * 2.0 * (2.0 * r * r * r / 3.0) * (l / 2.0); // parallel axes, each half disc
    EXPECT_NEAR(m.area, area, 1e-15 * area);
    EXPECT_NEAR(m.polar, rect + halfDiscs, 1e-13 * (rect + halfDiscs));
    EXPECT_LT(m.centroid().norm(), 1e-15);

    // A square of side s with corners rounded to r: s^2 - (4 - pi) r^2.
    ObjectShape square;
    square.kind = OutlineKind::RoundedPolygon;
    square.radius = 0.002;
    square.vertices = {{-0.01, -0.01}, {0.01, -0.01}, {0.01, 0.01}, {-0.01, 0.01}};
    m = regionMoments(square);
    EXPECT_NEAR(m.area, 4e-4 - (4.0 - pi) * 4e-6, 1e-17);
}

TEST(RegionMoments, MatchTheTessellatedOutline)
{
    // A non-convex rounded polygon, off-centre: against the polygon formulas on a fine tessellation.
    ObjectShape shape;
    shape.kind = OutlineKind::RoundedPolygon;
    shape.radius = 0.003;
    shape.vertices = {{0.0, 0.0}, {0.04, 0.0}, {0.04, 0.03}, {0.02, 0.012}, {0.0, 0.03}};
    shape.placement = {0.01, -0.02, 0.3};
    ObjectShape local = shape;
    local.placement = Pose2{};
    const std::vector<Eigen::Vector2d> poly = ObjectOutline(local, Pose2{}).tessellate(1e-10);
    double area = 0.0;
    Eigen::Vector2d first = Eigen::Vector2d::Zero();
    double polar = 0.0;
    for (std::size_t k = 0; k < poly.size(); ++k) {
        const Eigen::Vector2d& a = poly[k];
        const Eigen::Vector2d& b = poly[(k + 1) % poly.size()];
        const double c = a.x() * b.y() - a.y() * b.x();
        area += c / 2.0;
        first += c * (a + b) / 6.0;
        polar += c * (a.squaredNorm() + a.dot(b) + b.squaredNorm()) / 12.0;
    }
    const RegionMoments m = regionMoments(shape);
    EXPECT_NEAR(m.area, area, 1e-6 * area);
    EXPECT_NEAR((m.first - first).norm(), 0.0, 1e-6 * first.norm());
    EXPECT_NEAR(m.polar, polar, 1e-6 * polar);
}

// The Stanford grasping course's planar trapezoid: three contacts with mu = 0.5 do not close it.
TEST(ForceClosure, TheStanfordTrapezoidIsNotForceClosed)
{
    const std::vector<PlanarContact> contacts = {onSurface(-2.0, 0.0, 5.0 * pi / 4.0, 0.5),
                                                 onSurface(0.0, -1.0, -pi / 2.0, 0.5),
                                                 onSurface(2.0, 0.0, -pi / 4.0, 0.5)};
    const GraspQuality q = contactQuality(contacts, Eigen::Vector2d::Zero(), 1.0);
    EXPECT_FALSE(q.forceClosure) << q.error;
    EXPECT_EQ(q.epsilonL1, 0.0);
    EXPECT_NE(q.error.find("no combination of contact forces resists a load"), std::string::npos) << q.error;
    // With enough friction the same three contacts close it.
    std::vector<PlanarContact> sticky = contacts;
    for (PlanarContact& c : sticky) {
        c.friction = 2.0;
    }
    EXPECT_TRUE(contactQuality(sticky, Eigen::Vector2d::Zero(), 1.0).forceClosure);
}

TEST(ForceClosure, FrictionlessContactsOnADiscNeverClose)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> angle(0.0, 2.0 * pi);
    for (int trial = 0; trial < 50; ++trial) {
        std::vector<PlanarContact> contacts;
        for (int k = 0; k < 3 + trial % 6; ++k) {
            const double a = angle(rng);
            contacts.push_back(onSurface(0.02 * std::cos(a), 0.02 * std::sin(a), a));
        }
        const GraspQuality q = contactQuality(contacts, Eigen::Vector2d::Zero(), 0.02 / std::sqrt(2.0));
        EXPECT_FALSE(q.forceClosure) << "trial " << trial;
        EXPECT_NE(q.error.find("span only a plane: no combination of contact forces resists a pure moment"),
                  std::string::npos)
            << q.error;
    }
}

TEST(ForceClosure, ASquareNeedsTwoMoreFrictionlessContactsThanItsFourMidpoints)
{
    std::vector<PlanarContact> contacts = {onSurface(1.0, 0.0, 0.0), onSurface(-1.0, 0.0, pi),
                                           onSurface(0.0, 1.0, pi / 2.0), onSurface(0.0, -1.0, -pi / 2.0)};
    const GraspQuality four = contactQuality(contacts, Eigen::Vector2d::Zero(), 1.0);
    EXPECT_FALSE(four.forceClosure); // it turns freely: every normal passes through the centre
    contacts.push_back(onSurface(1.0, 0.5, 0.0));
    contacts.push_back(onSurface(1.0, -0.5, 0.0));
    const GraspQuality six = contactQuality(contacts, Eigen::Vector2d::Zero(), 1.0);
    EXPECT_TRUE(six.forceClosure) << six.error;
    EXPECT_GT(six.epsilonL1, 0.0);
    ASSERT_TRUE(six.epsilonLInfinity.has_value());
    EXPECT_GE(*six.epsilonLInfinity, six.epsilonL1); // the L-infinity set holds the L1 set
}

// Epsilon against the hull by plane enumeration (no hull algorithm), both norms, on random
// contact sets round random convex objects; the sampled sphere bounds it from above.
TEST(Epsilon, MatchesBruteForceOnRandomContacts)
{
    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int closed = 0;
    int comparedLInfinity = 0;
    for (int trial = 0; trial < 60; ++trial) {
        const int n = 3 + trial % 3; // 3 to 5 contacts
        const double a = 0.02 + 0.02 * unit(rng);
        const double b = 0.01 + 0.02 * unit(rng);
        std::vector<PlanarContact> contacts;
        for (int k = 0; k < n; ++k) {
            // On an ellipse, pushing along its inward normal, friction 0 to 0.8.
            const double t = 2.0 * pi * (k + 0.8 * unit(rng)) / n;
            const Eigen::Vector2d p(a * std::cos(t), b * std::sin(t));
            const Eigen::Vector2d outward = Eigen::Vector2d(p.x() / (a * a), p.y() / (b * b)).normalized();
            contacts.push_back({p, -outward, trial % 4 == 0 ? 0.0 : 0.8 * unit(rng), {}});
        }
        const double rho = std::sqrt((a * a + b * b) / 4.0);
        const GraspQuality q = contactQuality(contacts, Eigen::Vector2d::Zero(), rho);
        const auto c = cones(contacts, rho);
        std::vector<Eigen::Vector3d> edges;
        for (const auto& cone : c) {
            edges.insert(edges.end(), cone.begin(), cone.end());
        }
        const double l1 = bruteForceEpsilon(edges);
        EXPECT_NEAR(q.epsilonL1, l1, 1e-9 * std::max(1.0, l1)) << "trial " << trial;
        EXPECT_EQ(q.forceClosure, l1 > 1e-9) << "trial " << trial << ": " << q.error;
        if (!q.forceClosure) {
            continue;
        }
        ++closed;
        const double sampled = sampledEpsilon(edges, 20000);
        EXPECT_GE(sampled, q.epsilonL1 - 1e-12);
        EXPECT_LE(sampled, q.epsilonL1 + 0.02);
        ASSERT_TRUE(q.epsilonLInfinity.has_value());
        if (n <= 4) { // 3^4 points of the Minkowski sum: the O(n^4) enumeration stays quick
            const double linf = bruteForceEpsilon(minkowskiPoints(c));
            EXPECT_NEAR(*q.epsilonLInfinity, linf, 1e-9 * std::max(1.0, linf)) << "trial " << trial;
            ++comparedLInfinity;
        }
    }
    EXPECT_GE(closed, 20) << "too few force-closed random grasps to compare epsilon on";
    EXPECT_GE(comparedLInfinity, 10) << "too few force-closed random grasps to compare epsilon_inf on";
}

// On the editor's grasps, the frictionless edge wrenches are contactWrenches' unit wrenches, of opposite sign: one
// placement of the contacts for the stiffness analysis and the quality.
TEST(GraspQuality, FrictionlessEdgesAreTheAnalysisContactWrenches)
{
    const auto examples = test::exampleGrasps();
    ASSERT_GE(examples.size(), 5u);
    for (auto [name, g] : examples) {
        for (Finger& f : g.fingers) { // without friction: an edge per contact (the pinch has friction)
            for (Contact& c : f.baseContacts) {
                c.friction = 0.0;
            }
            for (Joint& j : f.joints) {
                for (Contact& c : j.link.contacts) {
                    c.friction = 0.0;
                }
            }
        }
        const GraspQuality q = graspQuality(g, {.torqueOrigin = Eigen::Vector2d::Zero(), .characteristicLength = 1.0});
        const ContactWrenches w = contactWrenches(g);
        ASSERT_EQ(static_cast<int>(q.edges.size()), w.count());
        for (int k = 0; k < w.count(); ++k) {
            // G^fs is the derivative of the energy: minus the wrench the contacts apply to the object.
            EXPECT_LT((q.edges[static_cast<std::size_t>(k)] + w.unit.col(k)).norm(), 1e-14) << name << " " << k;
        }
    }
    // Closure and epsilon of every example, against the brute force on its edges.
    for (const auto& [name, g] : examples) {
        const GraspQuality q = graspQuality(g);
        const double l1 = bruteForceEpsilon(q.edges);
        EXPECT_NEAR(q.epsilonL1, l1, 1e-9) << name;
        EXPECT_EQ(q.forceClosure, l1 > 1e-9) << name << ": " << q.error;
        EXPECT_EQ(q.error.empty(), q.forceClosure) << name;
    }
    const GraspQuality paper = graspQuality(test::paperExample());
    // The torque origin defaults to the outline's centroid and rho to its radius of gyration.
    const Grasp g = test::paperExample();
    EXPECT_NEAR(paper.characteristicLength, regionMoments(g.objectShape).radiusOfGyration(), 1e-15);
}

// One or two frictionless contacts give one or two edge wrenches: never force-closed, with the
// load they cannot resist named (the check of a flat set read a third singular value that two
// wrenches do not have).
TEST(ForceClosure, OneOrTwoFrictionlessContactsAreNeverClosed)
{
    const PlanarContact left{{-0.01, 0.0}, {1.0, 0.0}, 0.0, {}};
    const PlanarContact right{{0.01, 0.0}, {-1.0, 0.0}, 0.0, {}};
    for (const std::vector<PlanarContact>& contacts :
         {std::vector<PlanarContact>{left}, std::vector<PlanarContact>{left, right}}) {
        const GraspQuality q = contactQuality(contacts, Eigen::Vector2d::Zero(), 0.01);
        EXPECT_FALSE(q.forceClosure) << contacts.size();
        EXPECT_EQ(q.epsilonL1, 0.0);
        EXPECT_NE(q.error.find("span only a plane"), std::string::npos) << q.error;
        EXPECT_EQ(q.edges.size(), contacts.size());
    }
    // With friction the antipodal pair is closed: the line between them lies in both cones.
    const GraspQuality pinch = contactQuality(
        {{{-0.01, 0.0}, {1.0, 0.0}, 0.5, {}}, {{0.01, 0.0}, {-1.0, 0.0}, 0.5, {}}}, Eigen::Vector2d::Zero(), 0.01);
    EXPECT_TRUE(pinch.forceClosure) << pinch.error;
}
