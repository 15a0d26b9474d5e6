// Close Hand says what stopped every joint (ClosedJoint::stop and its words), honours the joint
// limits q_min and q_max, and the layout checks report a q0 outside them.
#include "LayoutTestGrasps.h"
#include "TestGrasps.h"
#include "collision/CloseHand.h"
#include "collision/LayoutFinding.h"
#include "collision/LayoutFindingFormat.h"
#include "geometry/FingerMirror.h"
#include "io/ProjectFile.h"
#include "model/Validation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace prehensile;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

Grasp openedPaper(double by)
{
    Grasp g = test::paperExampleWithOutline();
    for (Finger& f : g.fingers) {
        for (std::size_t j = 0; j < f.joints.size(); ++j) {
            f.joints[j].initialValue -= closingDirection(f, j) * by;
        }
    }
    return g;
}

bool contains(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

} // namespace

TEST(CloseHandStop, EveryJointOfTheOpenedPaperExampleStopsOnTheObjectWithAPad)
{
    // Opened 20 deg, each of the four joints closes until a pad of its finger touches: the record
    // says the object, the pad (a contact of the link the joint drives, or of the next), and a
    // gap of at most the touch tolerance (1e-7 m); the words give the turn to 1e-4 deg.
    const CloseHandResult r = closeHand(openedPaper(20.0 * deg));
    ASSERT_TRUE(r.ok()) << r.problems.front();
    ASSERT_EQ(r.joints.size(), 4u);
    for (const ClosedJoint& j : r.joints) {
        SCOPED_TRACE(j.explanation);
        EXPECT_EQ(j.stop.cause, StopCause::Object);
        EXPECT_EQ(j.stop.touching.finger, j.finger);
        EXPECT_GE(j.stop.touching.joint, j.joint);
        EXPECT_EQ(j.stop.touching.part, LinkPart::Pad);
        EXPECT_LE(std::abs(j.stop.gap), 1e-7);
        EXPECT_TRUE(contains(j.explanation, "touches the object (gap 0 mm)"));
        const double turned = std::round(std::abs(j.to - j.from) / deg * 1e4) / 1e4;
        EXPECT_TRUE(contains(j.explanation, "stopped after " + formatNumber(turned) + " deg"));
    }
    // Closed again, nothing moves: every joint touches already.
    const CloseHandResult again = closeHand(*r.grasp);
    for (const ClosedJoint& j : again.joints) {
        EXPECT_EQ(j.stop.cause, StopCause::TouchingAlready) << j.explanation;
        EXPECT_TRUE(contains(j.explanation, "did not move")) << j.explanation;
    }
}

TEST(CloseHandStop, ALinkCollisionNamesBothBodiesAndTheGapLeft)
{
    // The collision of CloseHand.ReportsLinksThatWouldCollide: the left finger runs into the right
    // one. The joint that stopped names its moving part, the other finger's link, and how far its
    // links stay from the object; the joints after it did not close.
    Grasp g = test::paperExampleWithOutline();
    g.fingers[0].base = {-0.002, -0.01, 0.0};
    g.fingers[0].joints[0].initialValue = 100.0 * deg;
    g.fingers[0].joints[1].initialValue = 80.0 * deg;
    g.fingers[1].base = {0.004, -0.01, 0.0};
    g.fingers[1].joints[0].initialValue = 10.0 * deg;
    g.fingers[1].joints[1].initialValue = 0.0;
    const CloseHandResult r = closeHand(g);
    EXPECT_FALSE(r.ok());
    int collisions = 0;
    for (std::size_t k = 0; k < r.joints.size(); ++k) {
        const ClosedJoint& j = r.joints[k];
        if (j.stop.cause != StopCause::Link) {
            continue;
        }
        ++collisions;
        EXPECT_NE(j.stop.against.finger, j.finger);
        EXPECT_GE(j.stop.against.joint, 0);
        EXPECT_NE(j.stop.touching.part, LinkPart::None);
        EXPECT_NE(j.stop.against.part, LinkPart::None);
        EXPECT_GT(j.stop.gap, 1e-7); // it stopped before the object
        EXPECT_TRUE(contains(j.explanation, "before the object")) << j.explanation;
        EXPECT_TRUE(contains(j.explanation, "touches the ")) << j.explanation;
        EXPECT_TRUE(contains(j.explanation, "mm from the object")) << j.explanation;
        // A problem carries the same words.
        bool told = false;
        for (const std::string& p : r.problems) {
            told = told || contains(p, j.explanation);
        }
        EXPECT_TRUE(told);
        for (std::size_t after = k + 1; after < r.joints.size() && r.joints[after].finger == j.finger; ++after) {
            EXPECT_EQ(r.joints[after].stop.cause, StopCause::EarlierJoint);
        }
    }
    EXPECT_EQ(collisions, 1);
}

