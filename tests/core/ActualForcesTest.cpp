// The forces a grasp actually has (mechanics/Actuation.h, graspWithActualForces): every tool that
// reads normal forces reads an actuated finger's computed forces, not the 1 N placeholders. The
// paper example is actuated with rest angles chosen so that its tendons and return springs give
// exactly the paper's 2 N forces; each tool then answers as on the paper example with the forces
// typed (its "twin"), and unlike on the placeholders.

#include "TestGrasps.h"
#include "equilibrium/ForceBalance.h"
#include "export/MjcfExport.h"
#include "geometry/Kinematics.h"
#include "io/ProjectFile.h"
#include "mechanics/Actuation.h"
#include "mechanics/Analysis.h"
#include "mechanics/ContactJacobian.h"
#include "mechanics/LargeMotionSolver.h"
#include "model/JointCoupling.h"
#include "quality/LoadMargin.h"

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

using namespace prehensile;

namespace {

/// The paper example with a tendon per finger, forces typed (2 N): not actuated.
Grasp typedTwin()
{
    Grasp g = test::paperExample();
    for (Finger& f : g.fingers) {
        f.tendons.push_back({{0.01, 0.008}, 2e4, 5.0});
    }
    return g;
}

/// The twin actuated: each joint's rest angle is q0 - K_q^-1 (tau + r t), tau the joint torques of
/// the twin's forces, so J^T f = r t - K_q (q0 - q_rest) gives those forces back; the typed forces
/// are replaced by `placeholder`.
Grasp actuatedPaperExample(double placeholder = 1.0)
{
    Grasp g = typedTwin();
    const Transform2 pose = fromPose(g.objectPose);
    for (Finger& f : g.fingers) {
        const Eigen::VectorXd tau = fingerJacobians(f, pose).jointTorques;
        const Eigen::VectorXd rt = Eigen::Map<const Eigen::VectorXd>(f.tendons[0].radii.data(), 2) * 5.0;
        const Eigen::VectorXd deflection = jointStiffnessMatrix(f).ldlt().solve(tau + rt);
        for (std::size_t j = 0; j < f.joints.size(); ++j) {
            f.joints[j].restAngle = f.joints[j].initialValue - deflection(static_cast<Eigen::Index>(j));
            f.joints[j].link.contacts[0].normalForce = placeholder;
        }
    }
    return g;
}

double force(const Grasp& g, int finger, int joint)
{
    return g.fingers[static_cast<std::size_t>(finger)]
        .joints[static_cast<std::size_t>(joint)]
        .link.contacts[0]
        .normalForce;
}

} // namespace

// The helper: no copy when nothing is actuated; the computed forces otherwise (the rest angles are
// built from the twin's 2 N forces: 1e-12 relative is the rounding of the 2 x 2 solves).
TEST(ActualForces, AreTheTypedOnesOrTheComputedOnes)
{
    const Grasp twin = typedTwin();
    std::optional<Grasp> computed;
    EXPECT_EQ(&graspWithActualForces(twin, computed), &twin);
    EXPECT_FALSE(computed.has_value());
    const Grasp actuated = actuatedPaperExample();
    const Grasp& actual = graspWithActualForces(actuated, computed);
    ASSERT_TRUE(computed.has_value());
    EXPECT_EQ(&actual, &*computed);
    for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) {
            EXPECT_EQ(force(actuated, i, j), 1.0);
            EXPECT_NEAR(force(actual, i, j), 2.0, 2e-12);
        }
    }
}

// Balance: every force computed is a check (the paper's forces balance the object); one finger
// actuated holds its computed forces and balances the other's around them; an ejection is
// refused with the actuation's words.
TEST(ActualForces, BalanceHoldsTheComputedForces)
{
    const ForceBalance all = balanceForces(actuatedPaperExample());
    ASSERT_TRUE(all.balanced) << all.error;
    for (Eigen::Index c = 0; c < all.forces.size(); ++c) {
        EXPECT_NEAR(all.forces(c), 2.0, 2e-12);
    }
    EXPECT_LT(all.residual.norm(), 1e-9);

    Grasp half = actuatedPaperExample();
    for (Joint& j : half.fingers[1].joints) {
        j.restAngle.reset(); // finger 1 typed, at 1 N: the balance moves it to carry finger 0's 2 N
        j.link.contacts[0].normalForce = 1.0;
    }
    const ForceBalance b = balanceForces(half);
    ASSERT_TRUE(b.balanced) << b.error;
    ASSERT_TRUE(b.grasp.has_value());
    EXPECT_EQ(force(*b.grasp, 0, 0), 1.0); // derived, never stored: the placeholders stay
    std::optional<Grasp> computed;
    const Grasp& actual = graspWithActualForces(*b.grasp, computed);
    EXPECT_NEAR(force(actual, 0, 0), 2.0, 2e-12); // held as computed
    EXPECT_NEAR(force(actual, 0, 1), 2.0, 2e-12);
    EXPECT_NEAR(b.forces(0), 2.0, 2e-12);
    EXPECT_NEAR(force(*b.grasp, 1, 0), 2.0, 1e-6); // the symmetric balance, to the LSI's rounding
    EXPECT_NEAR(force(*b.grasp, 1, 1), 2.0, 1e-6);
    EXPECT_LT(b.residual.norm(), 1e-8); // the held forces' slab of 1e-9 relative, times 4 contacts

    Grasp unbalanced = actuatedPaperExample();
    unbalanced.fingers[0].tendons[0].tension = 6.0; // finger 0 presses harder than finger 1
    const ForceBalance u = balanceForces(unbalanced);
    EXPECT_FALSE(u.balanced);
    EXPECT_NE(u.error.find("every normal force comes from the actuation"), std::string::npos) << u.error;

    Grasp ejected = actuatedPaperExample();
    ejected.fingers[0].tendons[0].radii = {0.01, 0.03}; // the distal joint pulled hard: the proximal contact opens
    ejected.fingers[0].tendons[0].tension = 20.0;
    const ActuatedForces opens = actuatedForces(ejected);
    ASSERT_TRUE(opens.problem.has_value());
    ASSERT_NE(opens.problem->message.find("ejection"), std::string::npos) << opens.problem->message;
    const ForceBalance e = balanceForces(ejected);
    EXPECT_FALSE(e.balanced);
    EXPECT_NE(e.error.find("ejection"), std::string::npos) << e.error;
}

