// The link surface (pads), placing a contact by geometry, and closing the hand onto the outline.
#include "collision/CloseHand.h"
#include "ExampleProjects.h"
#include "LayoutTestGrasps.h"
#include "TestGrasps.h"
#include "collision/LayoutFinding.h"
#include "geometry/FingerMirror.h"
#include "geometry/LinkSurface.h"
#include "geometry/ObjectOutline.h"
#include "geometry/PlaceContact.h"
#include "geometry/PlacedContacts.h"
#include "mechanics/Analysis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace prehensile;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

Eigen::Vector2d perp(const Eigen::Vector2d& v)
{
    return {-v.y(), v.x()};
}

/// Least signed distance of the pad's surface by brute force: 20,001 points along it.
double sampledPadGap(const PadSurface& pad, const ObjectOutline& outline)
{
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 20000; ++i) {
        best = std::min(best, outline.signedDistance(pad.pointAt(-pad.halfWidth + 2.0 * pad.halfWidth * i / 20000)));
    }
    return best;
}

ObjectShape randomConvexShape(std::mt19937& rng, int kind)
{
    std::uniform_real_distribution<double> size(0.01, 0.04);
    ObjectShape s;
    switch (kind % 4) {
    case 0:
        s.kind = OutlineKind::Circle;
        s.radius = size(rng);
        break;
    case 1:
        s.kind = OutlineKind::Ellipse;
        s.semiAxisX = size(rng);
        s.semiAxisY = size(rng);
        break;
    case 2:
        s.kind = OutlineKind::Stadium;
        s.radius = size(rng) * 0.5;
        s.length = size(rng);
        break;
    default:
        s.kind = OutlineKind::RoundedPolygon;
        s.radius = 0.003;
        s.vertices = {{0.03, -0.02}, {0.02, 0.025}, {-0.025, 0.02}, {-0.02, -0.03}};
        break;
    }
    s.placement = {std::uniform_real_distribution<double>(-0.01, 0.01)(rng),
                   std::uniform_real_distribution<double>(-0.01, 0.01)(rng),
                   std::uniform_real_distribution<double>(-3.0, 3.0)(rng)};
    return s;
}

/// A palm (base) contact whose pad is tangent to the outline at the outline point q(t), the
/// touch an arc length s0 from the contact point: placing it must move the contact to q.
struct TangentCase {
    Grasp grasp;
    OutlinePoint touch;
};

TangentCase tangentPalmContact(std::mt19937& rng, int kind, int padKind)
{
    TangentCase c;
    Grasp& g = c.grasp;
    g.objectShape = randomConvexShape(rng, kind);
    const ObjectOutline outline(g);
    c.touch = outline.pointAt(std::uniform_real_distribution<double>(0.0, outline.parameterEnd())(rng));
    const double offset = std::uniform_real_distribution<double>(0.002, 0.01)(rng);
    double kappaF = 0.0;
    if (padKind == 0) {
        kappaF = std::uniform_real_distribution<double>(50.0, 400.0)(rng);
    } else if (padKind == 2 &&
               (g.objectShape.kind == OutlineKind::Circle || g.objectShape.kind == OutlineKind::Ellipse)) {
        // A cup less curved than the object where it touches (kappa_o + kappa_f > 0); only on
        // outlines curved everywhere, since a cup tangent to a flat stretch would cut into it.
        kappaF = -std::uniform_real_distribution<double>(0.1, 0.5)(rng) * c.touch.curvature;
    }
    PadSurface pad;
    pad.curvature = kappaF;
    pad.halfWidth = 0.5 * offset;
    if (kappaF != 0.0) {
        pad.halfWidth = std::min(pad.halfWidth, 0.5 * std::numbers::pi / std::abs(kappaF));
    }
    const double s0 = std::uniform_real_distribution<double>(-0.8, 0.8)(rng) * pad.halfWidth;
    // The pad normal at s0 is -n_o; back along the arc to the contact point.
    const Eigen::Vector2d nAtTouch = -c.touch.normal;
    const double phi = kappaF * s0;
    const Eigen::Vector2d n = std::cos(phi) * nAtTouch - std::sin(phi) * perp(nAtTouch);
    pad.normal = n;
    pad.point = Eigen::Vector2d::Zero();
    const Eigen::Vector2d p = c.touch.point - pad.pointAt(s0);
    // The palm frame: the contact at (0, offset) on its left side with tilt `tilt`.
    const double tilt = std::uniform_real_distribution<double>(-0.5, 0.5)(rng);
    const double theta = std::atan2(n.y(), n.x()) - std::numbers::pi / 2.0 - tilt;
    const Eigen::Vector2d origin = p - Eigen::Vector2d(-std::sin(theta), std::cos(theta)) * offset;
    Finger f;
    f.name = "palm";
    f.base = {origin.x(), origin.y(), theta};
    f.baseContacts.push_back(test::layoutContact(0.0, Side::Left, offset, kappaF, 1.0, 1.0));
    f.baseContacts.back().normalTilt = tilt;
    g.fingers.push_back(f);
    return c;
}

