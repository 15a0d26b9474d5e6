// Close Hand on 500 random hand/object pairs built from the hand templates (issue 32): random
// finger counts, phalanges, link lengths and thicknesses, object kinds, sizes, offsets and turns,
// each hand opened by a random angle from a layout-clean open posture, its bases placed so that the
// first link can reach. The templates' phalanges carry rounded pads and tips where the object has
// straight sides.
#include "collision/CloseHand.h"
#include "collision/LayoutFinding.h"
#include "collision/LayoutFindingFormat.h"
#include "design/HandTemplate.h"
#include "geometry/Kinematics.h"
#include "geometry/LinkSurface.h"
#include "geometry/ObjectOutline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

using namespace prehensile;

namespace {

constexpr double pi = std::numbers::pi;

struct Pair {
    HandTemplateSpec spec;
    TemplatePlacement placement;
    Grasp open;
    bool clear = false; ///< the open hand's layout has no error
};

/// A hand whose fingers cannot sweep into each other's bases: each finger is shorter than the
/// distance between neighbouring bases (a finger closes while its neighbours stand open).
bool fingersClearOfEachOther(const Pair& p)
{
    double length = 0.0;
    for (double l : p.spec.linkLengths) {
        length += l;
    }
    const int n = p.spec.fingers;
    return length + p.spec.linkThickness < 2.0 * p.placement.baseDistance * std::sin(pi / n);
}

Pair randomPair(std::mt19937& rng);

/// A random pair whose fingers are clear of each other and whose open hand is layout-clean (drawn
/// again until it is).
Pair reachablePair(std::mt19937& rng, int& redrawn)
{
    for (;;) {
        Pair p = randomPair(rng);
        if (fingersClearOfEachOther(p) && p.clear) {
            return p;
        }
        ++redrawn;
    }
}

Pair randomPair(std::mt19937& rng)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const auto in = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
    Pair p;
    HandTemplateSpec& s = p.spec;
    s.fingers = 2 + static_cast<int>(u(rng) * 4.0);   // 2 to 5
    s.phalanges = 1 + static_cast<int>(u(rng) * 3.0); // 1 to 3
    double size = 0.0;
    switch (static_cast<int>(u(rng) * 4.0)) {
    case 0:
        s.object = {TemplateObjectKind::Disc, in(0.015, 0.040), 0.0};
        size = s.object.a;
        break;
    case 1: {
        const double a = in(0.015, 0.040);
        s.object = {TemplateObjectKind::Ellipse, a, a * in(0.5, 1.0)};
        size = a;
        break;
    }
    case 2: {
        const double r = in(0.010, 0.025);
        s.object = {TemplateObjectKind::Stadium, r, in(0.010, 0.040)};
        size = r + 0.5 * s.object.b;
        break;
    }
    default: {
        const double side = in(0.030, 0.060);
        s.object = {TemplateObjectKind::RoundedSquare, side, side * in(0.05, 0.3)};
        size = 0.5 * side * std::numbers::sqrt2;
        break;
    }
    }
    s.linkThickness = in(0.004, 0.010);
    // Phalanges shorter towards the tip, as a hand's are.
    s.linkLengths.push_back(size * in(0.6, 1.0));
    for (int k = 1; k < s.phalanges; ++k) {
        s.linkLengths.push_back(s.linkLengths.back() * in(0.6, 0.9));
    }
    // The first link's side reaches the object's bounding disc at this fraction of its length
    // (past 1 a later link touches first).
    const double reach = in(0.7, 1.4);
    p.placement.curl = in(10.0, 30.0) * pi / 180.0;
    p.placement.baseDistance = std::hypot(reach * s.linkLengths[0], size + 0.5 * s.linkThickness);
    p.placement.opening = in(5.0, 40.0) * pi / 180.0;
    p.placement.objectRotation = in(0.0, 2.0 * pi);
    // An offset of the object, up to 3 mm.
    const Eigen::Vector2d offset(in(-0.003, 0.003), in(-0.003, 0.003));
    // An open hand starts clear: where its opened links lie in the object, it opens more and
    // curls less; where they lie in a neighbour's base or the palm, it opens less. A hand that is
    // not clear after a few tries is drawn again (reachablePair).
    p.clear = false;
    for (int tries = 0; tries < 12 && !p.clear; ++tries) {
        p.open = buildOpenHand(s, p.placement);
        p.open.objectPose.x = offset.x();
        p.open.objectPose.y = offset.y();
        const std::vector<LayoutFinding> findings = checkLayout(p.open);
        p.clear = !hasErrors(findings);
        const bool inObject = std::any_of(findings.begin(), findings.end(), [](const LayoutFinding& f) {
            return f.severity == FindingSeverity::Error && f.kind == FindingKind::LinkObjectPenetration;
        });
        if (inObject) {
            p.placement.opening = std::min(p.placement.opening * 1.4, 60.0 * pi / 180.0);
            p.placement.curl *= 0.7;
        } else {
            p.placement.opening *= 0.7;
        }
    }
    return p;
}

/// A finger can reach when its first link, turned about its base, sweeps over the object: the
/// object comes nearer its base than the link is long.
bool canReach(const Grasp& g, std::size_t finger, const ObjectOutline& outline)
{
    const Finger& f = g.fingers[finger];
    const Eigen::Vector2d base(f.base.x, f.base.y);
    return outline.signedDistance(base) < f.joints.front().link.length;
}

