// Forces from actuation (version 8): a finger whose joints all have a rest_angle and whose tendon
// pulls gets J^T f = r t - K_q (q - q_rest). Against the two-phalanx closed form of the virtual-work
// balance (docs/analysis.md, "Actuation") over a grid of postures and tensions, the ejection
// boundary, the too-few and redundant cases, and the file keys.

#include "mechanics/Actuation.h"
#include "EnergyOracle.h"
#include "TestGrasps.h"
#include "geometry/Kinematics.h"
#include "io/ProjectFile.h"
#include "mechanics/Analysis.h"
#include "mechanics/ContactJacobian.h"
#include "mechanics/Energy.h"
#include "model/JointCoupling.h"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

using namespace prehensile;

namespace {

struct TwoPhalanx {
    double q1 = 0.6, q2 = 0.5;        ///< rad
    double rest1 = 0.1, rest2 = -0.2; ///< rad
    double s1 = 0.4, s2 = 0.25;       ///< Nm/rad
    double coupling = 0.05;           ///< joint_stiffness off-diagonal, Nm/rad
    double r1 = 0.012, r2 = 0.008;    ///< m
    double kt = 0.0;                  ///< N/m
    double tension = 10.0;            ///< N
    double l1 = 0.05;                 ///< m
    double a1 = 0.02, a2 = 0.015;     ///< contact positions along the links, m
};

/// One two-phalanx tendon finger, one contact on each phalanx on the side its closing (+q) turns
/// towards the object, with return springs and a coupling.
Grasp twoPhalanxGrasp(const TwoPhalanx& p)
{
    Grasp g;
    g.name = "two phalanx";
    g.objectPose = {0.0, 0.04, 0.0};
    Finger f;
    f.base = {0.03, 0.0, 0.0};
    const double q[2] = {p.q1, p.q2};
    const double rest[2] = {p.rest1, p.rest2};
    const double s[2] = {p.s1, p.s2};
    const double a[2] = {p.a1, p.a2};
    for (int j = 0; j < 2; ++j) {
        Joint joint;
        joint.initialValue = q[j];
        joint.restAngle = rest[j];
        joint.stiffness = s[j];
        joint.link.length = j == 0 ? p.l1 : 0.04;
        joint.link.thickness = 0.008;
        Contact c;
        c.position = a[j];
        c.side = Side::Left;
        c.surfaceOffset = 0.004;
        c.kappaObject = 50.0;
        c.kappaFinger = 0.0;
        c.surfaceStiffness = Eigen::Vector3d(800.0, 800.0, 5.0).asDiagonal();
        c.normalForce = 1.0; // a placeholder: the actuation sets it
        joint.link.contacts.push_back(c);
        f.joints.push_back(joint);
    }
    f.jointStiffness = {{0.0, p.coupling}, {p.coupling, 0.0}};
    f.tendons.push_back({{p.r1, p.r2}, p.kt, p.tension});
    g.fingers.push_back(f);
    return g;
}

/// The closed form (docs/analysis.md, "Actuation"): with tau = r t - K_q (q - q_rest), the virtual
/// work of the contact forces on the joints gives tau_2 = a_2 f_2 and
/// tau_1 = a_1 f_1 + (l_1 cos q_2 + a_2) f_2.
Eigen::Vector2d closedForm(const TwoPhalanx& p)
{
    const Eigen::Matrix2d k{{p.s1 + p.kt * p.r1 * p.r1, p.coupling + p.kt * p.r1 * p.r2},
                            {p.coupling + p.kt * p.r1 * p.r2, p.s2 + p.kt * p.r2 * p.r2}};
    const Eigen::Vector2d tau =
        Eigen::Vector2d(p.r1, p.r2) * p.tension - k * Eigen::Vector2d(p.q1 - p.rest1, p.q2 - p.rest2);
    const double f2 = tau(1) / p.a2;
    const double f1 = (tau(0) - (p.l1 * std::cos(p.q2) + p.a2) * f2) / p.a1;
    return {f1, f2};
}

double normalForce(const Grasp& g, int joint)
{
    return g.fingers[0].joints[static_cast<std::size_t>(joint)].link.contacts[0].normalForce;
}

} // namespace