/// The paper example with every joint opened (turned against its closing direction) by `by`.
Grasp openedPaperExample(double by)
{
    Grasp g = test::paperExampleWithOutline();
    for (Finger& f : g.fingers) {
        for (std::size_t j = 0; j < f.joints.size(); ++j) {
            f.joints[j].initialValue -= closingDirection(f, j) * by;
        }
    }
    return g;
}

double jointDistance(const Grasp& a, const Grasp& b)
{
    double d = 0.0;
    for (std::size_t f = 0; f < a.fingers.size(); ++f) {
        for (std::size_t j = 0; j < a.fingers[f].joints.size(); ++j) {
            d = std::max(d, std::abs(a.fingers[f].joints[j].initialValue - b.fingers[f].joints[j].initialValue));
        }
    }
    return d;
}

/// Largest difference of any contact parameter or force between two grasps of the same shape.
double contactDistance(const Grasp& a, const Grasp& b)
{
    const auto pa = placedContacts(a);
    const auto pb = placedContacts(b);
    EXPECT_EQ(pa.size(), pb.size());
    double d = 0.0;
    for (std::size_t k = 0; k < std::min(pa.size(), pb.size()); ++k) {
        const Contact& x = *pa[k].contact;
        const Contact& y = *pb[k].contact;
        d = std::max({d, std::abs(x.position - y.position), std::abs(x.surfaceOffset - y.surfaceOffset),
                      std::abs(x.normalTilt - y.normalTilt), std::abs(x.normalForce - y.normalForce) / 1e3,
                      std::abs(x.kappaObject - y.kappaObject) / 1e3});
    }
    return d;
}

} // namespace

TEST(LinkSurface, PadCurveHasItsCurvatureAndNormal)
{
    // The pad's curve is parametrised by arc length, its normal is perpendicular to it, and it
    // turns at the rate kappa_f: central differences with h = 1e-6 m, whose error is
    // h^2 kappa^2 / 6 = 1.5e-8 in the length at kappa = 300 1/m, hence 1e-7.
    for (const double kappa : {300.0, 1e-9, 0.0, -40.0}) {
        PadSurface pad;
        pad.point = {0.01, 0.02};
        pad.normal = Eigen::Vector2d(std::cos(0.7), std::sin(0.7));
        pad.curvature = kappa;
        pad.halfWidth = 0.004;
        for (const double s : {-0.003, 0.0, 0.002}) {
            const double h = 1e-6;
            const Eigen::Vector2d d = (pad.pointAt(s + h) - pad.pointAt(s - h)) / (2.0 * h);
            EXPECT_NEAR(d.norm(), 1.0, 1e-7);
            EXPECT_NEAR(d.dot(pad.normalAt(s)), 0.0, 1e-7);
            const Eigen::Vector2d dn = (pad.normalAt(s + h) - pad.normalAt(s - h)) / (2.0 * h);
            // d n / d s = -kappa d p / d s for this orientation (n = Rot(kappa s) n0).
            EXPECT_NEAR(dn.dot(d), kappa, 1e-6 * std::max(1.0, std::abs(kappa)));
        }
        EXPECT_NEAR((pad.pointAt(0.0) - pad.point).norm(), 0.0, 1e-18);
    }
}

