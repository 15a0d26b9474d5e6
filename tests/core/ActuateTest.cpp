// Actuate (collision/Actuate.h): the fingers close as their tendons pull against the return
// springs. On the tendon examples: a layout-valid grasp with every computed force pressing, or the
// ejection reported; the order of an underactuated closing; the free posture against its closed
// form; the tension range that holds the tip-ejection example against its closed form; bad options.

#include "collision/Actuate.h"
#include "collision/LayoutFinding.h"
#include "geometry/Kinematics.h"
#include "geometry/LinkSurface.h"
#include "geometry/ObjectOutline.h"
#include "io/ProjectFile.h"
#include "mechanics/Actuation.h"
#include "mechanics/Analysis.h"
#include "model/JointCoupling.h"
#include "model/JointCouplingSlice.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

using namespace prehensile;

namespace {

Grasp example(const std::string& name)
{
    LoadResult r = loadProjectFile(std::string(PREHENSILE_SOURCE_DIR) + "/projects/" + name + ".grasp.json");
    if (!r.ok()) {
        ADD_FAILURE() << name << ": " << r.error.message;
        return {};
    }
    return *r.grasp;
}

/// Every contact's computed normal force (the actual forces), finger by finger.
std::vector<double> forces(const Grasp& g)
{
    std::optional<Grasp> computed;
    const Grasp& actual = graspWithActualForces(g, computed);
    std::vector<double> out;
    for (const Finger& f : actual.fingers) {
        for (const Contact& c : f.baseContacts) {
            out.push_back(c.normalForce);
        }
        for (const Joint& j : f.joints) {
            for (const Contact& c : j.link.contacts) {
                out.push_back(c.normalForce);
            }
        }
    }
    return out;
}

} // namespace

// The acceptance: Actuate on each tendon example closes to a layout-valid grasp whose computed
// forces all press (the gripper and its coupled form), or reports the ejection (the tip case). The
// example files hold what Actuate made: closing again gives their postures back (1e-9 rad: the
// touch is refined to 1e-13 of the tension, and each closing starts from the rest angles).
TEST(Actuate, TendonExamplesHoldOrReportTheEjection)
{
    for (const char* name : {"tendon-gripper", "tendon-gripper-coupled", "tendon-tip-ejection"}) {
        SCOPED_TRACE(name);
        const Grasp g = example(name);
        // The example is what Actuate makes of its open form (rest posture, no finger contacts).
        LoadResult open =
            loadProjectFile(std::string(PREHENSILE_SOURCE_DIR) + "/tests/data/actuate/" + name + ".open.grasp.json");
        ASSERT_TRUE(open.ok()) << open.error.message;
        const ActuateResult fromOpen = actuate(*open.grasp);
        ASSERT_TRUE(fromOpen.ok()) << (fromOpen.problems.empty() ? std::string() : fromOpen.problems.front());
        EXPECT_EQ(fromOpen.createdContacts, 4);
        for (std::size_t i = 0; i < 2; ++i) {
            for (std::size_t j = 0; j < 2; ++j) {
                EXPECT_EQ(fromOpen.grasp->fingers[i].joints[j].initialValue, g.fingers[i].joints[j].initialValue);
            }
        }
        const ActuateResult r = actuate(g);
        ASSERT_TRUE(r.ok()) << (r.problems.empty() ? std::string() : r.problems.front());
        EXPECT_FALSE(hasErrors(checkLayout(*r.grasp)));
        for (std::size_t i = 0; i < 2; ++i) {
            for (std::size_t j = 0; j < 2; ++j) {
                EXPECT_NEAR(r.grasp->fingers[i].joints[j].initialValue, g.fingers[i].joints[j].initialValue, 1e-9);
                EXPECT_EQ(r.grasp->fingers[i].joints[j].link.contacts.size(), 1u) << "every phalanx touches";
            }
        }
        EXPECT_FALSE(r.ejection.has_value()) << r.ejection->message;
        for (const double f : forces(*r.grasp)) {
            EXPECT_GT(f, 0.0);
        }
        const Analysis a = analyze(*r.grasp);
        EXPECT_TRUE(a.inEquilibrium) << a.reason;
        EXPECT_EQ(a.verdict, Verdict::Marginal) << a.reason; // a frictionless disc spins freely
    }
    // The tip example at 40 N, past the range that holds it: the proximal contact opens.
    ActuateOptions strong;
    strong.tension = 40.0;
    const ActuateResult r = actuate(example("tendon-tip-ejection"), strong);
    ASSERT_TRUE(r.ok()) << (r.problems.empty() ? std::string() : r.problems.front());
    EXPECT_FALSE(hasErrors(checkLayout(*r.grasp)));
    ASSERT_TRUE(r.ejection.has_value());
    EXPECT_NE(r.ejection->message.find("fingers[0].joints[0].contacts[0]: its computed normal force -"),
              std::string::npos)
        << r.ejection->message;
    EXPECT_NE(r.ejection->message.find("the proximal phalanx) leaves the object (ejection)"), std::string::npos);
    EXPECT_EQ(analyze(*r.grasp).verdict, Verdict::NotInEquilibrium);
}