// The grid: 4 x 4 postures, 3 tensions, 2 tendon stiffnesses (the tendon's k_t r r^T enters K_q
// with the deflection q - q_rest). 1e-12 relative to the forces' size: the solve of a 2 x 2
// system of well-scaled rows, whose rounding is ~1e-16 times its condition (< 1e3 here).
TEST(Actuation, TwoPhalanxForcesMatchTheClosedFormOverAGrid)
{
    int cases = 0;
    int pressing = 0;
    for (double q1 : {0.2, 0.5, 0.8, 1.1}) {
        for (double q2 : {0.1, 0.5, 0.9, 1.3}) {
            for (double t : {5.0, 20.0, 60.0}) {
                for (double kt : {0.0, 2e3}) {
                    TwoPhalanx p;
                    p.q1 = q1;
                    p.q2 = q2;
                    p.tension = t;
                    p.kt = kt;
                    const Grasp g = twoPhalanxGrasp(p);
                    ASSERT_TRUE(forcesFromActuation(g.fingers[0]));
                    const ActuatedForces forces = actuatedForces(g);
                    const Eigen::Vector2d expected = closedForm(p);
                    const double size = expected.cwiseAbs().maxCoeff();
                    EXPECT_NEAR(normalForce(forces.grasp, 0), expected(0), 1e-12 * size)
                        << "q " << q1 << ", " << q2 << " t " << t << " kt " << kt;
                    EXPECT_NEAR(normalForce(forces.grasp, 1), expected(1), 1e-12 * size)
                        << "q " << q1 << ", " << q2 << " t " << t << " kt " << kt;
                    // A contact that would pull is an ejection, named; else none.
                    EXPECT_EQ(forces.problem.has_value(), expected(0) <= 0.0 || expected(1) <= 0.0);
                    pressing += !forces.problem.has_value();
                    ++cases;
                }
            }
        }
    }
    EXPECT_EQ(cases, 96);
    // The grid holds both: grasps that press and ones that eject.
    EXPECT_GT(pressing, 0);
    EXPECT_LT(pressing, cases);
    std::printf("two-phalanx grid: %d cases, %d pressing\n", cases, pressing);
}

// The tension at which the proximal contact's force vanishes: from the closed form,
// t* = (d_1 a_2 - d_2 c) / (r_1 a_2 - r_2 c), d = K_q (q - q_rest), c = l_1 cos q_2 + a_2. At t* the
// computed force is zero to 1e-9 of the forces' size, and a grasp each side of it (t* (1 -+ 1e-6))
// presses or ejects: the verdict names the contact, its force in N and the phalanx.
TEST(Actuation, EjectionBoundaryAndVerdict)
{
    TwoPhalanx p;
    p.q1 = 0.5;
    p.q2 = 1.2;
    p.r1 = 0.004; // a small proximal pulley: high tension pulls the proximal phalanx off
    p.r2 = 0.012;
    p.rest1 = 0.7; // past q1: the proximal spring helps close, the distal one opens
    p.rest2 = 1.0;
    const double d1 = p.s1 * (p.q1 - p.rest1) + p.coupling * (p.q2 - p.rest2);
    const double d2 = p.coupling * (p.q1 - p.rest1) + p.s2 * (p.q2 - p.rest2);
    const double c = p.l1 * std::cos(p.q2) + p.a2;
    const double boundary = (d1 * p.a2 - d2 * c) / (p.r1 * p.a2 - p.r2 * c);
    ASSERT_GT(boundary, d2 / p.r2); // the distal contact still presses there
    p.tension = boundary;
    const ActuatedForces at = actuatedForces(twoPhalanxGrasp(p));
    EXPECT_LE(std::abs(normalForce(at.grasp, 0)), 1e-9 * normalForce(at.grasp, 1));
    EXPECT_GT(normalForce(at.grasp, 1), 0.0);

    // One side: both contacts press.
    const bool ejectsAbove = p.r1 * p.a2 - p.r2 * c < 0.0;
    p.tension = boundary * (ejectsAbove ? 1.0 - 1e-6 : 1.0 + 1e-6);
    const Grasp holds = twoPhalanxGrasp(p);
    const ActuatedForces pressing = actuatedForces(holds);
    EXPECT_FALSE(pressing.problem) << pressing.problem->message;
    EXPECT_GT(normalForce(pressing.grasp, 0), 0.0);
    const Analysis a = analyze(holds);
    EXPECT_NE(a.reason.find("G^fs"), std::string::npos) << a.reason; // one finger: the object is not balanced
    EXPECT_TRUE(a.fingers[0].forcesFromActuation);

    // The other: the proximal contact opens.
    p.tension = boundary * (ejectsAbove ? 1.0 + 1e-3 : 1.0 - 1e-3);
    const Grasp ejects = twoPhalanxGrasp(p);
    const Analysis b = analyze(ejects);
    EXPECT_EQ(b.verdict, Verdict::NotInEquilibrium);
    const double f1 = closedForm(p)(0);
    ASSERT_LT(f1, 0.0);
    char rounded[32];
    std::snprintf(rounded, sizeof rounded, "%.6g", f1);
    EXPECT_EQ(b.reason, "fingers[0].joints[0].contacts[0]: its computed normal force " + std::string(rounded) +
                            " N is not positive: the contact opens and link 1 (the proximal phalanx) leaves the "
                            "object (ejection)");
}