TEST(LinkSurface, PadGapMatchesBruteForceOnRandomOutlines)
{
    // The exact least signed distance of a pad agrees with 20,001 samples along it: the samples
    // are 2e-7 m apart at most, so they miss the minimum by at most kappa (1e-7)^2 ~ 1e-11 m.
    std::mt19937 rng(11);
    for (int trial = 0; trial < 200; ++trial) {
        Grasp g;
        g.objectShape = randomConvexShape(rng, trial);
        const ObjectOutline outline(g);
        // A pad near the outline: from 1 mm into it to 5 mm out, turned up to 0.3 rad.
        const OutlinePoint q =
            outline.pointAt(std::uniform_real_distribution<double>(0.0, outline.parameterEnd())(rng));
        const double turn = std::uniform_real_distribution<double>(-0.3, 0.3)(rng);
        PadSurface pad;
        pad.normal = -(std::cos(turn) * q.normal + std::sin(turn) * perp(q.normal));
        pad.point = q.point + std::uniform_real_distribution<double>(-0.001, 0.005)(rng) * q.normal;
        const int kind = trial % 3;
        pad.curvature = kind == 0 ? 200.0 : (kind == 1 ? 0.0 : -10.0);
        pad.halfWidth = 0.004;
        const SurfaceGap exact = padGap(pad, outline);
        const double sampled = sampledPadGap(pad, outline);
        EXPECT_LE(exact.gap, sampled + 1e-12) << "trial " << trial;
        EXPECT_NEAR(exact.gap, sampled, 1e-10) << "trial " << trial;
        EXPECT_NEAR(outline.signedDistance(exact.point), exact.gap, 1e-12);
    }
}

TEST(PlaceContact, MovesATangentPadsContactToTheTouchPoint)
{
    // Pads built tangent to the outline a random arc length from their contact point: the placed
    // contact lies on the outline at the tangent point to 1e-9 m, its normal opposite the
    // outline's to 1e-9, and kappa_o is the outline's curvature there.
    std::mt19937 rng(5);
    int placed = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const TangentCase c = tangentPalmContact(rng, trial, trial % 3);
        const ContactRef ref{0, -1, 0};
        const ContactOnOutline r = placeContactOnOutline(c.grasp, ref);
        ASSERT_TRUE(r.contact) << "trial " << trial << ": " << r.message;
        Grasp after = c.grasp;
        *contactAt(after, ref) = *r.contact;
        const PlacedContact pc = placedContacts(after).front();
        if (r.contact->kappaFinger == 0.0 && c.touch.curvature == 0.0) {
            // A flat pad on a flat stretch touches all along: the contact stays on the outline.
            EXPECT_LT(std::abs(ObjectOutline(after).signedDistance(pc.point())), 1e-9) << "trial " << trial;
        } else {
            EXPECT_LT((pc.point() - c.touch.point).norm(), 1e-9) << "trial " << trial;
        }
        EXPECT_LT((pc.normal() + c.touch.normal).norm(), 1e-9) << "trial " << trial;
        EXPECT_NEAR(r.contact->kappaObject, c.touch.curvature, 1e-6 * std::max(1.0, std::abs(c.touch.curvature)));
        EXPECT_NEAR(r.touch.gap, 0.0, 1e-12);
        ++placed;
    }
    EXPECT_EQ(placed, 300);
}

