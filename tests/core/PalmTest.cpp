#include "LayoutTestGrasps.h"
#include "collision/LayoutFinding.h"
#include "collision/LayoutFindingFormat.h"
#include "io/ProjectFile.h"
#include "model/Validation.h"

#include <gtest/gtest.h>
#include <numbers>

using namespace prehensile;

namespace {

/// A bar palm along x from -50 to 50 mm, 10 mm thick about y = 0 (its top face at y = 5 mm), a
/// disc of radius 20 mm at (0, 60 mm), and one finger mounted on the top face at x = -30 mm
/// pointing up: one link 40 mm long, 6 mm thick, a flat contact on its right face.
Grasp palmGrasp()
{
    Grasp g;
    g.objectPose = {0.0, 0.060, 0.0};
    g.objectShape.kind = OutlineKind::Circle;
    g.objectShape.radius = 0.020;
    Palm palm;
    palm.points = {{-0.050, 0.0}, {0.050, 0.0}};
    palm.thickness = 0.010;
    g.palm = palm;
    Finger f;
    f.name = "index";
    f.base = {-0.030, 0.005, std::numbers::pi / 2.0};
    Joint j = test::layoutJoint(0.0, 0.040, 0.006);
    j.link.contacts.push_back(test::layoutContact(0.030, Side::Right, 0.003, 0.0, 50.0, 1.0));
    f.joints.push_back(j);
    g.fingers.push_back(f);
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

} // namespace

TEST(Palm, DistanceToThePlateIsToItsMidLineLessHalfTheThickness)
{
    Palm palm;
    palm.points = {{0.0, 0.0}, {0.1, 0.0}, {0.1, 0.1}};
    palm.thickness = 0.01;
    // Closed forms: above the first segment, past its end, on the plate, beside the last.
    EXPECT_DOUBLE_EQ(distanceToPalm(palm, {0.05, 0.03}), 0.025);
    EXPECT_DOUBLE_EQ(distanceToPalm(palm, {-0.03, -0.04}), 0.045);
    EXPECT_DOUBLE_EQ(distanceToPalm(palm, {0.05, 0.004}), 0.0);
    EXPECT_DOUBLE_EQ(distanceToPalm(palm, {0.0, 0.1}), 0.095);
    // Closed, the last point joins the first: (0, 0.1) is 0.1 / sqrt(2) from the closing segment.
    palm.closed = true;
    EXPECT_NEAR(distanceToPalm(palm, {0.0, 0.1}), 0.1 / std::numbers::sqrt2 - 0.005, 1e-15);
}

TEST(Palm, ReadsWritesAndRefusesItInOlderVersions)
{
    const Grasp g = palmGrasp();
    const std::string text = serializeProject(g);
    const LoadResult back = parseProject(text);
    ASSERT_TRUE(back.ok()) << back.error.message;
    ASSERT_TRUE(back.grasp->palm.has_value());
    EXPECT_EQ(*back.grasp, g);

    std::string old = text;
    old.replace(old.find("\"version\": " + std::to_string(projectFormatVersion)), 12, "\"version\": 6");
    const LoadResult refused = parseProject(old);
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.error.path, "palm");
    EXPECT_EQ(refused.error.message, "palm: format version 6 has no palm (it came with version 7)");
}

TEST(Palm, BadValuesAreNamedInWords)
{
    Grasp g = palmGrasp();
    g.palm->thickness = -0.002;
    std::vector<GraspProblem> p = validateGrasp(g);
    ASSERT_FALSE(p.empty());
    EXPECT_EQ(p.front().message, "palm.thickness: expected a positive number (the plate's thickness, m), got -0.002");

    g = palmGrasp();
    g.palm->points = {{0.0, 0.0}};
    p = validateGrasp(g);
    ASSERT_FALSE(p.empty());
    EXPECT_EQ(p.front().message, "palm.points: an open palm needs 2 to 64 points, got 1");

    g = palmGrasp();
    g.palm->points = {{0.0, 0.0}, {0.0, 0.0}};
    p = validateGrasp(g);
    ASSERT_FALSE(p.empty());
    EXPECT_EQ(p.front().path, "palm.points[1]");

    // The loader says the same.
    g = palmGrasp();
    std::string text = serializeProject(g);
    text.replace(text.find("\"thickness\": 0.01\n"), 17, "\"thickness\": 0.0\n");
    const LoadResult r = parseProject(text);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error.message, "palm.thickness: expected a positive number, got 0");
}

TEST(Palm, AFingerMountedOnThePlateIsClean)
{
    const Grasp g = palmGrasp();
    const std::vector<LayoutFinding> findings = checkLayout(g);
    // The link sits in the plate at its mount only: no overlap, no warning; the contact floats
    // (its gap is not this test's).
    EXPECT_TRUE(ofKind(findings, FindingKind::LinkLinkOverlap).empty()) << layoutFindingsToText(findings);
    EXPECT_TRUE(ofKind(findings, FindingKind::BaseOffPalm).empty()) << layoutFindingsToText(findings);
    EXPECT_TRUE(ofKind(findings, FindingKind::LinkObjectPenetration).empty()) << layoutFindingsToText(findings);
}

TEST(Palm, ABaseOffThePlateIsAWarningNamingTheFingerAndTheDistance)
{
    Grasp g = palmGrasp();
    g.fingers[0].base.y = 0.0125; // 7.5 mm above the top face
    const auto f = ofKind(checkLayout(g), FindingKind::BaseOffPalm);
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].severity, FindingSeverity::Warning);
    EXPECT_NEAR(f[0].value, 0.0075, 1e-15);
    EXPECT_EQ(f[0].message, "fingers[0] (index): its base is 7.500 mm off the palm (tolerance 0.100 mm)");
}

TEST(Palm, ALinkLyingInThePlatePastItsMountIsAnError)
{
    Grasp g = palmGrasp();
    // Turned to lie along the plate: 40 mm of a 6 mm link at the top face goes 3 mm into it.
    g.fingers[0].joints[0].initialValue = -std::numbers::pi / 2.0;
    const auto f = ofKind(checkLayout(g), FindingKind::LinkLinkOverlap);
    ASSERT_EQ(f.size(), 1u) << layoutFindingsToText(checkLayout(g));
    EXPECT_EQ(f[0].severity, FindingSeverity::Error);
    EXPECT_NEAR(f[0].value, 0.003, 2e-6); // Box2D's float in mm: a few nm
    EXPECT_NE(f[0].message.find("fingers[0].joints[0] and palm"), std::string::npos) << f[0].message;
}

TEST(Palm, ThePlateInTheObjectIsAnError)
{
    Grasp g = palmGrasp();
    g.objectPose.y = 0.020; // the disc's bottom 5 mm into the plate (top face at 5 mm)
    g.fingers[0].base.x = -0.045;
    const auto f = ofKind(checkLayout(g), FindingKind::LinkObjectPenetration);
    bool palm = false;
    for (const LayoutFinding& x : f) {
        if (x.parts[0].kind == LayoutPart::Kind::Palm) {
            palm = true;
            EXPECT_NEAR(x.value, 0.005, 2e-6);
            EXPECT_EQ(x.message.substr(0, 33), "palm: goes 5.000 mm into the obje");
        }
    }
    EXPECT_TRUE(palm) << layoutFindingsToText(checkLayout(g));
}
