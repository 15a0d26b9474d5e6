#include "design/HandTemplate.h"
#include "collision/LayoutFinding.h"
#include "collision/LayoutFindingFormat.h"
#include "io/ProjectFile.h"
#include "mechanics/Analysis.h"

#include <gtest/gtest.h>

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
    ASSERT_TRUE(r.ok()) << r.why;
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
    EXPECT_NE(r.why.find("every contact normal passes through the disc's centre"), std::string::npos) << r.why;
    EXPECT_NE(r.why.find("rolling or sticking contacts with friction"), std::string::npos) << r.why;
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
    EXPECT_EQ(r.why, validateHandTemplate(s).front());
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