TEST(PlaceContact, ReportsAPadThatDoesNotReach)
{
    Grasp g = test::paperExampleWithOutline();
    g.objectPose.y += 0.001;
    const ContactOnOutline r = placeContactOnOutline(g, {0, 0, 0});
    EXPECT_FALSE(r.contact);
    EXPECT_NE(r.message.find("fingers[0].joints[0].contacts[0]"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("does not reach"), std::string::npos) << r.message;
    g.objectPose.y -= 0.002;
    const ContactOnOutline in = placeContactOnOutline(g, {0, 0, 0});
    EXPECT_FALSE(in.contact);
    EXPECT_NE(in.message.find("into the object"), std::string::npos) << in.message;
}

TEST(PlaceContact, LeavesThePaperExampleAsItIs)
{
    const Grasp g = test::paperExampleWithOutline();
    for (const PlacedContact& pc : placedContacts(g)) {
        const ContactOnOutline r = placeContactOnOutline(g, pc.ref);
        ASSERT_TRUE(r.contact) << r.message;
        EXPECT_NEAR(r.contact->position, pc.contact->position, 1e-12);
        EXPECT_NEAR(r.contact->surfaceOffset, pc.contact->surfaceOffset, 1e-12);
        EXPECT_NEAR(r.contact->normalTilt, pc.contact->normalTilt, 1e-12);
        EXPECT_NEAR(r.contact->kappaObject, 100.0, 1e-9);
    }
}

TEST(ClosingDirection, FollowsTheSideTheContactsFace)
{
    const Grasp g = test::paperExample();
    EXPECT_EQ(closingDirection(g.fingers[0], 0), 1); // contacts on the left: counter-clockwise
    EXPECT_EQ(closingDirection(g.fingers[0], 1), 1);
    EXPECT_EQ(closingDirection(g.fingers[1], 0), -1);
    EXPECT_EQ(closingDirection(g.fingers[1], 1), -1);
    Finger f = g.fingers[1];
    f.joints[0].closingDirection = 1;
    EXPECT_EQ(closingDirection(f, 0), 1);
}

TEST(CloseHand, ClosesTheOpenedPaperExampleBackToItsPosture)
{
    const Grasp opened = openedPaperExample(20.0 * deg);
    const CloseHandResult r = closeHand(opened);
    ASSERT_TRUE(r.ok()) << (r.problems.empty() ? "" : r.problems.front());
    const Grasp& closed = *r.grasp;
    const Grasp paper = test::paperExampleWithOutline();
    EXPECT_LT(jointDistance(closed, paper), 1e-6);
    EXPECT_NEAR(closed.fingers[0].joints[0].initialValue, 45.0 * deg, 1e-6);
    EXPECT_NEAR(closed.fingers[0].joints[1].initialValue, 90.0 * deg, 1e-6);
    EXPECT_NEAR(closed.fingers[1].joints[0].initialValue, 135.0 * deg, 1e-6);
    EXPECT_NEAR(closed.fingers[1].joints[1].initialValue, -90.0 * deg, 1e-6);
    // H^fs of eq. (41) to 1e-6 relative (the values of the brute force in docs/paper-notes.md).
    const Analysis a = analyze(closed);
    ASSERT_TRUE(a.valid()) << a.reason;
    EXPECT_EQ(a.verdict, Verdict::Stable);
    EXPECT_NEAR(a.stiffness(0, 0), 620.704239, 1e-6 * 620.704239);
    EXPECT_NEAR(a.stiffness(1, 1), 630.146174, 1e-6 * 630.146174);
    EXPECT_NEAR(a.stiffness(0, 2), -0.0916309, 1e-6 * 0.0916309 + 1e-9);
    EXPECT_NEAR(a.stiffness(2, 2), 0.0064461, 1e-6);
    EXPECT_LT(a.wrench.norm(), 1e-9);
    EXPECT_FALSE(hasErrors(checkLayout(closed)));
    for (const ClosedJoint& j : r.joints) {
        EXPECT_TRUE(j.touched) << jointPath(j.finger, j.joint);
        EXPECT_NEAR(std::abs(j.to - j.from), 20.0 * deg, 1e-6) << jointPath(j.finger, j.joint);
    }
}

TEST(CloseHand, AnySqueezeIsBalancedToTheAnalysisTolerance)
{
    // `close --squeeze 1e-12` wrote a grasp that was "not in equilibrium": scaling kept the
    // balance's rounding (1e-16 N) while the forces went to 1e-13 N. Balanced forces now scale
    // whole: from 1e-270 to 1e150 N the closed grasp is in equilibrium, with the squeeze's total.
    const Grasp opened = openedPaperExample(20.0 * deg);
    for (int e = -270; e <= 150; e += 10) {
        CloseHandOptions o;
        o.squeeze = std::pow(10.0, e);
        const CloseHandResult r = closeHand(opened, o);
        ASSERT_TRUE(r.ok()) << "1e" << e << ": " << (r.problems.empty() ? "" : r.problems.front());
        const Analysis a = analyze(*r.grasp);
        EXPECT_TRUE(a.inEquilibrium) << "1e" << e << ": " << a.reason;
        double total = 0.0;
        for (const Finger& f : r.grasp->fingers) {
            for (const Joint& j : f.joints) {
                for (const Contact& c : j.link.contacts) {
                    total += c.normalForce;
                }
            }
        }
        EXPECT_NEAR(total, o.squeeze, 1e-12 * o.squeeze) << "1e" << e;
    }
    // Below where a force stays a normal double with room for its products: refused in words,
    // naming the smallest squeeze.
    CloseHandOptions tiny;
    tiny.squeeze = 1e-300;
    const CloseHandResult r = closeHand(opened, tiny);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.problems.front().rfind("forces: a squeeze of 1e-300 N leaves a normal force of 2.5e-301 N, below "
                                       "1e-280 N, where a double no longer keeps the forces balanced to their "
                                       "relative precision; squeeze at least 4e-280 N",
                                       0),
              0u)
        << r.problems.front();
}

