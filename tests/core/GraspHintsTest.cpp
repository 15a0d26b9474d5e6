// The hints that name the fix (quality/GraspHints): the point where the normals of a frictionless
// grasp meet against its closed form, the way the named parameter moves lambda_1 against a finite
// difference, and the balance hint before and after balancing.

#include "quality/GraspHints.h"
#include "equilibrium/ForceBalance.h"
#include "geometry/Transform2.h"
#include "io/ProjectFile.h"
#include "mechanics/Analysis.h"
#include "mechanics/ParameterPath.h"
#include "mechanics/SensitivityRanking.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

using namespace prehensile;

namespace {

Grasp example(const std::string& name)
{
    const LoadResult r = loadProjectFile(std::string(PREHENSILE_SOURCE_DIR) + "/projects/" + name + ".grasp.json");
    if (!r.ok()) {
        throw std::runtime_error(name + ": " + r.error.message);
    }
    return *r.grasp;
}

const GraspHint* find(const std::vector<GraspHint>& hints, HintKind kind)
{
    const auto it = std::find_if(hints.begin(), hints.end(), [&](const GraspHint& h) { return h.kind == kind; });
    return it == hints.end() ? nullptr : &*it;
}

bool contains(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

/// Every finger base and the object pose of `g` moved by the rigid motion (x, y, theta) of the base
/// frame: the same grasp, seen from elsewhere.
Grasp movedRigidly(Grasp g, double x, double y, double theta)
{
    const Transform2 m = translationRotation(x, y, theta);
    const auto move = [&](Pose2& p) {
        const Eigen::Vector3d c = poseCoordinates(m * fromPose(p));
        p = Pose2{c.x(), c.y(), c.z()};
    };
    move(g.objectPose);
    for (Finger& f : g.fingers) {
        move(f.base);
    }
    return g;
}

double lambda1(const Grasp& g)
{
    AnalysisOptions o;
    o.sensitivities = false;
    return analyze(g, o).eigenvalues(0);
}

} // namespace

// The frictionless three-finger disc: every normal passes through the disc's centre (the closed
// form), which is where the hint says it turns freely, and H^fs indeed has no stiffness along that
// turn. The grasp is moved rigidly and its object frame set off the disc's centre by (4, -3) mm, so
// that the point must come out in the object frame: (4, -3) mm, not the base frame's.
TEST(GraspHints, FrictionlessDiscTurnsFreelyAboutItsCentre)
{
    Grasp g = movedRigidly(example("three-finger-disc"), 0.1, -0.05, 0.4);
    // The object frame 4 mm right and 3 mm below... of the disc's centre: the outline placed at (4, -3) mm
    // in it, the object pose moved so that the disc stays where it was.
    const Eigen::Vector2d offset(0.004, -0.003);
    g.objectShape.placement.x = offset.x();
    g.objectShape.placement.y = offset.y();
    const Eigen::Vector2d shift = fromPose(g.objectPose).topLeftCorner<2, 2>() * offset;
    g.objectPose.x -= shift.x();
    g.objectPose.y -= shift.y();

    const NormalConcurrency nc = normalConcurrency(g);
    ASSERT_TRUE(nc.allSliding);
    ASSERT_TRUE(nc.concurrent) << "largest miss " << nc.largestMiss << " m, tolerance " << nc.tolerance << " m";
    EXPECT_TRUE(nc.circleCentre);
    // Closed form: the centre of the circle, in the object frame. The contacts were placed on it in
    // double precision: 1e-12 m is a thousand times their rounding.
    EXPECT_NEAR(nc.point.x(), offset.x(), 1e-12);
    EXPECT_NEAR(nc.point.y(), offset.y(), 1e-12);
    // The tolerance: relativeWrench (1e-6) times the largest contact distance from the object origin
    // (the 25 mm radius plus at most the 5 mm offset).
    EXPECT_GT(nc.tolerance, 1e-6 * 0.025);
    EXPECT_LT(nc.tolerance, 1e-6 * 0.031);

    const Analysis a = analyze(g);
    ASSERT_EQ(a.verdict, Verdict::Marginal) << a.reason;
    const std::vector<GraspHint> hints = graspHints(g, a, HintReader::Editor);
    const GraspHint* h = find(hints, HintKind::ConcurrentNormals);
    ASSERT_NE(h, nullptr);
    EXPECT_EQ(find(hints, HintKind::FreeMode), nullptr) << "the concurrency hint names the free mode already";
    EXPECT_EQ(find(hints, HintKind::Balance), nullptr);
    ASSERT_TRUE(h->point.has_value());
    EXPECT_NEAR(h->point->x(), offset.x(), 1e-12);
    EXPECT_NEAR(h->point->y(), offset.y(), 1e-12);
    EXPECT_TRUE(contains(h->text, "the circle's centre")) << h->text;
    EXPECT_TRUE(contains(h->text, "(the free mode)")) << h->text;
    EXPECT_TRUE(contains(h->text, "rolling or sticking")) << h->text;
    EXPECT_TRUE(contains(h->text, "Contact model")) << h->text;
    EXPECT_FALSE(h->brief.empty());
    // The mode named is a turn about the centre: its centre of rotation (-v_y, v_x) / zeta is the
    // disc's to the eigenvector's accuracy, and H^fs v is zero to the verdict's tolerance
    // (1e-9 of max |lambda|).
    const Eigen::Vector3d v = h->mode;
    ASSERT_GT(std::abs(v.z()), 0.0);
    EXPECT_NEAR(-v.y() / v.z(), offset.x(), 1e-9);
    EXPECT_NEAR(v.x() / v.z(), offset.y(), 1e-9);
    EXPECT_LE((a.stiffness * v).norm(), 1e-9 * a.eigenvalues.cwiseAbs().maxCoeff());

    // The command line names its own fix; no hint names the editor's field.
    const std::vector<GraspHint> cliHints = graspHints(g, a, HintReader::CommandLine);
    const GraspHint* cli = find(cliHints, HintKind::ConcurrentNormals);
    ASSERT_NE(cli, nullptr);
    EXPECT_TRUE(contains(cli->text, "contact_model")) << cli->text;
}

// Without an outline the same grasp is a grasp whose normals meet at one point, not a circle: the
// hint gives the point in mm of the object frame, and tells the other fix (a normal that misses it).
TEST(GraspHints, ConcurrentNormalsWithoutACircleNameThePointInMillimetres)
{
    Grasp g = example("three-finger-disc");
    g.objectShape = ObjectShape{}; // no outline: kappa_o stays as stored (40 1/m)
    g.objectPose.x = -0.012;       // the object frame 12 mm left of the centre, 5 mm below
    g.objectPose.y = -0.005;
    const NormalConcurrency nc = normalConcurrency(g);
    ASSERT_TRUE(nc.concurrent);
    EXPECT_FALSE(nc.circleCentre);
    EXPECT_NEAR(nc.point.x(), 0.012, 1e-12);
    EXPECT_NEAR(nc.point.y(), 0.005, 1e-12);
    const Analysis a = analyze(g);
    ASSERT_EQ(a.verdict, Verdict::Marginal) << a.reason;
    const std::vector<GraspHint> hints = graspHints(g, a, HintReader::CommandLine);
    const GraspHint* h = find(hints, HintKind::ConcurrentNormals);
    ASSERT_NE(h, nullptr);
    EXPECT_TRUE(contains(h->text, "(12, 5) mm of the object frame")) << h->text;
    EXPECT_TRUE(contains(h->text, "misses that point")) << h->text;
}

// A grasp with a rolling contact is not a frictionless one: no concurrency hint, whatever the normals.
TEST(GraspHints, AGraspWithFrictionHasNoConcurrencyHint)
{
    Grasp g = example("three-finger-disc");
    Contact& c = g.fingers[0].joints[0].link.contacts[0];
    c.model = ContactModel::Rolling;
    c.friction = 0.5;
    const NormalConcurrency nc = normalConcurrency(g);
    EXPECT_FALSE(nc.allSliding);
    EXPECT_FALSE(nc.concurrent);
    EXPECT_EQ(find(graspHints(g, analyze(g), HintReader::Editor), HintKind::ConcurrentNormals), nullptr);
}

// Out of equilibrium: the balance hint, in each reader's words; after balancing it is gone. A
// frictionless disc also hears, before balancing, that balanced it still turns freely.
TEST(GraspHints, OutOfEquilibriumPointsToBalanceAndBalancingClearsIt)
{
    Grasp g = example("three-finger-disc");
    g.fingers[1].joints[1].link.contacts[0].normalForce *= 1.5;
    const Analysis a = analyze(g);
    ASSERT_EQ(a.verdict, Verdict::NotInEquilibrium) << a.reason;
    ASSERT_FALSE(a.inEquilibrium);
    const std::vector<GraspHint> editor = graspHints(g, a, HintReader::Editor);
    ASSERT_FALSE(editor.empty());
    EXPECT_EQ(editor.front().kind, HintKind::Balance);
    EXPECT_EQ(editor.front().text, "Balance Forces (Ctrl+B) finds contact forces that balance.");
    EXPECT_EQ(editor.front().brief, "Balance Forces: Ctrl+B");
    EXPECT_NE(find(editor, HintKind::ConcurrentNormals), nullptr);
    const std::vector<GraspHint> cli = graspHints(g, a, HintReader::CommandLine);
    EXPECT_TRUE(contains(cli.front().text, "prehensile-cli balance")) << cli.front().text;
    const std::vector<GraspHint> py = graspHints(g, a, HintReader::Python);
    EXPECT_TRUE(contains(py.front().text, "prehensile.balance(grasp)")) << py.front().text;

    const ForceBalance b = balanceForces(g);
    ASSERT_TRUE(b.balanced) << b.error;
    const Analysis balanced = analyze(*b.grasp);
    EXPECT_TRUE(balanced.inEquilibrium);
    EXPECT_EQ(find(graspHints(*b.grasp, balanced, HintReader::Editor), HintKind::Balance), nullptr);

    // The paper's grasp (a stadium: no circle) out of balance hears only that.
    Grasp paper = example("paper-example");
    paper.fingers[0].joints[0].link.contacts[0].normalForce *= 1.5;
    const std::vector<GraspHint> only = graspHints(paper, analyze(paper), HintReader::Editor);
    ASSERT_EQ(only.size(), 1u);
    EXPECT_EQ(only.front().kind, HintKind::Balance);
}

// Squeezed too hard: the hint names the top of the Sensitivities ranking, and moving it the way the
// hint says raises lambda_1, at the rate d lambda_1 / dp the analysis gives (central difference,
// step 1e-6 of the value: truncation ~1e-12 relative, round-off ~1e-10 of lambda_1 / 1e-6 = 1e-4
// relative at most, so 1e-3 relative holds with room).
TEST(GraspHints, UnstableNamesTheParameterAndTheWayThatRaisesLambdaMin)
{
    const Grasp g = example("unstable-squeeze");
    const Analysis a = analyze(g);
    ASSERT_EQ(a.verdict, Verdict::Unstable) << a.reason;
    ASSERT_LT(a.eigenvalues(0), 0.0);
    const std::vector<GraspHint> hints = graspHints(g, a, HintReader::Editor);
    const GraspHint* h = find(hints, HintKind::MoveParameter);
    ASSERT_NE(h, nullptr);
    const std::vector<RankedSensitivity> ranked = rankSensitivities(a, g);
    const Sensitivity& top = a.sensitivities[static_cast<std::size_t>(ranked.front().index)];
    EXPECT_EQ(h->parameter, parameterPath(top));
    EXPECT_DOUBLE_EQ(h->relative, ranked.front().relative);
    EXPECT_TRUE(contains(h->text, parameterLabel(top, g))) << h->text;
    EXPECT_TRUE(contains(h->text, h->direction > 0 ? "raise it" : "lower it")) << h->text;

    const double p = h->value;
    const double step = 1e-6 * std::abs(p);
    const auto lambdaAt = [&](double value) {
        Grasp moved = g;
        const ParameterResolution r = resolveParameter(moved, h->parameter);
        EXPECT_TRUE(r.ok()) << r.error;
        r.ref.set(value);
        return lambda1(moved);
    };
    const double slope = (lambdaAt(p + step) - lambdaAt(p - step)) / (2.0 * step);
    EXPECT_NEAR(slope, top.eigenvalueDerivatives(0), 1e-3 * std::abs(top.eigenvalueDerivatives(0)));
    EXPECT_EQ(slope > 0.0 ? 1 : -1, h->direction);
    // A 0.1 % move the way the hint says raises lambda_1 by about |e| / 10 % of |lambda_1| (the
    // second order term at that step is under 10 % of the first; a 1 % step would not do: lambda_2
    // lies 5 % above lambda_1 and the two cross).
    const double moved = lambdaAt(p * (1.0 + 0.001 * h->direction * (p > 0.0 ? 1.0 : -1.0)));
    EXPECT_GT(moved, a.eigenvalues(0));
    EXPECT_NEAR((moved - a.eigenvalues(0)) / std::abs(a.eigenvalues(0)), 0.001 * std::abs(h->relative),
                0.1 * 0.001 * std::abs(h->relative));

    // The top is the object's curvature: the hint also names the hand's own top parameter (a
    // stiffness or a link curvature), and moving that one its way raises lambda_1 too.
    ASSERT_EQ(top.kind, ParameterKind::KappaObject);
    EXPECT_TRUE(contains(h->text, "the object's curvature")) << h->text;
    const auto second = std::find_if(hints.begin(), hints.end(),
                                     [&](const GraspHint& x) { return x.kind == HintKind::MoveParameter && &x != h; });
    ASSERT_NE(second, hints.end());
    EXPECT_TRUE(contains(second->text, "Of the hand's own parameters")) << second->text;
    EXPECT_EQ(second->parameter.find("kappa_o"), std::string::npos) << second->parameter;
    Grasp hand = g;
    const ParameterResolution r = resolveParameter(hand, second->parameter);
    ASSERT_TRUE(r.ok()) << r.error;
    r.ref.set(second->value * (1.0 + 0.001 * second->direction * (second->value > 0.0 ? 1.0 : -1.0)));
    EXPECT_GT(lambda1(hand), a.eigenvalues(0));
}

// Marginal without concurrency: the free mode in words.
TEST(GraspHints, DisplacementsInWords)
{
    const double size = 0.03;
    // A turn about (12.3, -4) mm: v = zeta (c_y, -c_x).
    EXPECT_EQ(displacementWords(Eigen::Vector3d(-0.004, -0.0123, 1.0).normalized(), size),
              "turning about (12.3, -4) mm of the object frame");
    EXPECT_EQ(displacementWords(Eigen::Vector3d(1e-9, 0.0, 1.0), size), "turning about the object origin");
    EXPECT_EQ(displacementWords(Eigen::Vector3d(0.99, 0.1, 0.0).normalized(), size),
              "sliding mostly along the object's x axis");
    EXPECT_EQ(displacementWords(Eigen::Vector3d(0.1, -0.99, 1e-9).normalized(), size),
              "sliding mostly along the object's y axis");
    EXPECT_EQ(displacementWords(Eigen::Vector3d(0.6, 0.8, 0.0), size),
              "sliding along (0.60, 0.80) of the object frame");
}

// Marginal, and not by meeting normals: the free mode in words. No shipped example is marginal that
// way, so the paper's analysis is told its weakest eigenvalue is zero (the hint reads only the
// verdict, the eigenvectors and the grasp's geometry): its weakest mode is a turn (Table 1, mode 3).
TEST(GraspHints, MarginalNamesTheFreeMode)
{
    const Grasp g = example("paper-example");
    Analysis a = analyze(g);
    a.verdict = Verdict::Marginal;
    a.eigenvalues(0) = 0.0;
    const NormalConcurrency nc = normalConcurrency(g);
    ASSERT_TRUE(nc.allSliding);
    ASSERT_FALSE(nc.concurrent) << "largest miss " << nc.largestMiss;
    const std::vector<GraspHint> hints = graspHints(g, a, HintReader::Editor);
    ASSERT_EQ(hints.size(), 1u);
    const GraspHint& h = hints.front();
    EXPECT_EQ(h.kind, HintKind::FreeMode);
    const Eigen::Vector3d v = a.eigenvectors.col(0);
    ASSERT_TRUE(h.point.has_value());
    EXPECT_DOUBLE_EQ(h.point->x(), -v.y() / v.z());
    EXPECT_DOUBLE_EQ(h.point->y(), v.x() / v.z());
    EXPECT_TRUE(contains(h.text, "nothing resists " + displacementWords(v, 0.03)) ||
                contains(h.text, "nothing resists turning about"))
        << h.text;
    EXPECT_TRUE(contains(h.text, "misses that point")) << h.text;
    EXPECT_EQ(h.brief.rfind("free: turning about", 0), 0u) << h.brief;
}

// No hint for a stable grasp, nor for an analysis of another grasp.
TEST(GraspHints, StableGivesNoHintAndAMismatchedAnalysisNone)
{
    const Grasp g = example("paper-example");
    const Analysis a = analyze(g);
    ASSERT_TRUE(a.stable());
    EXPECT_TRUE(graspHints(g, a, HintReader::Editor).empty());
    const Analysis other = analyze(example("unstable-squeeze"));
    Grasp one = g;
    one.fingers.pop_back();
    EXPECT_TRUE(graspHints(one, other, HintReader::CommandLine).empty());
}