bool touches(const Grasp& g, std::size_t finger, const ObjectOutline& outline, double tolerance)
{
    const Finger& f = g.fingers[finger];
    const FingerFrames frames = fingerFrames(f);
    for (std::size_t j = 0; j < f.joints.size(); ++j) {
        if (std::abs(linkGap(f.joints[j].link, frames.joints[j], outline).gap.gap) <= tolerance) {
            return true;
        }
    }
    return false;
}

/// Why a closed hand's layout is not clean, by its errors: a flat link on a flat face (kappa_o =
/// kappa_f = 0: the templates' rounded pads and tips are there to prevent it), a link in the palm
/// plate (Close Hand stops at the plate), or anything else.
enum class Unclean { FlatOnFlat, InPalm, Other };

Unclean classify(const std::vector<LayoutFinding>& findings)
{
    bool flat = false;
    bool palm = false;
    for (const LayoutFinding& f : findings) {
        if (f.severity != FindingSeverity::Error) {
            continue;
        }
        if (f.kind == FindingKind::CurvatureSum && f.value == 0.0) {
            flat = true;
        } else if (f.kind == FindingKind::LinkLinkOverlap && f.parts.size() == 2 &&
                   f.parts[1].kind == LayoutPart::Kind::Palm && f.parts[1].finger < 0) {
            palm = true;
        } else {
            return Unclean::Other;
        }
    }
    return flat ? Unclean::FlatOnFlat : (palm ? Unclean::InPalm : Unclean::Other);
}

/// A problem names a body: a finger, link or contact path, the palm or the object.
bool namesABody(const std::string& problem)
{
    return problem.find("fingers[") != std::string::npos || problem.find("palm") != std::string::npos ||
           problem.find("object") != std::string::npos;
}

} // namespace

TEST(CloseHandRandom, FiveHundredHandObjectPairsTouchWhereTheyReachAndStayLayoutClean)
{
    std::mt19937 rng(20261222);
    constexpr int pairs = 500;
    int reaching = 0;
    int touching = 0;
    int clean = 0;
    int closedWithoutProblems = 0;
    int failures = 0;
    int failuresNamingBodies = 0;
    int jointsRecorded = 0;
    int jointsExpected = 0;
    int redrawn = 0;
    int flatOnFlat = 0;
    int inPalm = 0;
    int other = 0;
    const CloseHandOptions options;
    for (int n = 0; n < pairs; ++n) {
        const Pair p = reachablePair(rng, redrawn);
        const CloseHandResult r = closeHand(p.open, options);
        ASSERT_TRUE(r.grasp.has_value()) << "pair " << n << ": " << (r.problems.empty() ? "" : r.problems.front());
        const ObjectOutline outline(p.open);
        for (std::size_t f = 0; f < p.open.fingers.size(); ++f) {
            if (canReach(p.open, f, outline)) {
                ++reaching;
                const bool t = touches(*r.grasp, f, outline, options.touchTolerance);
                touching += t ? 1 : 0;
                EXPECT_TRUE(t) << "pair " << n << ", fingers[" << f << "] can reach but does not touch"
                               << (r.problems.empty() ? "" : ": " + r.problems.front());
            }
            jointsExpected += static_cast<int>(p.open.fingers[f].joints.size());
        }
        jointsRecorded += static_cast<int>(r.joints.size());
        const std::vector<LayoutFinding> findings = checkLayout(*r.grasp);
        if (!hasErrors(findings)) {
            ++clean;
        } else {
            switch (classify(findings)) {
            case Unclean::FlatOnFlat:
                ++flatOnFlat;
                break;
            case Unclean::InPalm:
                ++inPalm;
                break;
            case Unclean::Other:
                ++other;
                ADD_FAILURE() << "pair " << n << ": " << layoutFindingsToText(findings);
                break;
            }
        }
        if (r.problems.empty()) {
            ++closedWithoutProblems;
        } else {
            ++failures;
            bool all = true;
            for (const std::string& problem : r.problems) {
                all = all && namesABody(problem);
                EXPECT_TRUE(namesABody(problem)) << "pair " << n << ": " << problem;
            }
            failuresNamingBodies += all ? 1 : 0;
        }
    }
    std::printf("close hand on %d random pairs (%d drawn again: fingers longer than the distance between bases, or "
                "an open hand not layout-clean): "
                "%d of %d reaching fingers touch; %d layout-clean, %d with a flat link on a flat face, %d with a "
                "link in the palm plate, %d other; %d closed without a problem; %d with problems, %d of them naming "
                "the bodies; %d of %d joints reported\n",
                pairs, redrawn, touching, reaching, clean, flatOnFlat, inPalm, other, closedWithoutProblems, failures,
                failuresNamingBodies, jointsRecorded, jointsExpected);
    EXPECT_EQ(touching, reaching);
    EXPECT_GE(reaching, pairs * 2); // the generator makes reachable hands: 2 fingers or more each
    EXPECT_EQ(failuresNamingBodies, failures);
    EXPECT_EQ(jointsRecorded, jointsExpected); // every joint says how far it moved and whether it touched
    // Issue 32: at least 99 % of the closed hands layout-clean (measured: 500 of 500).
    EXPECT_GE(clean, pairs * 99 / 100);
    EXPECT_EQ(clean + flatOnFlat + inPalm + other, pairs);
}
