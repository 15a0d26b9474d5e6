#include "LayoutTestGrasps.h"
#include "collision/LayoutFinding.h"
#include "collision/LayoutFindingFormat.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <numbers>

using namespace prehensile;

namespace {

/// A finger with one horizontal link from (x, y): 40 mm long, 10 mm thick, a flat contact on its
/// upper face at 20 mm.
Finger barFinger(double x, double y, double theta = 0.0)
{
    Finger f;
    f.base = {x, y, 0.0};
    Joint j = test::layoutJoint(theta, 0.040, 0.010);
    j.link.contacts.push_back(test::layoutContact(0.020, Side::Left, 0.005, 0.0, 50.0, 1.0));
    f.joints.push_back(j);
    return f;
}

/// A disc of radius 20 mm at the origin.
Grasp discGrasp()
{
    Grasp g;
    g.objectShape.kind = OutlineKind::Circle;
    g.objectShape.radius = 0.020;
    return g;
}

std::vector<LayoutFinding> ofKind(const std::vector<LayoutFinding>& all, FindingKind kind)
{
    std::vector<LayoutFinding> out;
    for (const LayoutFinding& f : all) {
        if (f.kind == kind) {
            out.push_back(f);
        }
    }
    return out;
}

std::string describe(const std::vector<LayoutFinding>& findings)
{
    return layoutFindingsToText(findings);
}

} // namespace

TEST(LayoutCheck, PaperExampleWithItsStadiumIsClean)
{
    const std::vector<LayoutFinding> f = checkLayout(test::paperExampleWithOutline());
    EXPECT_TRUE(f.empty()) << describe(f);
}

TEST(LayoutCheck, KnownPenetrationDepthIntoADisc)
{
    Grasp g = discGrasp();
    // Link axis 24 mm below the centre: its upper face at -19 mm, 1 mm into the disc.
    g.fingers.push_back(barFinger(-0.020, -0.024));
    const auto f = ofKind(checkLayout(g), FindingKind::LinkObjectPenetration);
    ASSERT_EQ(f.size(), 1u) << describe(checkLayout(g));
    EXPECT_EQ(f[0].severity, FindingSeverity::Error);
    EXPECT_NEAR(f[0].value, 0.001, 1e-7); // Box2D computes in float
    EXPECT_NEAR(f[0].place.x(), 0.0, 1e-4);
    EXPECT_EQ(f[0].parts[0], (LayoutPart{LayoutPart::Kind::Link, 0, 0, -1}));
    EXPECT_EQ(f[0].parts[1].kind, LayoutPart::Kind::Object);
    // Its contact point sits 1 mm inside the outline.
    const auto gap = ofKind(checkLayout(g), FindingKind::ContactGap);
    ASSERT_EQ(gap.size(), 1u);
    EXPECT_NEAR(gap[0].value, -0.001, 1e-15);
}

TEST(LayoutCheck, KnownPenetrationDepthIntoTessellatedOutlines)
{
    // Stadium 40 x 20 mm and an ellipse 30 x 10 mm at the origin, the link's upper face 1.5 mm
    // above their lowest point.
    ObjectShape stadium;
    stadium.kind = OutlineKind::Stadium;
    stadium.radius = 0.010;
    stadium.length = 0.020;
    ObjectShape ellipse;
    ellipse.kind = OutlineKind::Ellipse;
    ellipse.semiAxisX = 0.030;
    ellipse.semiAxisY = 0.010;
    for (const ObjectShape& shape : {stadium, ellipse}) {
        Grasp g;
        g.objectShape = shape;
        g.fingers.push_back(barFinger(-0.020, -0.010 - 0.005 + 0.0015));
        const auto f = ofKind(checkLayout(g), FindingKind::LinkObjectPenetration);
        ASSERT_EQ(f.size(), 1u);
        // Exact for the stadium's flat; within the chord tolerance (1 um) for the ellipse.
        EXPECT_NEAR(f[0].value, 0.0015, shape.kind == OutlineKind::Stadium ? 1e-7 : 1.1e-6);
    }
}

