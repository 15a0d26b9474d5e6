// Parameter paths and sweeps: each point is analyze() of the grasp with the value set.

#include "design/ParameterSweep.h"
#include "ExampleProjects.h"
#include "TestGrasps.h"
#include "geometry/ContactGeometry.h"
#include "geometry/OutlineContacts.h"
#include "mechanics/Analysis.h"
#include "mechanics/ParameterPath.h"

#include <atomic>
#include <gtest/gtest.h>
#include <limits>

using namespace prehensile;

TEST(ParameterPath, ResolvesEveryKindOfParameter)
{
    Grasp g = test::paperExample();
    g.fingers[1].baseContacts.push_back(g.fingers[1].joints[0].link.contacts[0]);
    struct Case {
        const char* path;
        double* expected;
        const char* unit;
    };
    Contact& c = g.fingers[0].joints[1].link.contacts[0];
    const Case cases[] = {
        {"object.pose.x", &g.objectPose.x, "m"},
        {"object.pose.theta", &g.objectPose.theta, "rad"},
        {"fingers[1].base.y", &g.fingers[1].base.y, "m"},
        {"fingers[0].joints[1].q0", &g.fingers[0].joints[1].initialValue, "rad"},
        {"fingers[0].joints[0].offset_angle", &g.fingers[0].joints[0].offsetAngle, "rad"},
        {"fingers[0].joints[0].stiffness", &g.fingers[0].joints[0].stiffness, "Nm/rad"},
        {"fingers[0].joints[0].length", &g.fingers[0].joints[0].link.length, "m"},
        {"fingers[0].joints[1].contacts[0].position", &c.position, "m"},
        {"fingers[0].joints[1].contacts[0].surface_offset", &c.surfaceOffset, "m"},
        {"fingers[0].joints[1].contacts[0].normal_tilt", &c.normalTilt, "rad"},
        {"fingers[0].joints[1].contacts[0].kappa_f", &c.kappaFinger, "1/m"},
        {"fingers[0].joints[1].contacts[0].kappa_o", &c.kappaObject, "1/m"},
        {"fingers[0].joints[1].contacts[0].normal_force", &c.normalForce, "N"},
        {"fingers[0].joints[1].contacts[0].surface_stiffness.x", &c.surfaceStiffness(0, 0), "N/m"},
        {"fingers[0].joints[1].contacts[0].surface_stiffness.zeta", &c.surfaceStiffness(2, 2), "Nm/rad"},
        {"fingers[0].joints[1].contacts[0].surface_stiffness.x_zeta", &c.surfaceStiffness(0, 2), "N/rad"},
        {"fingers[1].contacts[0].kappa_o", &g.fingers[1].baseContacts[0].kappaObject, "1/m"},
        {"object.outline.radius", &g.objectShape.radius, "m"},
        {"object.outline.semi_axis_x", &g.objectShape.semiAxisX, "m"},
        {"object.outline.semi_axis_y", &g.objectShape.semiAxisY, "m"},
        {"object.outline.length", &g.objectShape.length, "m"},
        {"object.outline.placement.x", &g.objectShape.placement.x, "m"},
        {"object.outline.placement.theta", &g.objectShape.placement.theta, "rad"},
    };
    for (const Case& k : cases) {
        const ParameterResolution r = resolveParameter(g, k.path);
        ASSERT_TRUE(r.ok()) << k.path << ": " << r.error;
        EXPECT_EQ(r.unit, k.unit) << k.path;
        // Only the outline's values are marked as reaching the analysis through kappa_o.
        EXPECT_EQ(r.outline, std::string_view(k.path).starts_with("object.outline.")) << k.path;
        const double old = *k.expected;
        r.ref.set(old + 0.25);
        EXPECT_EQ(*k.expected, old + 0.25) << k.path;
        EXPECT_EQ(r.ref.value(), old + 0.25) << k.path;
    }
    // Off-diagonals of S_p stay symmetric.
    EXPECT_EQ(c.surfaceStiffness(2, 0), c.surfaceStiffness(0, 2));
    // Prismatic units.
    g.fingers[0].joints[0].type = JointType::Prismatic;
    EXPECT_EQ(resolveParameter(g, "fingers[0].joints[0].q0").unit, "m");
    EXPECT_EQ(resolveParameter(g, "fingers[0].joints[0].stiffness").unit, "N/m");
}