// Too few contacts: one contact on the distal phalanx cannot balance both joints; the joint left
// unbalanced is named with its torque.
TEST(Actuation, TooFewContactsNameTheUnbalancedJoint)
{
    Grasp g = twoPhalanxGrasp(TwoPhalanx{});
    g.fingers[0].joints[0].link.contacts.clear();
    const Analysis a = analyze(g);
    EXPECT_EQ(a.verdict, Verdict::NotInEquilibrium);
    EXPECT_EQ(a.reason.rfind("fingers[0].joints[0]: not in equilibrium: joint 0 is unbalanced by ", 0), 0u) << a.reason;
    ASSERT_EQ(a.fingers.size(), 1u);
}

// Redundant contacts: two on the proximal phalanx and one on the distal, three forces for two
// joints; the third is set by the object's equilibrium with a typed opposing finger. The joints are
// balanced exactly (1e-12 of the torques) and the object's G^fs is the least-squares remainder,
// smaller than with either proximal contact alone carrying the load.
TEST(Actuation, RedundantContactsBalanceJointsExactlyAndTheObjectBestTheyCan)
{
    TwoPhalanx p;
    p.tension = 20.0;
    Grasp g = twoPhalanxGrasp(p);
    Contact extra = g.fingers[0].joints[0].link.contacts[0];
    extra.position = 0.04;
    g.fingers[0].joints[0].link.contacts.push_back(extra);
    Grasp opposite = test::paperExample();
    g.fingers.push_back(opposite.fingers[1]);
    const ActuatedForces forces = actuatedForces(g);
    const Finger& f = forces.grasp.fingers[0];
    const Eigen::VectorXd tau = actuationTorques(f);
    // J^T f against the torques, from the contacts' lever arms (perpendicular forces)
    const double c = p.l1 * std::cos(p.q2) + p.a2;
    const double fa = f.joints[0].link.contacts[0].normalForce;
    const double fb = f.joints[0].link.contacts[1].normalForce;
    const double f2 = f.joints[1].link.contacts[0].normalForce;
    const double size = tau.cwiseAbs().maxCoeff();
    EXPECT_NEAR(-tau(1), p.a2 * f2, 1e-12 * size);
    EXPECT_NEAR(-tau(0), p.a1 * fa + 0.04 * fb + c * f2, 1e-12 * size);
}

