#include "equilibrium/ForceBalance.h"
#include "LayoutTestGrasps.h"
#include "equilibrium/ContactWrenches.h"
#include "equilibrium/LeastDistance.h"
#include "mechanics/Analysis.h"

#include <Eigen/QR>
#include <gtest/gtest.h>
#include <numbers>
#include <random>

using namespace prehensile;

namespace {

std::vector<Contact*> paperContacts(Grasp& g)
{
    return {&g.fingers[0].joints[0].link.contacts[0], &g.fingers[0].joints[1].link.contacts[0],
            &g.fingers[1].joints[0].link.contacts[0], &g.fingers[1].joints[1].link.contacts[0]};
}

/// A finger whose single link lies along x from (x, y), rotated by theta, with one flat contact
/// at 10 mm on its left side.
Finger pusher(double x, double y, double theta)
{
    Finger f;
    f.base = {x, y, 0.0};
    Joint j = test::layoutJoint(theta, 0.020, 0.004);
    j.link.contacts.push_back(test::layoutContact(0.010, Side::Left, 0.002, 0.0, 100.0, 1.0));
    f.joints.push_back(j);
    return f;
}

} // namespace

TEST(ContactWrenches, SumToTheAnalysisWrench)
{
    Grasp g = test::paperExample();
    const auto contacts = paperContacts(g);
    const double forces[4] = {1.3, 2.2, 0.7, 3.1};
    for (int c = 0; c < 4; ++c) {
        contacts[static_cast<std::size_t>(c)]->normalForce = forces[c];
    }
    const ContactWrenches w = contactWrenches(g);
    ASSERT_EQ(w.count(), 4);
    const Eigen::Vector3d sum = w.unit * w.normalForces;
    EXPECT_LE((sum - analyze(g).wrench).norm(), 1e-15);
}

TEST(LeastDistance, NnlsMatchesAKnownSolution)
{
    Eigen::MatrixXd e(3, 2);
    e << 1, 0, 0, 1, 1, 1;
    Eigen::VectorXd f(3);
    f << 2, -1, 1;
    // Unconstrained (5/3, -4/3) has x2 < 0; with x2 = 0: x1 = argmin (x-2)^2 + 1 + (x-1)^2 = 1.5.
    const Eigen::VectorXd x = nonNegativeLeastSquares(e, f);
    EXPECT_NEAR(x(0), 1.5, 1e-15);
    EXPECT_EQ(x(1), 0.0);
    // x >= 1 and -x >= 0 cannot both hold.
    Eigen::MatrixXd g(2, 1);
    g << 1, -1;
    EXPECT_FALSE(leastDistance(g, Eigen::Vector2d(1, 0)).has_value());
    const auto y = leastDistance(g, Eigen::Vector2d(1, -3));
    ASSERT_TRUE(y.has_value());
    EXPECT_NEAR((*y)(0), 1.0, 1e-14);
}