// Underactuated order: the proximal phalanx stops first and the distal one wraps on at a higher
// tension; each held link touches the outline (|gap| within the contact making's 1e-7 m).
TEST(Actuate, ProximalStopsFirstAndTheDistalWrapsOn)
{
    const ActuateResult r = actuate(example("tendon-gripper"));
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r.joints.size(), 4u);
    for (int i = 0; i < 2; ++i) {
        const ActuatedJoint& proximal = r.joints[static_cast<std::size_t>(2 * i)];
        const ActuatedJoint& distal = r.joints[static_cast<std::size_t>(2 * i + 1)];
        EXPECT_EQ(proximal.cause, ActuatedJoint::Cause::Touch);
        EXPECT_EQ(proximal.touchingLink, 0);
        EXPECT_EQ(distal.cause, ActuatedJoint::Cause::Touch);
        EXPECT_EQ(distal.touchingLink, 1);
        EXPECT_LT(proximal.heldAt, distal.heldAt);
        EXPECT_GT(proximal.heldAt, 0.0);
        EXPECT_LT(distal.heldAt, 10.0);
        const ObjectOutline outline(*r.grasp);
        const Finger& f = r.grasp->fingers[static_cast<std::size_t>(i)];
        const FingerFrames frames = fingerFrames(f);
        for (std::size_t j = 0; j < 2; ++j) {
            EXPECT_LE(std::abs(linkGap(f.joints[j].link, frames.joints[j], outline).gap.gap), 1e-7);
        }
    }
    const std::vector<std::string> lines = describeActuation(*r.grasp, r);
    ASSERT_EQ(lines.size(), 4u);
    EXPECT_EQ(lines[0].rfind("fingers[0].joints[0] closed 90 deg -> 98.9 deg, held from 1.55", 0), 0u) << lines[0];
}

// With nothing to touch (the object far away) every joint is free to the final tension, and the
// posture is the closed form q = q_rest + K_q^-1 r t (1e-12 rad: one 2 x 2 solve), coupling included.
TEST(Actuate, FreeClosingIsTheSpringEquilibrium)
{
    Grasp g = example("tendon-gripper-coupled");
    g.objectPose.y = 1.0; // a metre up: out of reach
    ActuateOptions options;
    options.tension = 7.5;
    const ActuateResult r = actuate(g, options);
    ASSERT_TRUE(r.grasp.has_value()) << (r.problems.empty() ? std::string() : r.problems.front());
    bool said = false; // the fingers cannot reach: said in words
    for (const std::string& p : r.problems) {
        said = said || p.find("cannot reach the object: at the final tension it stays 9") != std::string::npos;
        EXPECT_EQ(p.find("q_max"), std::string::npos) << p; // not the held joints' shut ranges
    }
    EXPECT_TRUE(said) << (r.problems.empty() ? std::string("no problem") : r.problems.front());
    for (std::size_t i = 0; i < 2; ++i) {
        const Finger& f = g.fingers[i];
        const Eigen::Vector2d rest(*f.joints[0].restAngle, *f.joints[1].restAngle);
        const Eigen::Vector2d r_t = Eigen::Vector2d(f.tendons[0].radii[0], f.tendons[0].radii[1]) * 7.5;
        const Eigen::Vector2d q = rest + jointStiffnessMatrix(f).ldlt().solve(r_t);
        for (std::size_t j = 0; j < 2; ++j) {
            EXPECT_NEAR(r.grasp->fingers[i].joints[j].initialValue, q(static_cast<Eigen::Index>(j)), 1e-12);
            EXPECT_EQ(r.joints[2 * i + j].cause, ActuatedJoint::Cause::Free);
        }
    }
}