TEST(LayoutCheck, PenetrationWithinToleranceIsNoFinding)
{
    Grasp g = discGrasp();
    g.fingers.push_back(barFinger(-0.020, -0.025 + 0.00005)); // 0.05 mm in, tolerance 0.1 mm
    EXPECT_TRUE(ofKind(checkLayout(g), FindingKind::LinkObjectPenetration).empty());
    LayoutCheckOptions strict;
    strict.penetrationTolerance = 0.00001;
    const auto f = ofKind(checkLayout(g, strict), FindingKind::LinkObjectPenetration);
    ASSERT_EQ(f.size(), 1u);
    EXPECT_NEAR(f[0].value, 0.00005, 1e-7);
}

TEST(LayoutCheck, KnownContactGap)
{
    Grasp g = discGrasp();
    g.fingers.push_back(barFinger(-0.020, -0.027)); // upper face 2 mm below the disc
    const std::vector<LayoutFinding> all = checkLayout(g);
    const auto f = ofKind(all, FindingKind::ContactGap);
    ASSERT_EQ(f.size(), 1u) << describe(all);
    EXPECT_NEAR(f[0].value, 0.002, 1e-15);
    EXPECT_NE(f[0].message.find("2.000 mm outside"), std::string::npos) << f[0].message;
    EXPECT_EQ(f[0].parts[0], (LayoutPart{LayoutPart::Kind::Contact, 0, 0, 0}));
    EXPECT_TRUE(ofKind(all, FindingKind::LinkObjectPenetration).empty());
    EXPECT_TRUE(ofKind(all, FindingKind::NormalMismatch).empty());
}

TEST(LayoutCheck, KnownNormalMismatchAndCurvatures)
{
    Grasp g = discGrasp();
    g.fingers.push_back(barFinger(-0.020, -0.025)); // touching at (0, -20 mm)
    Contact& c = g.fingers[0].joints[0].link.contacts[0];
    EXPECT_TRUE(checkLayout(g).empty()) << describe(checkLayout(g));
    c.normalTilt = 5.0 * std::numbers::pi / 180.0;
    auto f = ofKind(checkLayout(g), FindingKind::NormalMismatch);
    ASSERT_EQ(f.size(), 1u);
    EXPECT_NEAR(f[0].value, 5.0 * std::numbers::pi / 180.0, 1e-12);
    c.normalTilt = 0.0;
    // A hand-set kappa_o that is not the outline's is a warning; kappa_o + kappa_f <= 0 an error.
    c.kappaObject = 30.0;
    f = ofKind(checkLayout(g), FindingKind::CurvatureMismatch);
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].severity, FindingSeverity::Warning);
    EXPECT_NEAR(f[0].value, -20.0, 1e-9);
    c.kappaObject = -50.0;
    c.kappaFinger = 20.0;
    f = ofKind(checkLayout(g), FindingKind::CurvatureSum);
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].severity, FindingSeverity::Error);
    EXPECT_NEAR(f[0].value, -30.0, 1e-12);
    // Following the outline, kappa_o is the outline's 50 1/m: no finding at all.
    c.kappaObjectFromOutline = true;
    EXPECT_TRUE(checkLayout(g).empty()) << describe(checkLayout(g));
}

TEST(LayoutCheck, KnownLinkLinkOverlapAcrossFingers)
{
    Grasp g = discGrasp();
    g.fingers.push_back(barFinger(0.030, 0.0));
    g.fingers.push_back(barFinger(0.035, 0.009)); // axes 9 mm apart, 10 mm thick: 1 mm overlap
    const std::vector<LayoutFinding> all = checkLayout(g);
    // The second finger's palm disc (5 mm radius at its base) overlaps the first link too.
    auto f = ofKind(all, FindingKind::LinkLinkOverlap);
    ASSERT_EQ(f.size(), 2u) << describe(all);
    EXPECT_EQ(f[0].parts[1].kind, LayoutPart::Kind::Palm);
    EXPECT_NEAR(f[0].value, 0.001, 1e-7);
    f.erase(f.begin());
    EXPECT_NEAR(f[0].value, 0.001, 1e-7);
    EXPECT_EQ(f[0].parts[0], (LayoutPart{LayoutPart::Kind::Link, 0, 0, -1}));
    EXPECT_EQ(f[0].parts[1], (LayoutPart{LayoutPart::Kind::Link, 1, 0, -1}));
    EXPECT_NEAR(f[0].place.y(), 0.0045, 1e-6);
    EXPECT_GT(f[0].place.x(), 0.035 - 1e-6);
}