TEST(BalanceForces, PaperExampleWithPerturbedForcesGivesEqualForces)
{
    Grasp g = test::paperExample();
    const auto contacts = paperContacts(g);
    const double perturbed[4] = {1.7, 2.4, 2.1, 1.9};
    for (int c = 0; c < 4; ++c) {
        contacts[static_cast<std::size_t>(c)]->normalForce = perturbed[c];
    }
    ASSERT_FALSE(analyze(g).inEquilibrium);
    const ForceBalance b = balanceForces(g);
    ASSERT_TRUE(b.balanced) << b.error;
    ASSERT_EQ(b.forces.size(), 4);
    // The null space of W is (1, 1, 1, 1): the relative least squares gives t = sum(1/f0) / sum(1/f0^2).
    double s1 = 0.0;
    double s2 = 0.0;
    for (double f : perturbed) {
        s1 += 1.0 / f;
        s2 += 1.0 / (f * f);
    }
    for (int c = 0; c < 4; ++c) {
        EXPECT_NEAR(b.forces(c), s1 / s2, 1e-12);
        EXPECT_NEAR(b.forces(c), b.forces(0), 1e-12);
    }
    const Analysis a = analyze(*b.grasp);
    EXPECT_LE(a.wrench.cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_TRUE(a.inEquilibrium);
    EXPECT_TRUE(a.stable()) << a.reason;
    // Pre-torques follow from the forces (eq. (27)): (-0.06, -0.03) Nm at 2 N, linear in f.
    EXPECT_NEAR(a.fingers[0].jointTorques(0), -0.06 * b.forces(0) / 2.0, 1e-12);
    EXPECT_LE(b.residual.cwiseAbs().maxCoeff(), 1e-12);
}

TEST(BalanceForces, MinimumForceIsRespected)
{
    const Grasp g = test::paperExample(); // 2 N everywhere
    BalanceOptions o;
    o.minimumForce = 3.0;
    const ForceBalance b = balanceForces(g, o);
    ASSERT_TRUE(b.balanced) << b.error;
    for (int c = 0; c < 4; ++c) {
        EXPECT_NEAR(b.forces(c), 3.0, 1e-12);
    }
    o.minimumForce = 0.0;
    const ForceBalance bad = balanceForces(g, o);
    EXPECT_FALSE(bad.balanced);
    EXPECT_NE(bad.error.find("minimum normal force must be a number > 0 N, got 0"), std::string::npos);
}

TEST(BalanceForces, UnevenGraspBalancesExactly)
{
    // The enveloping hand: 4 fingers of 3 links round a disc, forces all different.
    Grasp g = test::envelopingHand(4, 3);
    int k = 0;
    for (Finger& f : g.fingers) {
        for (Joint& j : f.joints) {
            j.link.contacts[0].normalForce = 0.5 + 0.37 * (k++ % 5);
        }
    }
    const ForceBalance b = balanceForces(g);
    ASSERT_TRUE(b.balanced) << b.error;
    EXPECT_LE(analyze(*b.grasp).wrench.cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_GE(b.forces.minCoeff(), 0.1 - 1e-12);
}

TEST(BalanceForces, AllNormalsInAHalfPlaneHaveNoSolution)
{
    Grasp g;
    g.objectPose = {0.0, 0.01, 0.0};
    g.fingers.push_back(pusher(-0.02, 0.0, 0.3)); // both push up and to the side
    g.fingers.push_back(pusher(0.0, 0.0, -0.3));
    g.fingers.push_back(pusher(0.02, -0.001, 0.0));
    const ForceBalance b = balanceForces(g);
    EXPECT_FALSE(b.balanced);
    EXPECT_NE(b.error.find("one half-plane"), std::string::npos) << b.error;
    EXPECT_NE(b.error.find("towards 90.0 deg"), std::string::npos) << b.error;
    // Every contact pushes along the reported motion.
    const ContactWrenches w = contactWrenches(g);
    EXPECT_LE((w.unit.transpose() * b.unbalancedMotion).maxCoeff(), 1e-12);
}

TEST(BalanceForces, AnUnbalancedCoupleHasNoSolution)
{
    // One contact pushes up at x = -10 mm, one down at x = +10 mm: the forces cancel, the
    // moment never does.
    Grasp g;
    g.fingers.push_back(pusher(-0.02, -0.002, 0.0));
    g.fingers.push_back(pusher(0.02, 0.002, std::numbers::pi));
    const ForceBalance b = balanceForces(g);
    EXPECT_FALSE(b.balanced);
    EXPECT_NE(b.error.find("moment cannot be balanced"), std::string::npos) << b.error;
    EXPECT_NE(b.error.find("clockwise"), std::string::npos) << b.error;
}

TEST(InternalForces, DimensionOfTheSqueezingSpace)
{
    const InternalForces paper = internalForces(test::paperExample());
    EXPECT_EQ(paper.contactCount, 4);
    EXPECT_EQ(paper.rank, 3);
    EXPECT_EQ(paper.nullSpaceDimension, 1);
    EXPECT_EQ(paper.dimension, 1);
    // 12 normals through the disc centre (the object origin): no moments, rank 2.
    const InternalForces hand = internalForces(test::envelopingHand(4, 3));
    EXPECT_EQ(hand.rank, 2);
    EXPECT_EQ(hand.nullSpaceDimension, 10);
    EXPECT_EQ(hand.dimension, 10);
    // A couple: the forces cancel only with zero forces in the half-plane case.
    Grasp g;
    g.fingers.push_back(pusher(-0.02, 0.0, 0.3));
    g.fingers.push_back(pusher(0.0, 0.0, -0.3));
    const InternalForces none = internalForces(g);
    EXPECT_EQ(none.dimension, 0);
}

TEST(InternalForces, ScalingKeepsTheWrench)
{
    const ScaledForces s = scaleInternalForce(test::paperExample(), 1.5);
    ASSERT_TRUE(s.grasp) << s.message;
    for (const Finger& f : s.grasp->fingers) {
        for (const Joint& j : f.joints) {
            EXPECT_NEAR(j.link.contacts[0].normalForce, 3.0, 1e-12);
        }
    }
    EXPECT_LE(analyze(*s.grasp).wrench.cwiseAbs().maxCoeff(), 1e-12);
    // Unbalanced: G^fs is kept.
    Grasp g = test::paperExample();
    g.fingers[0].joints[0].link.contacts[0].normalForce = 2.5;
    const ScaledForces u = scaleInternalForce(g, 2.0);
    ASSERT_TRUE(u.grasp) << u.message;
    EXPECT_LE((analyze(*u.grasp).wrench - analyze(g).wrench).norm(), 1e-14);
    EXPECT_FALSE(scaleInternalForce(g, -1.0).grasp);
}

namespace {

/// The definition, one problem per contact: c presses when some z has N z >= 0 and (N z)_c >= 1
/// over an orthonormal basis N of null(W) (a least-distance problem in n - rank unknowns).
std::vector<Eigen::Index> pressingByDefinition(const Eigen::MatrixXd& w)
{
    const Eigen::Index n = w.cols();
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(w.transpose());
    qr.setThreshold(1e-10);
    const Eigen::MatrixXd q = qr.householderQ();
    const Eigen::MatrixXd basis = q.rightCols(n - qr.rank());
    std::vector<Eigen::Index> out;
    if (basis.cols() == 0) {
        return out;
    }
    for (Eigen::Index c = 0; c < n; ++c) {
        Eigen::VectorXd h = Eigen::VectorXd::Zero(n);
        h(c) = 1.0;
        if (leastDistance(basis, h)) {
            out.push_back(c);
        }
    }
    return out;
}

/// Unit contact wrenches (normal, moment of the normal about the origin over a length of 1):
/// normals drawn from `spread` around a direction, so that some sets press everywhere, some
/// nowhere and some in part; a few contacts are copies or opposites of others.
Eigen::MatrixXd randomWrenches(std::mt19937& rng, int n)
{
    auto uni = [&rng](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    const double spread = uni(0.5, 2.0 * std::numbers::pi);
    const double centre = uni(-std::numbers::pi, std::numbers::pi);
    const bool throughOrigin = uni(0.0, 1.0) < 0.3;
    Eigen::MatrixXd w(3, n);
    for (int c = 0; c < n; ++c) {
        if (c > 2 && uni(0.0, 1.0) < 0.15) {
            const int other = std::uniform_int_distribution<int>(0, c - 1)(rng);
            w.col(c) = (uni(0.0, 1.0) < 0.5 ? 1.0 : -1.0) * w.col(other);
            continue;
        }
        const double a = centre + uni(-0.5, 0.5) * spread;
        const Eigen::Vector2d normal(std::cos(a), std::sin(a));
        const Eigen::Vector2d point =
            throughOrigin ? Eigen::Vector2d(-0.5 * normal) : Eigen::Vector2d(uni(-1, 1), uni(-1, 1));
        w.col(c) << normal, point.x() * normal.y() - point.y() * normal.x();
    }
    return w;
}

} // namespace

TEST(InternalForces, PressingContactsMatchTheDefinitionOnRandomWrenchSets)
{
    // 400 random sets of 1 to 24 contacts: the linear peeling gives exactly the contacts that the
    // per-contact definition finds. Mixed outcomes are counted, so the test cannot pass on sets
    // that all press or all fail.
    std::mt19937 rng(20261215);
    int all = 0;
    int none = 0;
    int some = 0;
    for (int trial = 0; trial < 400; ++trial) {
        const int n = std::uniform_int_distribution<int>(1, 24)(rng);
        const Eigen::MatrixXd w = randomWrenches(rng, n);
        const std::vector<Eigen::Index> expected = pressingByDefinition(w);
        EXPECT_EQ(pressingContacts(w), expected) << "trial " << trial << ", " << n << " contacts";
        if (expected.empty()) {
            ++none;
        } else if (static_cast<int>(expected.size()) == n) {
            ++all;
        } else {
            ++some;
        }
    }
    EXPECT_GE(all, 40);
    EXPECT_GE(none, 40);
    EXPECT_GE(some, 25);
}

TEST(InternalForces, ExamplesKeepTheirPressingContacts)
{
    for (const Grasp& g : {test::paperExample(), test::envelopingHand(4, 3), test::envelopingHand(5, 4)}) {
        const InternalForces in = internalForces(g);
        std::vector<Eigen::Index> pressing;
        for (std::size_t c = 0; c < in.canPress.size(); ++c) {
            if (in.canPress[c]) {
                pressing.push_back(static_cast<Eigen::Index>(c));
            }
        }
        Eigen::MatrixXd w = contactWrenches(g).unit;
        EXPECT_EQ(pressing, pressingByDefinition(w));
    }
}