TEST(CloseHand, ClosingAClosedExampleChangesNothing)
{
    // Every shipped example with an outline is closed already: closing it moves no joint and no
    // contact by more than 1e-9 (m, rad) and no force by more than 1e-6 N.
    int closedExamples = 0;
    for (const auto& [name, grasp] : test::exampleGrasps()) {
        if (grasp.objectShape.kind == OutlineKind::None) {
            continue;
        }
        const CloseHandResult r = closeHand(grasp);
        ASSERT_TRUE(r.ok()) << name << ": " << (r.problems.empty() ? "" : r.problems.front());
        EXPECT_LT(jointDistance(*r.grasp, grasp), 1e-9) << name;
        EXPECT_LT(contactDistance(*r.grasp, grasp), 1e-9) << name;
        EXPECT_EQ(r.createdContacts, 0) << name;
        ++closedExamples;
    }
    EXPECT_EQ(closedExamples, 17); // every shipped example has an outline
}

TEST(CloseHand, ClosesAPrismaticGripper)
{
    std::vector<std::pair<std::string, Grasp>> examples = test::exampleGrasps();
    const auto found = std::find_if(examples.begin(), examples.end(),
                                    [](const auto& e) { return e.first == "parallel-gripper.grasp.json"; });
    ASSERT_NE(found, examples.end());
    Grasp opened = found->second;
    ASSERT_EQ(opened.fingers[0].joints[0].type, JointType::Prismatic);
    for (Finger& f : opened.fingers) {
        f.joints[0].initialValue -= closingDirection(f, 0) * 0.007; // 7 mm open
    }
    const CloseHandResult r = closeHand(opened);
    ASSERT_TRUE(r.ok()) << (r.problems.empty() ? "" : r.problems.front());
    EXPECT_LT(jointDistance(*r.grasp, found->second), 1e-9);
    EXPECT_LT(contactDistance(*r.grasp, found->second), 1e-9);
}