TEST(CloseHandStop, AJointStopsAtItsLimitAndAFarLimitChangesNothing)
{
    // Opened 20 deg with joint 0 of finger 0 allowed only 5 deg of closing: it ends at its limit
    // exactly (the limit is a value, not a root), the explanation says which, and its links stay
    // apart from the object. A limit past the touch changes nothing to the last bit.
    const Grasp opened = openedPaper(20.0 * deg);
    const CloseHandResult free = closeHand(opened);
    ASSERT_TRUE(free.ok());
    Grasp limited = opened;
    Joint& joint = limited.fingers[0].joints[0];
    const int d = closingDirection(limited.fingers[0], 0);
    const double limit = joint.initialValue + d * 5.0 * deg;
    (d > 0 ? joint.maxValue : joint.minValue) = limit;
    const CloseHandResult r = closeHand(limited);
    ASSERT_FALSE(r.joints.empty());
    const ClosedJoint& j = r.joints.front();
    EXPECT_EQ(j.stop.cause, StopCause::JointLimit) << j.explanation;
    EXPECT_EQ(j.to, limit);
    EXPECT_GT(j.stop.gap, 1e-4);
    EXPECT_TRUE(contains(j.explanation, d > 0 ? "at its upper limit q_max = " : "at its lower limit q_min = "))
        << j.explanation;
    // The posture keeps within the limits.
    for (const LayoutFinding& f : checkLayout(*r.grasp)) {
        EXPECT_NE(f.kind, FindingKind::JointOutsideLimits) << f.message;
    }

    Grasp far = opened;
    (d > 0 ? far.fingers[0].joints[0].maxValue : far.fingers[0].joints[0].minValue) =
        opened.fingers[0].joints[0].initialValue + d * 60.0 * deg;
    const CloseHandResult f = closeHand(far);
    ASSERT_TRUE(f.ok());
    EXPECT_EQ(f.joints.front().to, free.joints.front().to);
    EXPECT_EQ(f.joints.front().stop.cause, StopCause::Object);
}

TEST(CloseHandStop, AFingerThatCannotReachSaysWhatEachJointDid)
{
    // The left finger 190 mm away: its first joint turns half a turn with nothing touching and is
    // left where it was; its second folds until its box meets the finger's own palm disc. Both
    // are told in the "cannot reach" problem, with the gap of some 170 mm that is left.
    Grasp g = test::paperExampleWithOutline();
    g.fingers[1].base.x = -0.2;
    const CloseHandResult r = closeHand(g);
    ASSERT_FALSE(r.ok());
    ASSERT_EQ(r.joints.size(), 4u);
    const ClosedJoint& first = r.joints[2];
    const ClosedJoint& second = r.joints[3];
    EXPECT_EQ(first.stop.cause, StopCause::NothingInRange) << first.explanation;
    EXPECT_EQ(first.to, first.from);
    EXPECT_TRUE(contains(first.explanation, "fingers[1].joints[0] did not move: nothing touches within 180 deg of "
                                            "turning"))
        << first.explanation;
    EXPECT_EQ(second.stop.cause, StopCause::Palm) << second.explanation;
    EXPECT_EQ(second.stop.against.finger, 1);
    EXPECT_EQ(second.stop.against.joint, -1);
    EXPECT_TRUE(contains(second.explanation, "touches the palm disc at fingers[1].base (gap 0 mm)"))
        << second.explanation;
    for (const ClosedJoint* j : {&first, &second}) {
        EXPECT_GT(j->stop.gap, 0.1) << j->explanation;
        int told = 0;
        for (const std::string& p : r.problems) {
            told += contains(p, "cannot reach") && contains(p, j->explanation) ? 1 : 0;
        }
        EXPECT_EQ(told, 1) << j->explanation;
    }
}