// Each error starts with the path up to the part that is wrong and says what is wrong.
TEST(ParameterPath, ErrorsNameTheBadPart)
{
    Grasp g = test::paperExample();
    const std::pair<const char*, const char*> cases[] = {
        {"", "parameter path: the path is empty"},
        {"fingers[2].base.x", "fingers[2]: there are 2 fingers (fingers[0] to fingers[1])"},
        {"fingers[0].joints[5].q0", "fingers[0].joints[5]: there are 2 joints on this finger (fingers[0].joints[0] to "
                                    "fingers[0].joints[1])"},
        {"fingers[0].contacts[0].kappa_o", "fingers[0].contacts[0]: there are 0 palm contacts on this finger"},
        {"fingers[0].joints[1].contacts[0].kapa_o", "fingers[0].joints[1].contacts[0].kapa_o: unknown parameter"},
        {"fingers[0].joints[1].contacts[0].surface_stiffness.w",
         "fingers[0].joints[1].contacts[0].surface_stiffness.w: unknown entry of S_p"},
        {"fingers[0].joints[1].contacts[0].surface_stiffness",
         "fingers[0].joints[1].contacts[0].surface_stiffness: expected an entry of S_p"},
        {"fingers[x].base.x", "fingers[x]: expected a non-negative index in brackets"},
        {"fingers.base.x", "fingers: expected an index, as in fingers[0]"},
        {"fingers[0].jonts[0].q0", "fingers[0].jonts[0]: unknown key"},
        {"fingers[0].joints[0].q0.x", "fingers[0].joints[0].q0.x: unexpected part \"x\" after a scalar parameter"},
        {"fingers[0].joints[0]..q0", "fingers[0].joints[0].: expected a key"},
        {"object.outline.radios", "object.outline.radios: unknown parameter (allowed: \"radius\""},
        {"object.outline", "object.outline: expected an outline parameter"},
        {"object.outline.placement.z", "object.outline.placement.z: unknown parameter"},
        {"object.shape.radius", "object.shape: unknown key (allowed: \"pose\", \"outline\", \"mass\", "
                                "\"centre_of_mass\", \"external_wrench\")"},
        {"hand.x", "hand: unknown key"},
        {"object.pose.z", "object.pose.z: unknown parameter (allowed: \"x\", \"y\", \"theta\")"},
    };
    for (const auto& [path, start] : cases) {
        const ParameterResolution r = resolveParameter(g, path);
        EXPECT_FALSE(r.ok()) << path;
        EXPECT_EQ(r.error.rfind(start, 0), 0u) << path << " gave: " << r.error;
    }
}

// Every point of a sweep equals analyze() of a copy of the grasp with the parameter set.
TEST(ParameterSweep, EachPointEqualsAnalyzeWithTheValueSet)
{
    const std::pair<const char*, std::pair<double, double>> sweeps[] = {
        {"fingers[0].joints[1].contacts[0].kappa_o", {0.0, 300.0}},
        {"fingers[1].joints[0].stiffness", {1.0, 30.0}},
        {"fingers[0].joints[1].contacts[0].surface_stiffness.y", {100.0, 900.0}},
        {"fingers[0].joints[0].q0", {0.7, 0.9}},
        {"fingers[0].joints[1].contacts[0].position", {0.01, 0.02}},
        {"object.pose.theta", {-0.1, 0.1}},
        {"fingers[1].base.x", {-0.012, -0.008}},
        {"fingers[0].joints[1].contacts[0].normal_force", {0.5, 6.0}},
    };
    const Grasp g = test::paperExample();
    for (const auto& [path, range] : sweeps) {
        const SweepResult r = sweepParameter(g, path, range.first, range.second, 13);
        ASSERT_TRUE(r.ok) << path << ": " << r.error;
        ASSERT_EQ(r.points.size(), 13u);
        EXPECT_EQ(r.points.front().value, range.first);
        EXPECT_EQ(r.points.back().value, range.second);
        for (const SweepPoint& p : r.points) {
            Grasp copy = g;
            resolveParameter(copy, path).ref.set(p.value);
            const Analysis a = analyze(copy, AnalysisOptions{.sensitivities = false, .tolerances = {}});
            EXPECT_EQ(p.verdict, a.verdict) << path << " = " << p.value;
            EXPECT_EQ(p.valid, a.valid());
            EXPECT_EQ(p.eigenvalues, a.eigenvalues) << path << " = " << p.value; // bit for bit
            EXPECT_EQ(p.wrench, a.wrench) << path << " = " << p.value;
        }
    }
}

