// The analytic H^fs, G^fs, Q_i and joint torques against the explicit energy (eq. (20))
// differentiated by finite differences, on seeded random grasps well beyond the paper's example.

#include "EnergyOracle.h"
#include "RandomGrasps.h"
#include "TestGrasps.h"
#include "mechanics/Analysis.h"

#include <gtest/gtest.h>

using namespace prehensile;

namespace {

struct Coverage {
    int prismatic = 0, revolute = 0, flatFinger = 0, flatObject = 0, concave = 0, tilted = 0, fullStiffness = 0,
        bareLinks = 0, doubleContactLinks = 0, palmContacts = 0;
    bool fingerCounts[5] = {};
    bool jointCounts[6] = {};

    void add(const Grasp& g)
    {
        fingerCounts[std::min<std::size_t>(g.fingers.size(), 4)] = true;
        for (const Finger& f : g.fingers) {
            jointCounts[std::min<std::size_t>(f.joints.size(), 5)] = true;
            palmContacts += static_cast<int>(f.baseContacts.size());
            auto contact = [this](const Contact& c) {
                flatFinger += c.kappaFinger == 0.0;
                flatObject += c.kappaObject == 0.0;
                concave += c.kappaFinger < 0.0 || c.kappaObject < 0.0;
                tilted += c.normalTilt != 0.0;
                fullStiffness += c.surfaceStiffness(0, 1) != 0.0;
            };
            for (const Contact& c : f.baseContacts) {
                contact(c);
            }
            for (const Joint& j : f.joints) {
                (j.type == JointType::Prismatic ? prismatic : revolute) += 1;
                bareLinks += j.link.contacts.empty();
                doubleContactLinks += j.link.contacts.size() == 2;
                for (const Contact& c : j.link.contacts) {
                    contact(c);
                }
            }
        }
    }
};

double relativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double scale)
{
    return (a - b).cwiseAbs().maxCoeff() / scale;
}

} // namespace

TEST(StiffnessMatrix, MatchesEnergyOracleOnPaperExample)
{
    const Grasp g = test::paperExample();
    const Analysis a = analyze(g);
    ASSERT_TRUE(a.valid()) << a.reason;
    const Eigen::Matrix3d h = test::oracleStiffness(g);
    EXPECT_LE(relativeError(a.stiffness, h, a.stiffness.cwiseAbs().maxCoeff()), 1e-7);
    EXPECT_NEAR(h(2, 2), 0.0064461, 1e-7);
}

TEST(StiffnessMatrix, MatchesEnergyOracleOnRandomGrasps)
{
    constexpr int grasps = 120;
    Coverage coverage;
    double worstH = 0.0;
    double worstQ = 0.0;
    double worstGradient = 0.0;
    for (int seed = 1; seed <= grasps; ++seed) {
        const Grasp g = test::randomGrasp(static_cast<std::uint32_t>(seed));
        coverage.add(g);
        const Analysis a = analyze(g);
        ASSERT_TRUE(a.valid()) << "seed " << seed << ": " << a.reason;
        Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
        Eigen::Vector3d wrench = Eigen::Vector3d::Zero();
        for (std::size_t i = 0; i < g.fingers.size(); ++i) {
            const test::OracleFinger o = test::oracleFinger(g, static_cast<int>(i));
            const FingerAnalysis& fa = a.fingers[i];
            h += o.h;
            wrench += o.gradient.head<3>();
            // dU/dalpha = 0 (frictionless, eq. (26)) and dU/dbeta = 0 (pre-torques, eq. (27))
            const double forceScale = o.gradient.head<3>().cwiseAbs().maxCoeff() + 1.0;
            const double internal = o.gradient.tail(o.gradient.size() - 3).cwiseAbs().maxCoeff();
            worstGradient = std::max(worstGradient, internal / forceScale);
            EXPECT_LE(internal, 1e-7 * forceScale) << "seed " << seed << " finger " << i;
            // Q_i (eq. (30))
            if (fa.q.size() > 0) {
                const double qScale = std::max(1.0, o.q.cwiseAbs().maxCoeff());
                const double eq = relativeError(fa.q, o.q, qScale);
                worstQ = std::max(worstQ, eq);
                // Q_i multiplies by U_ww^-1, which amplifies the oracle's own error by its condition.
                EXPECT_LE(eq, 1e-5) << "seed " << seed << " finger " << i;
            }
            EXPECT_LE(relativeError(fa.wrench, o.gradient.head<3>(), forceScale), 1e-8) << "seed " << seed;
        }
        const double scale = a.stiffness.cwiseAbs().maxCoeff();
        const double eh = relativeError(a.stiffness, h, scale);
        worstH = std::max(worstH, eh);
        EXPECT_LE(eh, 1e-6) << "seed " << seed << "\nanalytic\n" << a.stiffness << "\noracle\n" << h;
        EXPECT_LE(relativeError(a.wrench, wrench, wrench.cwiseAbs().maxCoeff() + 1.0), 1e-8) << "seed " << seed;
    }
    RecordProperty("worst_relative_error_H", std::to_string(worstH));
    std::printf("random grasps: %d, worst relative error H %.3g, Q %.3g, internal gradient %.3g\n", grasps, worstH,
                worstQ, worstGradient);
    // The seeded set covers every feature the analysis must handle.
    EXPECT_GT(coverage.prismatic, 20);
    EXPECT_GT(coverage.revolute, 20);
    EXPECT_GT(coverage.flatFinger, 5);
    EXPECT_GT(coverage.flatObject, 5);
    EXPECT_GT(coverage.concave, 5);
    EXPECT_GT(coverage.tilted, 5);
    EXPECT_GT(coverage.fullStiffness, 5);
    EXPECT_GT(coverage.bareLinks, 5);
    EXPECT_GT(coverage.doubleContactLinks, 5);
    EXPECT_GT(coverage.palmContacts, 5);
    for (int f = 1; f <= 4; ++f) {
        EXPECT_TRUE(coverage.fingerCounts[f]) << f << " fingers";
    }
    for (int j = 0; j <= 5; ++j) {
        EXPECT_TRUE(coverage.jointCounts[j]) << j << " joints";
    }
}

TEST(StiffnessMatrix, DependsOnObjectFrameOrigin)
{
    // eps_o acts in the object frame (eq. (13)): moving the frame origin changes H but keeps the
    // translational block.
    Grasp g = test::paperExample();
    const Analysis a = analyze(g);
    g.objectPose.x += 0.004;
    const Analysis b = analyze(g);
    EXPECT_NEAR(a.stiffness(0, 0), b.stiffness(0, 0), 1e-9);
    EXPECT_NEAR(a.stiffness(1, 1), b.stiffness(1, 1), 1e-9);
    EXPECT_GT(std::abs(a.stiffness(1, 2) - b.stiffness(1, 2)), 1.0);
    const Eigen::Matrix3d h = test::oracleStiffness(g);
    EXPECT_LE((b.stiffness - h).cwiseAbs().maxCoeff(), 1e-6 * b.stiffness.cwiseAbs().maxCoeff());
}