// Load margins, large motions and the MJCF export answer as on the twin, bit for bit where the
// same numbers go in (the computed forces equal the twin's to 2e-12: 1e-9 relative on results).
TEST(ActualForces, MarginsMotionsAndExportReadTheComputedForces)
{
    const Grasp twin = typedTwin();
    const Grasp actuated = actuatedPaperExample();
    const Analysis at = analyze(twin);
    const Analysis aa = analyze(actuated);
    ASSERT_EQ(at.verdict, Verdict::Stable) << at.reason;
    ASSERT_EQ(aa.verdict, Verdict::Stable) << aa.reason;

    const LoadMargin mt = loadMargin(twin, at, 36);
    const LoadMargin ma = loadMargin(actuated, aa, 36);
    ASSERT_TRUE(mt.ok && ma.ok) << mt.error << ma.error;
    EXPECT_NEAR(ma.weakest.margin, mt.weakest.margin, 1e-9 * mt.weakest.margin);
    for (Eigen::Index c = 0; c < ma.normalForces.size(); ++c) {
        EXPECT_NEAR(ma.normalForces(c), 2.0, 2e-12);
    }
    // With the placeholders read, the margin would be that of 1 N forces: about half.
    Grasp placeholders = twin;
    for (Finger& f : placeholders.fingers) {
        for (Joint& j : f.joints) {
            j.link.contacts[0].normalForce = 1.0;
        }
    }
    const LoadMargin mp = loadMargin(placeholders, analyze(placeholders), 36);
    ASSERT_TRUE(mp.ok);
    EXPECT_GT(std::abs(mp.weakest.margin - mt.weakest.margin), 0.1 * mt.weakest.margin);

    const Eigen::Vector3d eps(1e-4, -2e-4, 3e-3);
    const LargeMotionResult lt = LargeMotionSolver(twin).solve(eps);
    const LargeMotionResult la = LargeMotionSolver(actuated).solve(eps);
    ASSERT_TRUE(lt.ok && la.ok) << lt.message << la.message;
    EXPECT_NEAR(la.energy, lt.energy, 1e-9 * std::abs(lt.energy));

    const MjcfModel xt = exportMjcf(twin);
    const MjcfModel xa = exportMjcf(actuated);
    ASSERT_EQ(xa.contacts.size(), xt.contacts.size());
    for (std::size_t c = 0; c < xa.contacts.size(); ++c) {
        EXPECT_NEAR(xa.contacts[c].normalForce, 2.0, 2e-12);
        EXPECT_NEAR(xa.contacts[c].margin, xt.contacts[c].margin, 1e-12 * xt.contacts[c].margin);
    }
    ASSERT_EQ(xa.springReferences.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        for (std::size_t j = 0; j < 2; ++j) {
            EXPECT_NEAR(xa.springReferences[i][j], xt.springReferences[i][j], 1e-12);
        }
    }
}

// A tool that rescaled an actuated finger's forces (a squeeze, a balance) leaves values the file
// cannot hold: holdActuatedPlaceholders puts the placeholders back, and the grasp then writes and
// reads back equal, as the editor's document does after every edit.
TEST(ActualForces, PlaceholdersAreHeldSoTheGraspReadsBackAsItIs)
{
    Grasp g = actuatedPaperExample();
    EXPECT_FALSE(holdActuatedPlaceholders(g)); // as built: every placeholder in place
    g.fingers[0].joints[1].link.contacts[0].normalForce = 3.7;
    g.fingers[1].joints[0].link.contacts[0].normalForce = 0.2;
    const LoadResult before = parseProject(serializeProject(g));
    ASSERT_TRUE(before.ok()) << before.error.message;
    EXPECT_FALSE(*before.grasp == g); // the file cannot hold a rescaled computed force
    EXPECT_TRUE(holdActuatedPlaceholders(g));
    EXPECT_EQ(force(g, 0, 1), actuatedForcePlaceholder);
    EXPECT_EQ(force(g, 1, 0), actuatedForcePlaceholder);
    const LoadResult back = parseProject(serializeProject(g));
    ASSERT_TRUE(back.ok()) << back.error.message;
    EXPECT_TRUE(*back.grasp == g);
}
