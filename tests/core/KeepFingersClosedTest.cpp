// Keep Fingers on the Object keeps link bodies out of the object, refuses rather than accepting a
// state that does not, and lists every value it changed.
#include "ExampleProjects.h"
#include "LayoutTestGrasps.h"
#include "TestGrasps.h"
#include "collision/CloseHand.h"
#include "geometry/Kinematics.h"
#include "geometry/LinkSurface.h"
#include "geometry/ObjectOutline.h"
#include "io/ProjectFile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace prehensile;

namespace {

Grasp example(const std::string& name)
{
    LoadResult r = loadProjectFile(std::string(PREHENSILE_SOURCE_DIR) + "/projects/" + name);
    if (!r.ok()) {
        throw std::runtime_error(name + ": " + r.error.message);
    }
    return std::move(*r.grasp);
}

/// The deepest link body by brute force, independent of linkGap: 400 points along every box
/// edge and every pad surface, m (0 when none is inside).
double sampledDepth(const Grasp& g)
{
    const ObjectOutline outline(g);
    double deepest = 0.0;
    for (const Finger& finger : g.fingers) {
        const FingerFrames frames = fingerFrames(finger);
        for (std::size_t j = 0; j < finger.joints.size(); ++j) {
            const Link& link = finger.joints[j].link;
            const Transform2& frame = frames.joints[j];
            const auto at = [&](const Eigen::Vector2d& p) {
                return frame.topLeftCorner<2, 2>() * p + frame.topRightCorner<2, 1>();
            };
            if (link.length > 0.0 && link.thickness > 0.0) {
                const auto box = linkBox(link);
                for (std::size_t k = 0; k < box.size(); ++k) {
                    for (int i = 0; i <= 400; ++i) {
                        const Eigen::Vector2d p = box[k] + (box[(k + 1) % box.size()] - box[k]) * (i / 400.0);
                        deepest = std::max(deepest, -outline.signedDistance(at(p)));
                    }
                }
            }
            for (const Contact& c : link.contacts) {
                const PadSurface pad = padSurface(c, link.thickness);
                for (int i = 0; i <= 400; ++i) {
                    const double s = -pad.halfWidth + 2.0 * pad.halfWidth * i / 400.0;
                    deepest = std::max(deepest, -outline.signedDistance(at(pad.pointAt(s))));
                }
            }
        }
    }
    return deepest;
}

struct DragCounts {
    int accepted = 0;
    int refused = 0;
    int fellBack = 0;
    std::string firstRefusal;
};

/// `drags` object drags from the example's posture, each of up to 5 mm in a random direction,
/// made as a mouse makes it: five moves, each kept closed from the state the previous one left
/// (the document's merged drag command). A refused move leaves the fingers as they were.
DragCounts drag(const Grasp& start, int drags, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    DragCounts counts;
    for (int d = 0; d < drags; ++d) {
        const double length = 0.005 * std::sqrt(unit(rng));
        const double angle = 2.0 * std::numbers::pi * unit(rng);
        Grasp state = start;
        for (int move = 1; move <= 5; ++move) {
            Grasp moved = state;
            moved.objectPose.x = start.objectPose.x + length * std::cos(angle) * move / 5.0;
            moved.objectPose.y = start.objectPose.y + length * std::sin(angle) * move / 5.0;
            const CloseHandResult r = keepFingersClosed(moved);
            if (!r.ok()) {
                ++counts.refused;
                if (counts.firstRefusal.empty() && !r.problems.empty()) {
                    counts.firstRefusal = r.problems.front();
                }
                EXPECT_FALSE(r.grasp.has_value());
                EXPECT_FALSE(r.problems.empty());
                EXPECT_NE(r.problems.front().find("the fingers are left as they were"), std::string::npos)
                    << r.problems.front();
                EXPECT_TRUE(r.changed.empty());
                state.objectPose = moved.objectPose; // the object moves; the fingers stay
                continue;
            }
            ++counts.accepted;
            counts.fellBack += r.fellBack ? 1 : 0;
            // The exact check (linkGap) and an independent sampled one: sampling sees no
            // deeper than the exact least distance, so it is a lower bound within 1e-6 m too.
            EXPECT_LE(deepestLinkBody(*r.grasp), keptBodyTolerance) << "drag " << d << " move " << move;
            if (move == 5) { // the sampled check is slow: the drag's last state
                EXPECT_LE(sampledDepth(*r.grasp), keptBodyTolerance) << "drag " << d << " move " << move;
            }
            // Every value that differs is listed, and nothing else.
            std::size_t differing = 0;
            for (std::size_t f = 0; f < moved.fingers.size(); ++f) {
                for (std::size_t j = 0; j < moved.fingers[f].joints.size(); ++j) {
                    const Joint& a = moved.fingers[f].joints[j];
                    const Joint& b = r.grasp->fingers[f].joints[j];
                    differing += a.initialValue != b.initialValue ? 1 : 0;
                    if (a.link.contacts.size() != b.link.contacts.size()) {
                        differing += std::max(a.link.contacts.size(), b.link.contacts.size()) -
                                     std::min(a.link.contacts.size(), b.link.contacts.size());
                    }
                    for (std::size_t c = 0; c < std::min(a.link.contacts.size(), b.link.contacts.size()); ++c) {
                        const Contact& x = a.link.contacts[c];
                        const Contact& y = b.link.contacts[c];
                        differing += (x.position != y.position) + (x.surfaceOffset != y.surfaceOffset) +
                                     (x.normalTilt != y.normalTilt) + (x.kappaFinger != y.kappaFinger) +
                                     (x.kappaObject != y.kappaObject);
                    }
                }
            }
            EXPECT_EQ(r.changed.size(), differing);
            state = *r.grasp;
        }
    }
    return counts;
}

} // namespace

