#include "design/HandTemplate.h"
#include "collision/LayoutFinding.h"
#include "collision/LayoutFindingFormat.h"
#include "io/ProjectFile.h"
#include "mechanics/Analysis.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>

using namespace prehensile;

namespace {

HandTemplateSpec acceptanceDisc()
{
    HandTemplateSpec s;
    s.fingers = 3;
    s.phalanges = 3;
    s.object = {TemplateObjectKind::Disc, 0.030, 0.0};
    s.contactModel = ContactModel::Rolling;
    s.friction = 0.5;
    return s;
}

HandTemplateSpec acceptanceEllipse()
{
    HandTemplateSpec s;
    s.fingers = 2;
    s.phalanges = 2;
    s.object = {TemplateObjectKind::Ellipse, 0.020, 0.0125};
    return s;
}

HandTemplateSpec acceptanceSquare()
{
    HandTemplateSpec s;
    s.fingers = 3;
    s.phalanges = 2;
    s.object = {TemplateObjectKind::RoundedSquare, 0.050, 0.005};
    return s;
}

/// The result holds what it says: analysed afresh, stable; checked afresh, no layout error and
/// every base on the palm; and it saves to a file that loads back to the same grasp.
void expectStableAndValid(const HandTemplateSpec& spec)
{
    const HandTemplateResult r = buildHandFromTemplate(spec);
    ASSERT_TRUE(r.ok()) << r.error;
    ASSERT_TRUE(r.grasp->palm.has_value());
    EXPECT_EQ(r.grasp->fingers.size(), static_cast<std::size_t>(spec.fingers));
    const Analysis a = analyze(*r.grasp);
    EXPECT_EQ(a.verdict, Verdict::Stable) << a.reason;
    const std::vector<LayoutFinding> findings = checkLayout(*r.grasp);
    EXPECT_FALSE(hasErrors(findings)) << layoutFindingsToText(findings);
    for (const LayoutFinding& f : findings) {
        EXPECT_NE(f.kind, FindingKind::BaseOffPalm) << f.message;
    }
    int contacts = 0;
    for (const Finger& f : r.grasp->fingers) {
        for (const Joint& j : f.joints) {
            for (const Contact& c : j.link.contacts) {
                EXPECT_EQ(c.model, spec.contactModel);
                EXPECT_EQ(c.friction, spec.friction);
                ++contacts;
            }
        }
    }
    EXPECT_GE(contacts, spec.fingers); // every finger touches
    const LoadResult back = parseProject(serializeProject(*r.grasp));
    ASSERT_TRUE(back.ok()) << back.error.message;
    EXPECT_EQ(*back.grasp, *r.grasp);
}

} // namespace

TEST(HandTemplate, ThreeFingersRoundADiscOfRadius30mmWithRollingContactsIsStableAndValid)
{
    expectStableAndValid(acceptanceDisc());
}

TEST(HandTemplate, TwoFingersOfTwoPhalangesRoundAnEllipseFrictionlessIsStableAndValid)
{
    expectStableAndValid(acceptanceEllipse());
}

TEST(HandTemplate, ThreeFingersRoundA50mmSquareWith5mmFilletsIsStableAndValid)
{
    expectStableAndValid(acceptanceSquare());
}

TEST(HandTemplate, AFrictionlessDiscSaysWhyNothingResistsTurningAndWhatFixesIt)
{
    HandTemplateSpec s = acceptanceDisc();
    s.contactModel = ContactModel::Sliding;
    s.friction = 0.0;
    const HandTemplateResult r = buildHandFromTemplate(s);
    EXPECT_FALSE(r.ok());
    EXPECT_NE(r.error.find("every contact normal passes through the disc's centre"), std::string::npos) << r.error;
    EXPECT_NE(r.error.find("rolling or sticking contacts with friction"), std::string::npos) << r.error;
}

TEST(HandTemplate, BadSpecsAreNamedWithTheirValues)
{
    HandTemplateSpec s = acceptanceDisc();
    s.fingers = 1;
    ASSERT_FALSE(validateHandTemplate(s).empty());
    EXPECT_EQ(validateHandTemplate(s).front(), "fingers: expected 2 to 8, got 1");
    s = acceptanceSquare();
    s.object.b = 0.03;
    ASSERT_FALSE(validateHandTemplate(s).empty());
    EXPECT_EQ(validateHandTemplate(s).front(),
              "rounded-square fillet radius: expected 0 up to half the side (0.025 m), got 0.03");
    s = acceptanceDisc();
    s.linkLengths = {0.02, -0.01};
    ASSERT_FALSE(validateHandTemplate(s).empty());
    EXPECT_EQ(validateHandTemplate(s).front(), "link length 2: expected a number > 0 m, got -0.01");
    s = acceptanceDisc();
    s.palmWidth = 0.05;
    ASSERT_FALSE(validateHandTemplate(s).empty());
    EXPECT_EQ(validateHandTemplate(s).front(),
              "palm width: 0.05 m leaves no room for the disc, which needs more than 0.06 m");
    // A bad spec builds nothing and says the same.
    const HandTemplateResult r = buildHandFromTemplate(s);
    EXPECT_FALSE(r.grasp.has_value());
    EXPECT_EQ(r.error, validateHandTemplate(s).front());
}