TEST(CloseHand, ClosesConcavePadsOntoADisc)
{
    // Two one-link fingers either side of a disc of radius 20 mm (kappa_o = 50 1/m), each with a
    // cup of kappa_f = -20 1/m whose normal passes through the disc's centre when the link
    // stands upright (q0 = 90 deg): opened by 15 degrees, each closes back to upright, where the
    // cup is tangent to the disc at its middle and the two forces are collinear.
    Grasp g;
    g.objectShape.kind = OutlineKind::Circle;
    g.objectShape.radius = 0.02;
    for (int i = 0; i < 2; ++i) {
        const double m = i == 0 ? 1.0 : -1.0;
        Finger f;
        f.name = i == 0 ? "right" : "left";
        f.base = {0.025 * m, -0.03, 0.0};
        Joint j = test::layoutJoint((90.0 - 15.0 * m) * deg, 0.05, 0.008);
        j.link.contacts.push_back(
            test::layoutContact(0.03, i == 0 ? Side::Left : Side::Right, 0.005, -20.0, 50.0, 2.0));
        f.joints.push_back(j);
        g.fingers.push_back(f);
    }
    const CloseHandResult r = closeHand(g);
    ASSERT_TRUE(r.ok()) << (r.problems.empty() ? "" : r.problems.front());
    const ObjectOutline outline(*r.grasp);
    for (const PlacedContact& pc : placedContacts(*r.grasp)) {
        const OutlinePoint q = outline.closestPoint(pc.point());
        EXPECT_LT(std::abs(q.signedDistance), 1e-9);
        EXPECT_LT((pc.normal() + q.normal).norm(), 1e-9);
        EXPECT_NEAR(pc.contact->kappaObject, 50.0, 1e-9);
        EXPECT_NEAR(std::abs(pc.point().x()), 0.02, 1e-9);
        EXPECT_NEAR(pc.point().y(), 0.0, 1e-9);
    }
    EXPECT_NEAR(r.grasp->fingers[0].joints[0].initialValue, 90.0 * deg, 1e-9);
    EXPECT_NEAR(r.grasp->fingers[1].joints[0].initialValue, 90.0 * deg, 1e-9);
    EXPECT_FALSE(hasErrors(checkLayout(*r.grasp)));
    // A frictionless disc is free to turn about its centre, so only the equilibrium is asserted.
    EXPECT_LT(analyze(*r.grasp).wrench.norm(), 1e-9);
}

TEST(CloseHand, ReportsAPadThatTouchesWithItsEdge)
{
    // The same cups, but the right one 8 mm lower on its link: its rim meets the disc first.
    Grasp g;
    g.objectShape.kind = OutlineKind::Circle;
    g.objectShape.radius = 0.02;
    Finger f;
    f.name = "right";
    f.base = {0.025, -0.03, 0.0};
    Joint j = test::layoutJoint(75.0 * deg, 0.05, 0.008);
    j.link.contacts.push_back(test::layoutContact(0.022, Side::Left, 0.005, -20.0, 50.0, 2.0));
    f.joints.push_back(j);
    g.fingers.push_back(f);
    CloseHandOptions options;
    options.balance = false;
    const CloseHandResult r = closeHand(g, options);
    ASSERT_FALSE(r.problems.empty());
    EXPECT_NE(r.problems.front().find("edge of its pad"), std::string::npos) << r.problems.front();
    EXPECT_NE(r.problems.front().find("fingers[0].joints[0].contacts[0]"), std::string::npos) << r.problems.front();
}

TEST(CloseHand, ReportsAFingerThatCannotReach)
{
    Grasp g = test::paperExampleWithOutline();
    g.fingers[1].base.x = -0.2; // 190 mm to the left: its 60 mm of links cannot reach
    const CloseHandResult r = closeHand(g);
    EXPECT_FALSE(r.ok());
    ASSERT_FALSE(r.problems.empty());
    bool named = false;
    for (const std::string& p : r.problems) {
        named =
            named || (p.find("fingers[1] (left)") != std::string::npos && p.find("cannot reach") != std::string::npos);
    }
    EXPECT_TRUE(named) << r.problems.front();
    // The finger that cannot reach keeps its joints.
    EXPECT_EQ(r.grasp->fingers[1].joints[0].initialValue, g.fingers[1].joints[0].initialValue);
}

TEST(CloseHand, ReportsLinksThatWouldCollide)
{
    // Both fingers' bases under the object's middle, the right finger's links crossing the left's
    // path: closing the left finger runs into the right one before the object.
    Grasp g = test::paperExampleWithOutline();
    g.fingers[0].base = {-0.002, -0.01, 0.0};
    g.fingers[0].joints[0].initialValue = 100.0 * deg;
    g.fingers[0].joints[1].initialValue = 80.0 * deg;
    g.fingers[1].base = {0.004, -0.01, 0.0};
    g.fingers[1].joints[0].initialValue = 10.0 * deg;
    g.fingers[1].joints[1].initialValue = 0.0;
    const CloseHandResult r = closeHand(g);
    EXPECT_FALSE(r.ok());
    bool collision = false;
    for (const std::string& p : r.problems) {
        collision = collision || p.find("before the object") != std::string::npos;
    }
    EXPECT_TRUE(collision) << (r.problems.empty() ? "no problem" : r.problems.front());
}