TEST(KeepFingersClosed, AThousandDragsOnTheFiveFingerHandLeaveNoBodyInside)
{
    const DragCounts c = drag(example("five-finger-hand.grasp.json"), 1000, 32);
    EXPECT_EQ(c.accepted + c.refused, 5000);
    // Most moves are followed (measured with seed 32: all 5,000).
    EXPECT_GE(c.accepted, 4500) << c.refused << " refused, " << c.fellBack << " fell back";
    RecordProperty("accepted", c.accepted);
    RecordProperty("refused", c.refused);
    RecordProperty("fell_back", c.fellBack);
    std::printf("five-finger hand: %d accepted (%d by closing again), %d refused\n", c.accepted, c.fellBack, c.refused);
}

TEST(KeepFingersClosed, AThousandDragsOnTheThreeFingerDiscLeaveNoBodyInside)
{
    // Under today's contact model (pads at fixed places on the links) the disc's fingers often
    // cannot roll with the object without a box going in, and closing again then finds a pad
    // that does not reach: those moves are refused, the fingers left as they were. Measured with
    // seed 33: 2,815 of 5,000 moves followed, 2,185 refused, none accepted with a body inside.
    const DragCounts c = drag(example("three-finger-disc.grasp.json"), 1000, 33);
    EXPECT_EQ(c.accepted + c.refused, 5000);
    EXPECT_GE(c.accepted, 2000) << c.refused << " refused, " << c.fellBack << " fell back";
    std::printf("three-finger disc: %d accepted (%d by closing again), %d refused; first: %s\n", c.accepted, c.fellBack,
                c.refused, c.firstRefusal.c_str());
}

TEST(KeepFingersClosed, ARefusalLeavesNoStateAndSaysWhy)
{
    // The object 200 mm away: no finger can follow it, and closing again runs one finger into
    // the other.
    Grasp g = test::paperExampleWithOutline();
    g.objectPose.x += 0.2;
    const CloseHandResult r = keepFingersClosed(g);
    EXPECT_FALSE(r.ok());
    EXPECT_FALSE(r.grasp.has_value());
    EXPECT_TRUE(r.fellBack);
    ASSERT_FALSE(r.problems.empty());
    EXPECT_EQ(r.problems.front().rfind("the fingers cannot follow the object: ", 0), 0u) << r.problems.front();
    EXPECT_NE(r.problems.front().find("touches the box side of fingers[1].joints[1]"), std::string::npos)
        << r.problems.front();
}

TEST(KeepFingersClosed, ListsTheValuesItChanged)
{
    // The paper example moved 0.5 mm: its joints turn and its contacts slide along their pads,
    // each listed with before and after; the words name them in degrees and mm.
    const Grasp paper = test::paperExampleWithOutline();
    Grasp moved = paper;
    moved.objectPose.x += 0.0005;
    const CloseHandResult r = keepFingersClosed(moved);
    ASSERT_TRUE(r.ok());
    ASSERT_FALSE(r.changed.empty());
    int joints = 0;
    for (const ChangedValue& v : r.changed) {
        EXPECT_NE(v.before, v.after) << v.path;
        if (v.path.ends_with(".q0")) {
            ++joints;
            EXPECT_STREQ(v.unit, "deg");
        }
    }
    EXPECT_EQ(joints, 4);
    const std::string words = describeChanges(r.changed, 2);
    EXPECT_EQ(words.rfind("fingers[0].joints[0].q0 ", 0), 0u) << words;
    EXPECT_NE(words.find(" deg, "), std::string::npos) << words;
    EXPECT_NE(words.find(" more"), std::string::npos) << words;
    EXPECT_EQ(describeChanges({}), "nothing");
}