// The paper example loses stability as kappa_o of the distal contacts grows: one sweep of all
// four object curvatures is not a single path, so sweep one and check the crossing against a
// bisection of analyze().
TEST(ParameterSweep, ZeroCrossingOfTheSmallestEigenvalueIsInterpolated)
{
    const Grasp g = test::paperExample();
    const std::string path = "fingers[0].joints[1].contacts[0].kappa_o";
    const SweepResult r = sweepParameter(g, path, 0.0, 300.0, 301);
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(r.currentValue, 100.0);
    EXPECT_EQ(r.unit, "1/m");
    for (const ZeroCrossing& z : r.zeroCrossings) {
        // lambda_1 at the crossing is small against its neighbours (linear interpolation over
        // a 1 1/m step).
        Grasp copy = g;
        resolveParameter(copy, path).ref.set(z.value);
        const Analysis a = analyze(copy);
        Grasp left = g;
        resolveParameter(left, path).ref.set(z.value - 1.0);
        EXPECT_LT(std::abs(a.eigenvalues(0)), 0.05 * std::abs(analyze(left).eigenvalues(0))) << z.value;
        EXPECT_EQ(analyze(left).eigenvalues(0) > 0.0, z.stabilityLost);
    }
    // Synthetic: lambda_1 = 1, -1 between values 0 and 1 crosses at 0.5; a marginal zero has no sign.
    std::vector<SweepPoint> pts(4);
    const double values[] = {0.0, 1.0, 2.0, 3.0};
    const double lambdas[] = {1.0, -1.0, 0.0, 3.0};
    for (int k = 0; k < 4; ++k) {
        pts[static_cast<std::size_t>(k)].value = values[k];
        pts[static_cast<std::size_t>(k)].valid = true;
        pts[static_cast<std::size_t>(k)].eigenvalues = Eigen::Vector3d(lambdas[k], 5.0, 6.0);
    }
    const std::vector<ZeroCrossing> z = eigenvalueZeroCrossings(pts);
    ASSERT_EQ(z.size(), 2u);
    EXPECT_DOUBLE_EQ(z[0].value, 0.5);
    EXPECT_TRUE(z[0].stabilityLost);
    EXPECT_DOUBLE_EQ(z[1].value, 1.0 + 2.0 * 0.25); // between (1, -1) and (3, 3)
    EXPECT_FALSE(z[1].stabilityLost);
}

TEST(ParameterSweep, StopsWhenCancelled)
{
    const Grasp g = test::paperExample();
    std::atomic<bool> cancel{true};
    SweepOptions o;
    o.cancel = &cancel;
    const SweepResult r = sweepParameter(g, "fingers[0].joints[0].stiffness", 1.0, 2.0, 1000, o);
    EXPECT_TRUE(r.ok);
    EXPECT_TRUE(r.cancelled);
    EXPECT_TRUE(r.points.empty());
}

TEST(ParameterSweep, RefusesABadPathOrRange)
{
    const Grasp g = test::paperExample();
    EXPECT_EQ(sweepParameter(g, "fingers[3].base.x", 0, 1, 5).error.rfind("fingers[3]: ", 0), 0u);
    EXPECT_EQ(sweepParameter(g, "fingers[0].base.x", 0, 1, 1).error.rfind("steps", 0), 0u);
    EXPECT_FALSE(sweepParameter(g, "fingers[0].base.x", 0, std::nan(""), 5).ok);
}