TEST(CloseHand, CreatesAContactWhereALinkTouchesWithNone)
{
    Grasp g = test::paperExampleWithOutline();
    g.fingers[0].joints[1].link.contacts.clear();
    g.fingers[0].joints[1].initialValue -= 10.0 * deg;
    g.fingers[0].joints[1].closingDirection = 1;
    const CloseHandResult r = closeHand(g);
    EXPECT_EQ(r.createdContacts, 1);
    ASSERT_EQ(r.grasp->fingers[0].joints[1].link.contacts.size(), 1u);
    const Contact& c = r.grasp->fingers[0].joints[1].link.contacts.front();
    EXPECT_EQ(c.side, Side::Left);
    EXPECT_NEAR(c.surfaceOffset, 0.004, 1e-9); // on the box face
    EXPECT_TRUE(c.kappaObjectFromOutline);
    const ObjectOutline outline(*r.grasp);
    for (const PlacedContact& pc : placedContacts(*r.grasp)) {
        EXPECT_LT(std::abs(outline.signedDistance(pc.point())), 1e-9);
    }
}

TEST(KeepFingersClosed, FollowsAMovedObjectAndComesBack)
{
    // The paper example's object moved 0.5 mm right and 0.3 mm up: the fingers follow it (every
    // contact on the outline with opposite normals, 1e-9), the forces balance to the same total
    // (8 N); moved back, the paper's posture returns to 1e-9 rad (two joints, two contacts a
    // finger: the tangency conditions fix the posture).
    const Grasp paper = test::paperExampleWithOutline();
    Grasp moved = paper;
    moved.objectPose.x += 0.0005;
    moved.objectPose.y += 0.0003;
    const CloseHandResult r = keepFingersClosed(moved);
    ASSERT_TRUE(r.ok()) << (r.problems.empty() ? "" : r.problems.front());
    const ObjectOutline outline(*r.grasp);
    double total = 0.0;
    for (const PlacedContact& pc : placedContacts(*r.grasp)) {
        const OutlinePoint q = outline.closestPoint(pc.point());
        EXPECT_LT(std::abs(q.signedDistance), 1e-9);
        EXPECT_LT((pc.normal() + q.normal).norm(), 1e-9);
        total += pc.contact->normalForce;
    }
    EXPECT_NEAR(total, 8.0, 1e-9);
    EXPECT_GT(jointDistance(*r.grasp, paper), 1e-3); // it did move
    const Analysis a = analyze(*r.grasp);
    EXPECT_LT(a.wrench.norm(), 1e-9);
    EXPECT_FALSE(hasErrors(checkLayout(*r.grasp)));

    Grasp back = *r.grasp;
    back.objectPose = paper.objectPose;
    const CloseHandResult b = keepFingersClosed(back);
    ASSERT_TRUE(b.ok());
    EXPECT_LT(jointDistance(*b.grasp, paper), 1e-9);
    EXPECT_LT(contactDistance(*b.grasp, paper), 1e-9);
}

TEST(KeepFingersClosed, ReachesThePaperPostureFromEveryJointOpened20Degrees)
{
    // Far from touching (Newton on the tangency conditions, or closing when it does not converge).
    const Grasp opened = openedPaperExample(20.0 * deg);
    const CloseHandResult r = keepFingersClosed(opened);
    ASSERT_TRUE(r.ok()) << (r.problems.empty() ? "" : r.problems.front());
    EXPECT_LT(jointDistance(*r.grasp, test::paperExampleWithOutline()), 1e-6);
}