TEST(JointLimits, AQ0OutsideItsLimitsIsALayoutErrorInDisplayUnits)
{
    Grasp g = test::paperExampleWithOutline();
    Joint& joint = g.fingers[0].joints[1];
    joint.maxValue = joint.initialValue - 2.5 * deg;
    const auto findings = checkLayout(g);
    int limits = 0;
    for (const LayoutFinding& f : findings) {
        if (f.kind != FindingKind::JointOutsideLimits) {
            continue;
        }
        ++limits;
        EXPECT_EQ(f.severity, FindingSeverity::Error);
        ASSERT_EQ(f.parts.size(), 1u);
        EXPECT_EQ(partPath(f.parts.front()), "fingers[0].joints[1]");
        EXPECT_NEAR(f.value, 2.5 * deg, 1e-15);
        EXPECT_TRUE(contains(f.message, "is 2.50 deg above its upper limit q_max = ")) << f.message;
        EXPECT_TRUE(contains(layoutFindingsToJson(findings), R"("unit": "rad")"));
    }
    EXPECT_EQ(limits, 1);
    // At the limit exactly: clean.
    joint.maxValue = joint.initialValue;
    for (const LayoutFinding& f : checkLayout(g)) {
        EXPECT_NE(f.kind, FindingKind::JointOutsideLimits) << f.message;
    }
}

TEST(JointLimits, SaveLoadAndRefuseLimitsInTheWrongOrder)
{
    Grasp g = test::paperExampleWithOutline();
    g.fingers[0].joints[0].minValue = -0.25;
    g.fingers[1].joints[1].maxValue = 2.0;
    const std::string text = serializeProject(g);
    EXPECT_TRUE(contains(text, R"("q_min": -0.25)"));
    EXPECT_TRUE(contains(text, R"("q_max": 2.0)"));
    // No limit, no key.
    EXPECT_FALSE(contains(serializeProject(test::paperExampleWithOutline()), "q_min"));
    const LoadResult back = parseProject(text);
    ASSERT_TRUE(back.ok()) << back.error.message;
    EXPECT_EQ(*back.grasp, g);

    Joint bad = g.fingers[0].joints[0];
    bad.minValue = 0.5;
    bad.maxValue = 0.25;
    const auto problems = validateJoint(bad, "fingers[0].joints[0]");
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems.front().path, "fingers[0].joints[0].q_max");
    EXPECT_TRUE(contains(problems.front().message, "q_min = 0.5 rad and q_max = 0.25 rad")) << problems.front().message;
    bad.maxValue = std::nan("");
    EXPECT_EQ(validateJoint(bad, "j").size(), 1u);
    bad.maxValue = std::numeric_limits<double>::infinity();
    bad.minValue = std::numeric_limits<double>::infinity();
    EXPECT_EQ(validateJoint(bad, "j").front().path, "j.q_min");
}

TEST(JointLimits, AMirroredFingerMirrorsItsLimits)
{
    // Add Finger mirrors a revolute joint's q: its limits [q_min, q_max] become [-q_max, -q_min]
    // (exactly, a sign change); a joint without limits stays without.
    const Grasp paper = test::paperExampleWithOutline();
    Finger f = paper.fingers[0];
    f.joints[0].minValue = 0.1;
    f.joints[0].maxValue = 0.9;
    const Finger m = mirroredFinger(paper, f);
    EXPECT_EQ(m.joints[0].minValue, -0.9);
    EXPECT_EQ(m.joints[0].maxValue, -0.1);
    EXPECT_FALSE(m.joints[1].hasMinValue());
    EXPECT_FALSE(m.joints[1].hasMaxValue());
}