TEST(LayoutCheck, AdjacentLinksMayTouchFoldedLinksMayNot)
{
    Grasp g;
    Finger f;
    f.base = {0.0, 0.0, 0.0};
    f.joints.push_back(test::layoutJoint(0.0, 0.040, 0.010));
    f.joints.push_back(test::layoutJoint(2.8, 0.040, 0.010)); // folds back over link 0
    g.fingers.push_back(f);
    auto findings = ofKind(checkLayout(g), FindingKind::LinkLinkOverlap);
    EXPECT_TRUE(findings.empty()) << describe(findings);
    g.fingers[0].joints.push_back(test::layoutJoint(2.8, 0.040, 0.010)); // link 2 back over link 0
    findings = ofKind(checkLayout(g), FindingKind::LinkLinkOverlap);
    ASSERT_FALSE(findings.empty());
    bool zeroAndTwo = false;
    for (const LayoutFinding& x : findings) {
        zeroAndTwo = zeroAndTwo || (x.parts[0].joint == 0 && x.parts[1].joint == 2) ||
                     (x.parts[0].kind == LayoutPart::Kind::Palm && x.parts[1].joint == 2);
    }
    EXPECT_TRUE(zeroAndTwo) << describe(findings);
}

TEST(LayoutCheck, WithoutOutlineOutlineChecksAreSkipped)
{
    Grasp g = test::paperExample();
    g.objectShape = {}; // no outline
    const std::vector<LayoutFinding> f = checkLayout(g);
    ASSERT_EQ(f.size(), 1u) << describe(f);
    EXPECT_EQ(f[0].severity, FindingSeverity::Info);
    EXPECT_EQ(f[0].kind, FindingKind::ChecksSkipped);
    EXPECT_FALSE(hasErrors(f));
}

TEST(LayoutCheck, PalmDiscInsideTheObject)
{
    Grasp g = discGrasp();
    Finger f = barFinger(0.0, -0.022, -std::numbers::pi / 2.0); // base disc 5 mm, 3 mm into the disc
    g.fingers.push_back(f);
    const auto all = checkLayout(g);
    const auto p = ofKind(all, FindingKind::LinkObjectPenetration);
    ASSERT_FALSE(p.empty()) << describe(all);
    EXPECT_EQ(p[0].parts[0].kind, LayoutPart::Kind::Palm);
    EXPECT_NEAR(p[0].value, 0.003, 1e-7);
}

TEST(LayoutFindingFormat, JsonCarriesPartsPlaceAndValue)
{
    Grasp g = discGrasp();
    g.fingers.push_back(barFinger(-0.020, -0.027));
    const nlohmann::json j = nlohmann::json::parse(layoutFindingsToJson(checkLayout(g)));
    EXPECT_EQ(j["errors"], 1);
    ASSERT_EQ(j["findings"].size(), 1u);
    const auto& f = j["findings"][0];
    EXPECT_EQ(f["severity"], "error");
    EXPECT_EQ(f["kind"], "contact-gap");
    EXPECT_EQ(f["parts"][0]["path"], "fingers[0].joints[0].contacts[0]");
    EXPECT_EQ(f["parts"][1]["kind"], "object");
    EXPECT_NEAR(f["value"].get<double>(), 0.002, 1e-15);
    EXPECT_EQ(f["unit"], "m");
    EXPECT_EQ(f["place"].size(), 2u);
}