TEST(FingerMirror, TheRightFingerMirroredIsTheLeftOne)
{
    // The paper's left finger is the mirror image of its right one about the object's y axis:
    // mirrored, the right finger's contacts land where the left finger's are (1e-15 m), normals
    // too, and the analysis with it in place of the left finger is the paper's.
    const Grasp paper = test::paperExampleWithOutline();
    Grasp g = paper;
    g.fingers[1] = mirroredFinger(paper, paper.fingers[0]);
    g.fingers[1].name = paper.fingers[1].name;
    const auto a = placedContacts(g);
    const auto b = placedContacts(paper);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
        EXPECT_LT((a[k].point() - b[k].point()).norm(), 1e-15);
        EXPECT_LT((a[k].normal() - b[k].normal()).norm(), 1e-15);
    }
    EXPECT_LT((analyze(g).stiffness - analyze(paper).stiffness).norm(), 1e-10);
    // Mirroring twice gives the finger back.
    const Finger twice = mirroredFinger(paper, mirroredFinger(paper, paper.fingers[0]));
    EXPECT_NEAR(twice.base.x, paper.fingers[0].base.x, 1e-15);
    EXPECT_NEAR(std::remainder(twice.base.theta - paper.fingers[0].base.theta, 2.0 * std::numbers::pi), 0.0, 1e-15);
    EXPECT_EQ(twice.joints[0].link.contacts[0].side, paper.fingers[0].joints[0].link.contacts[0].side);
}

TEST(FingerMirror, MirrorsAboutATurnedObjectWithCoupledStiffness)
{
    // A random-ish finger about an object turned by 0.4 rad and off the origin: every contact
    // point and normal is the reflection of the original's, and S_p keeps its energy: the
    // mirrored grasp (object mirrored in place: a circle) has the mirrored H^fs.
    Grasp g;
    g.objectPose = {0.003, 0.02, 0.4};
    g.objectShape.kind = OutlineKind::Circle;
    g.objectShape.radius = 0.01;
    Finger f;
    f.base = {0.02, -0.01, 0.3};
    for (int k = 0; k < 3; ++k) {
        Joint j = test::layoutJoint(0.2 + 0.3 * k, 0.02, 0.006);
        Contact c = test::layoutContact(0.01, k % 2 == 0 ? Side::Left : Side::Right, 0.004, 150.0, 100.0, 1.0);
        c.normalTilt = 0.1 * (k + 1);
        c.surfaceStiffness << 500.0, 30.0, 2.0, 30.0, 400.0, 1.5, 2.0, 1.5, 10.0;
        j.link.contacts.push_back(c);
        f.joints.push_back(j);
    }
    const Finger m = mirroredFinger(g, f);
    const double phi = g.objectPose.theta + std::numbers::pi / 2.0;
    const Eigen::Vector2d o(g.objectPose.x, g.objectPose.y);
    const Eigen::Vector2d d(std::cos(phi), std::sin(phi));
    const auto reflect = [&](const Eigen::Vector2d& p) {
        return Eigen::Vector2d(o + 2.0 * (p - o).dot(d) * d - (p - o));
    };
    const auto reflectDirection = [&](const Eigen::Vector2d& v) { return Eigen::Vector2d(2.0 * v.dot(d) * d - v); };
    Grasp one = g;
    one.fingers = {f};
    Grasp other = g;
    other.fingers = {m};
    const auto a = placedContacts(one);
    const auto b = placedContacts(other);
    ASSERT_EQ(a.size(), 3u);
    for (std::size_t k = 0; k < a.size(); ++k) {
        EXPECT_LT((reflect(a[k].point()) - b[k].point()).norm(), 1e-15);
        EXPECT_LT((reflectDirection(a[k].normal()) - b[k].normal()).norm(), 1e-15);
    }
    // In the object frame the mirror takes (x, y, zeta) to (-x, y, -zeta): H^fs becomes D H D
    // with D = diag(-1, 1, -1), to rounding (1e-9 relative).
    const Analysis ha = analyze(one);
    const Analysis hb = analyze(other);
    ASSERT_TRUE(ha.valid()) << ha.reason;
    ASSERT_TRUE(hb.valid()) << hb.reason;
    const Eigen::Matrix3d dm = Eigen::Vector3d(-1.0, 1.0, -1.0).asDiagonal();
    EXPECT_LT((dm * ha.stiffness * dm - hb.stiffness).norm(), 1e-9 * ha.stiffness.norm());
}