TEST(HandTemplate, TheOpenHandHasItsBasesOnThePalmAndNoContacts)
{
    const HandTemplateSpec s = acceptanceSquare();
    for (const TemplatePlacement& p : templatePlacements(s)) {
        const Grasp g = buildOpenHand(s, p);
        ASSERT_TRUE(g.palm.has_value());
        for (const Finger& f : g.fingers) {
            // On the plate's inner face: within rounding of it.
            EXPECT_LE(distanceToPalm(*g.palm, {f.base.x, f.base.y}), 1e-12);
            EXPECT_EQ(f.joints.size(), 2u);
            for (const Joint& j : f.joints) {
                EXPECT_TRUE(j.link.contacts.empty());
            }
        }
    }
}

// Round an object with straight sides each phalanx has a rounded pad and a rounded end on its
// closing side: the pad's arc stands the bulge out of the box face in its middle and meets the face
// 5 % from each end; the end's arc passes through both corners of the box's end. Round a disc the
// phalanges are flat unless a bulge is given; 0 makes them flat everywhere.
TEST(HandTemplate, PhalangesRoundAnObjectWithStraightSidesHaveRoundedPadsAndEnds)
{
    HandTemplateSpec s = acceptanceSquare();
    EXPECT_EQ(padBulgeOf(s), defaultPadBulge);
    const TemplatePlacement p = templatePlacements(s).front();
    const Grasp g = buildOpenHand(s, p);
    for (const Finger& f : g.fingers) {
        for (const Joint& j : f.joints) {
            const Link& link = j.link;
            ASSERT_EQ(link.profile.size(), 2u);
            const Side side = j.closingDirection > 0 ? Side::Left : Side::Right;
            const double h = 0.5 * link.thickness;
            const ProfileSegment& pad = link.profile[0];
            EXPECT_EQ(pad.side, side);
            EXPECT_DOUBLE_EQ(pad.surfaceOffset, h + defaultPadBulge);
            // The arc's ends, its half length each side of the midpoint, lie on the face.
            const double r = 1.0 / pad.kappaFinger;
            const double turn = pad.halfLength / r;
            EXPECT_NEAR(pad.position + r * std::sin(turn), 0.95 * link.length, 1e-15);
            EXPECT_NEAR(pad.surfaceOffset - r * (1.0 - std::cos(turn)), h, 1e-15);
            // The end: a circle about a point of the axis through (length, +h) and (length, -h).
            const ProfileSegment& end = link.profile[1];
            const double re = 1.0 / end.kappaFinger;
            const double sign = side == Side::Left ? 1.0 : -1.0;
            const double normal = sign * std::numbers::pi / 2.0 + end.normalTilt;
            const Eigen::Vector2d mid(end.position, sign * end.surfaceOffset);
            const Eigen::Vector2d centre = mid - re * Eigen::Vector2d(std::cos(normal), std::sin(normal));
            EXPECT_NEAR(centre.y(), 0.0, 1e-15);
            EXPECT_NEAR((Eigen::Vector2d(link.length, h) - centre).norm(), re, 1e-15);
            EXPECT_NEAR((Eigen::Vector2d(link.length, -h) - centre).norm(), re, 1e-15);
            EXPECT_NEAR(re, h + defaultPadBulge, 1e-15);
        }
    }
    // A rounded end reaches past its box's end, which the layout allows for a segment that
    // overlaps its link.
    for (const LayoutFinding& f : checkLayout(g)) {
        EXPECT_NE(f.kind, FindingKind::BeyondLinkEnds) << f.message;
    }

    HandTemplateSpec disc = acceptanceDisc();
    EXPECT_EQ(padBulgeOf(disc), 0.0);
    for (const Finger& f : buildOpenHand(disc, templatePlacements(disc).front()).fingers) {
        for (const Joint& j : f.joints) {
            EXPECT_TRUE(j.link.profile.empty());
        }
    }
    s.padBulge = 0.0;
    for (const Finger& f : buildOpenHand(s, p).fingers) {
        for (const Joint& j : f.joints) {
            EXPECT_TRUE(j.link.profile.empty());
        }
    }
    s.padBulge = -0.001;
    ASSERT_FALSE(validateHandTemplate(s).empty());
    EXPECT_EQ(validateHandTemplate(s).front(),
              "pad bulge: expected 0 (flat phalanges) to the link thickness 0.007 m, got -0.001 m");
}