// A value the model refuses (s_a <= 0) gives degenerate points, not a failed sweep.
TEST(ParameterSweep, DegeneratePointsAreMarkedAndSkippedForCrossings)
{
    const Grasp g = test::paperExample();
    const SweepResult r = sweepParameter(g, "fingers[0].joints[0].stiffness", -1.0, 1.0, 3);
    ASSERT_TRUE(r.ok);
    EXPECT_FALSE(r.points[0].valid);
    EXPECT_EQ(r.points[0].verdict, Verdict::Degenerate);
    EXPECT_FALSE(r.points[1].valid); // s_a = 0
    EXPECT_TRUE(r.points[2].valid);
}

// The outline's sizes enter an analysis only through the kappa_o of the contacts that follow the
// outline: a sweep of one re-applies the outline's curvatures at every step (as the editor does on
// an edit), a step with no outline of that size (radius <= 0) has no analysis, and a grasp without
// an outline refuses the sweep.
TEST(ParameterSweep, AnOutlineSizeReachesTheAnalysisThroughTheContactsThatFollowIt)
{
    Grasp g = test::paperExample();
    ASSERT_EQ(g.objectShape.kind, OutlineKind::Stadium);
    for (Finger& f : g.fingers) {
        for (Joint& j : f.joints) {
            for (Contact& c : j.link.contacts) {
                c.kappaObjectFromOutline = true;
            }
        }
    }
    deriveContactGeometry(g);
    const SweepResult r = sweepParameter(g, "object.outline.radius", -0.002, 0.014, 9);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.unit, "m");
    EXPECT_EQ(r.currentValue, g.objectShape.radius);
    ASSERT_EQ(r.points.size(), 9u);
    int analysed = 0;
    for (const SweepPoint& p : r.points) {
        if (p.value <= 0.0) {
            EXPECT_FALSE(p.valid) << "radius " << p.value;
            continue;
        }
        Grasp copy = g;
        copy.objectShape.radius = p.value;
        deriveContactGeometry(copy);
        const Analysis a = analyze(copy, AnalysisOptions{.sensitivities = false, .tolerances = {}});
        EXPECT_EQ(p.verdict, a.verdict) << "radius " << p.value;
        EXPECT_EQ(p.eigenvalues, a.eigenvalues) << "radius " << p.value; // bit for bit
        analysed += p.valid ? 1 : 0;
    }
    EXPECT_GE(analysed, 6);
    EXPECT_NE(r.points[3].eigenvalues, r.points.back().eigenvalues); // the radius reached the analysis

    Grasp bare = g;
    bare.objectShape = ObjectShape{};
    const SweepResult none = sweepParameter(bare, "object.outline.radius", 0.005, 0.01, 3);
    EXPECT_FALSE(none.ok);
    EXPECT_EQ(none.error, "object.outline.radius: the object has no outline");
}

// Where rigid surfaces immobilise the object in some direction its eigenvalue is +infinity: the
// zero band comes from the finite ones, so lambda_1 still crosses; a lambda_1 that is itself
// infinite (immobilised in every direction) has no sign, and no crossing spans it.
TEST(ParameterSweep, ZeroCrossingsIgnoreImmobilisedEigenvalues)
{
    constexpr double inf = std::numeric_limits<double>::infinity();
    const auto point = [](double value, double l1, double l2, double l3) {
        SweepPoint p;
        p.value = value;
        p.valid = true;
        p.eigenvalues = Eigen::Vector3d(l1, l2, l3);
        return p;
    };
    const std::vector<ZeroCrossing> z =
        eigenvalueZeroCrossings({point(0.0, 1.0, 10.0, inf), point(1.0, -3.0, 10.0, inf)});
    ASSERT_EQ(z.size(), 1u);
    EXPECT_DOUBLE_EQ(z[0].value, 0.25);
    EXPECT_TRUE(z[0].stabilityLost);
    EXPECT_TRUE(eigenvalueZeroCrossings({point(0.0, inf, inf, inf), point(1.0, -3.0, 10.0, inf)}).empty());
}