// The tension range that holds the tip-ejection example in its closed posture, from the two-phalanx
// virtual-work balance (docs/analysis.md, "Actuation"): with d = q - q_rest, c = (l_1 cos q_2 +
// a_2) / a_2, f_2 > 0 above t_2 = (K d)_2 / r_2 and f_1 > 0 below t_1 = ((K d)_1 - c (K d)_2) /
// (r_1 - c r_2) (r_1 < c r_2 here). The ends found by bisection on the computed forces' verdict
// match the closed form to 1e-9 relative (the bisection runs to 1e-13; the 2 x 2 solves round at 1e-15).
TEST(Actuate, TipEjectionHoldingRangeMatchesTheClosedForm)
{
    const Grasp g = example("tendon-tip-ejection");
    const Finger& f = g.fingers[0];
    const Eigen::MatrixXd k = jointStiffnessMatrix(f);
    const Eigen::Vector2d d(f.joints[0].initialValue - *f.joints[0].restAngle,
                            f.joints[1].initialValue - *f.joints[1].restAngle);
    const Eigen::Vector2d kd = k * d;
    const double r1 = f.tendons[0].radii[0];
    const double r2 = f.tendons[0].radii[1];
    const double a2 = f.joints[1].link.contacts[0].position;
    const double c = (f.joints[0].link.length * std::cos(f.joints[1].initialValue) + a2) / a2;
    const double t2 = kd(1) / r2;
    const double t1 = (kd(0) - c * kd(1)) / (r1 - c * r2);
    ASSERT_LT(r1, c * r2);
    ASSERT_LT(t2, t1) << "the posture holds over a range";
    std::printf("tip ejection: holds for %.6g N < t < %.6g N (file: %.6g N)\n", t2, t1, f.tendons[0].tension);
    const auto holds = [&g](double t) {
        Grasp h = g;
        for (Finger& fi : h.fingers) {
            if (!fi.tendons.empty()) {
                fi.tendons[0].tension = t;
            }
        }
        return !actuatedForces(h).problem.has_value();
    };
    const auto end = [&](double inside, double outside) {
        for (int k = 0; k < 200 && std::abs(outside - inside) > 1e-13 * std::abs(inside); ++k) {
            const double m = 0.5 * (inside + outside);
            (holds(m) ? inside : outside) = m;
        }
        return inside;
    };
    const double middle = 0.5 * (t1 + t2);
    ASSERT_TRUE(holds(middle));
    EXPECT_TRUE(holds(f.tendons[0].tension)); // the file's 28 N holds
    EXPECT_FALSE(holds(40.0));
    EXPECT_NEAR(end(middle, 0.0), t2, 1e-9 * t2);
    EXPECT_NEAR(end(middle, 2.0 * t1), t1, 1e-9 * t1);
}

// Bad options and grasps that cannot actuate are refused in words, naming the option or finger.
TEST(Actuate, RefusesInWords)
{
    const Grasp g = example("tendon-gripper");
    ActuateOptions negative;
    negative.tension = -1.0;
    ActuateResult r = actuate(g, negative);
    ASSERT_EQ(r.problems.size(), 1u);
    EXPECT_EQ(r.problems.front(), "--tension: expected a number >= 0 N, got -1");
    EXPECT_FALSE(r.grasp.has_value());

    ActuateOptions missing;
    missing.tension = 5.0;
    missing.tendon = 1;
    r = actuate(g, missing);
    ASSERT_EQ(r.problems.size(), 1u);
    EXPECT_EQ(r.problems.front(), "--tendon: fingers[0] has 1 tendon(s), so there is no tendon 1");

    Grasp two = g;
    two.fingers[0].tendons.push_back(two.fingers[0].tendons[0]);
    two.fingers[0].tendons[1].tension = 0.0;
    r = actuate(two, missing = ActuateOptions{5.0, std::nullopt});
    ASSERT_EQ(r.problems.size(), 1u);
    EXPECT_EQ(r.problems.front(), "fingers[0]: it has 2 tendons: pick the one the tension sets with --tendon");

    Grasp typed = g;
    for (Finger& f : typed.fingers) {
        for (Joint& j : f.joints) {
            j.restAngle.reset();
        }
    }
    r = actuate(typed);
    ASSERT_EQ(r.problems.size(), 1u);
    EXPECT_NE(r.problems.front().find("no finger is actuated"), std::string::npos);
}

// Inserting or removing a joint (the editor's Add/Remove Joint) resizes joint_stiffness and the
// tendons' radii: a new joint gets a zero row, column and radius; a removed one gives back its
// share, and putting it back restores the finger exactly.
TEST(JointCouplingSlice, FollowsTheJoints)
{
    Finger f;
    f.joints.resize(2);
    f.jointStiffness = {{1.0, 2.0}, {2.0, 3.0}};
    f.tendons.push_back({{0.01, 0.02}, 5.0, 1.0});
    const Finger original = f;

    f.joints.insert(f.joints.begin() + 1, Joint{});
    insertJointCoupling(f, 1);
    const std::vector<std::vector<double>> grown{{1.0, 0.0, 2.0}, {0.0, 0.0, 0.0}, {2.0, 0.0, 3.0}};
    EXPECT_EQ(f.jointStiffness, grown);
    EXPECT_EQ(f.tendons[0].radii, (std::vector<double>{0.01, 0.0, 0.02}));
    EXPECT_TRUE(validateJointCoupling(f, 0).empty());
    removeJointCoupling(f, 1);
    f.joints.erase(f.joints.begin() + 1);
    EXPECT_EQ(f, original);

    const JointCouplingSlice slice = removeJointCoupling(f, 0);
    f.joints.erase(f.joints.begin());
    EXPECT_EQ(slice.row, (std::vector<double>{1.0, 2.0}));
    EXPECT_EQ(slice.radii, (std::vector<double>{0.01}));
    EXPECT_EQ(f.jointStiffness, (std::vector<std::vector<double>>{{3.0}}));
    EXPECT_EQ(f.tendons[0].radii, (std::vector<double>{0.02}));
    f.joints.insert(f.joints.begin(), original.joints[0]);
    insertJointCoupling(f, 0, slice);
    EXPECT_EQ(f, original);

    Finger plain; // no joint_stiffness: none is made
    plain.joints.resize(1);
    plain.joints.push_back(Joint{});
    insertJointCoupling(plain, 1);
    EXPECT_TRUE(plain.jointStiffness.empty());
}