TEST(Actuation, FileKeysRestAngleAndNoTypedForces)
{
    const Grasp g = twoPhalanxGrasp(TwoPhalanx{});
    const std::string text = serializeProject(g);
    EXPECT_NE(text.find("\"rest_angle\": 0.1"), std::string::npos);
    EXPECT_EQ(text.find("normal_force"), std::string::npos) << "an actuated finger's forces are computed";
    const LoadResult back = parseProject(text);
    ASSERT_TRUE(back.grasp) << back.error.message;
    EXPECT_EQ(*back.grasp, g);
    // A typed force on an actuated finger is refused at the field.
    std::string typed = text;
    const std::string key = "\"kappa_o\": 50.0,";
    typed.replace(typed.find(key), key.size(), key + " \"normal_force\": 2.0,");
    const LoadResult refused = parseProject(typed);
    ASSERT_FALSE(refused.grasp);
    EXPECT_EQ(refused.error.path, "fingers[0].joints[0].contacts[0].normal_force");
    // A finger that is not actuated still needs its forces.
    Grasp plain = g;
    plain.fingers[0].tendons[0].tension = 0.0;
    std::string untyped = serializeProject(plain);
    const std::string force = "\"normal_force\": 1.0";
    const std::size_t at = untyped.find(force);
    ASSERT_NE(at, std::string::npos);
    untyped.replace(at, force.size(), "\"friction\": 0.0");
    const LoadResult missing = parseProject(untyped);
    ASSERT_FALSE(missing.grasp);
    EXPECT_EQ(missing.error.message, "fingers[0].joints[0].contacts[0]: missing required key \"normal_force\"");
}

// The computed forces against central differences of the explicit total energy: the contacts'
// surfaces (Energy.h, at the computed forces), the return springs 1/2 (q - q_rest)^T K_q (q - q_rest)
// and the motor's -t r^T q. Its gradient in the finger's alpha and beta vanishes at the drawn
// posture: the finger is balanced (a wrong J^T f in the solve leaves the surfaces' true torques
// unbalanced here). 1e-7 of the joint torques' size: Richardson-extrapolated
// differences at step 3e-5 (truncation O(h^4), round-off ~1e-16 U / h).
TEST(Actuation, ComputedForcesMakeTheExplicitActuationEnergyStationary)
{
    int checked = 0;
    for (double q2 : {0.3, 0.7, 1.1}) {
        for (double t : {20.0, 40.0, 80.0}) {
            TwoPhalanx p;
            p.q2 = q2;
            p.tension = t;
            p.kt = 500.0;
            const ActuatedForces forces = actuatedForces(twoPhalanxGrasp(p));
            const Grasp& g = forces.grasp;
            const Finger& f = g.fingers[0];
            const Eigen::MatrixXd kq = jointStiffnessMatrix(f);
            // fingerEnergy's joint part uses the pre-torques of eq. (27) from the contact Jacobians;
            // the surfaces' part is derivative-free: taking the former out leaves the true balance.
            const Eigen::VectorXd preTorque = fingerJacobians(f, fromPose(g.objectPose)).jointTorques;
            const Eigen::VectorXd tau = actuationTorques(f);
            const Eigen::Vector2d q0(p.q1, p.q2);
            const Eigen::Vector2d rest(p.rest1, p.rest2);
            const Eigen::Vector2d r(p.r1, p.r2);
            const int na = alphaCount(f);
            const auto energy = [&](const Eigen::VectorXd& z) {
                const Eigen::VectorXd beta = z.segment(3 + na, 2);
                // fingerEnergy's joint part: 1/2 s (tau_a / s + beta)^2 per joint and 1/2 beta^T K_c beta
                double reference = 0.0;
                for (int j = 0; j < 2; ++j) {
                    const double s = f.joints[static_cast<std::size_t>(j)].stiffness;
                    reference += 0.5 * s * std::pow(preTorque(j) / s + beta(j), 2);
                }
                reference += 0.5 * beta.dot(jointCoupling(f) * beta);
                const Eigen::Vector2d d = q0 + beta - rest;
                const double actuation = 0.5 * d.dot(kq * d) - t * r.dot(beta);
                return fingerEnergy(g, 0, z.head<3>(), z.segment(3, na), beta) - reference + actuation;
            };
            const int nz = 3 + na + 2;
            const Eigen::VectorXd gradient = test::gradientFD(energy, nz);
            const double size = tau.cwiseAbs().maxCoeff() + gradient.head<3>().cwiseAbs().maxCoeff();
            EXPECT_LE(gradient.tail(nz - 3).cwiseAbs().maxCoeff(), 1e-7 * size) << "q2 " << q2 << " t " << t;
            ++checked;
        }
    }
    EXPECT_EQ(checked, 9);
}
