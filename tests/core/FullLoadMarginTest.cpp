// The full model's load margin (core/quality/FullLoadMargin): at 0.99 of it a stable loaded
// equilibrium with every contact pressing exists, checked on the explicit energy by finite
// differences (core/mechanics/Energy.h), and at 1.01 it does not: a descent of that energy leaves
// the branch, or a contact's force has crossed zero. On the paper example, under gravity, on the
// parallel gripper (where the energy is linear in the load, so the two models agree) and on random
// grasps.
#include "quality/FullLoadMargin.h"
#include "EnergyOracle.h"
#include "ExampleProjects.h"
#include "RandomGrasps.h"
#include "TestGrasps.h"
#include "equilibrium/ForceBalance.h"
#include "geometry/Transform2.h"
#include "mechanics/Analysis.h"
#include "mechanics/Energy.h"
#include "mechanics/LoadedEquilibrium.h"
#include "mechanics/LoadedEquilibriumSolver.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cstdio>
#include <gtest/gtest.h>
#include <numbers>
#include <random>

using namespace prehensile;

namespace {

Grasp example(const std::string& name)
{
    for (auto& [file, grasp] : test::exampleGrasps()) {
        if (file == name) {
            return grasp;
        }
    }
    ADD_FAILURE() << "no example " << name;
    return {};
}

/// The loaded energy E(z) = U(eps, w) - applied . eps of Energy.h over z = (eps, every finger's
/// alpha and beta): derivative-free, independent of the analytic derivatives the solver uses.
struct LoadedEnergy {
    const Grasp& grasp;
    Eigen::Vector3d applied;

    int size() const
    {
        int n = 3;
        for (const Finger& f : grasp.fingers) {
            n += alphaCount(f) + static_cast<int>(f.joints.size());
        }
        return n;
    }
    Eigen::VectorXd pack(const Eigen::Vector3d& eps, const std::vector<FingerDisplacement>& d) const
    {
        Eigen::VectorXd z(size());
        z.head<3>() = eps;
        int k = 3;
        for (const FingerDisplacement& f : d) {
            z.segment(k, f.alpha.size()) = f.alpha;
            k += static_cast<int>(f.alpha.size());
            z.segment(k, f.beta.size()) = f.beta;
            k += static_cast<int>(f.beta.size());
        }
        return z;
    }
    double operator()(const Eigen::VectorXd& z) const
    {
        std::vector<FingerDisplacement> d;
        int k = 3;
        for (const Finger& f : grasp.fingers) {
            FingerDisplacement fd;
            fd.alpha = z.segment(k, alphaCount(f));
            k += alphaCount(f);
            fd.beta = z.segment(k, static_cast<Eigen::Index>(f.joints.size()));
            k += static_cast<int>(f.joints.size());
            d.push_back(fd);
        }
        return graspEnergy(grasp, z.head<3>(), d) - applied.dot(z.head<3>());
    }
    Eigen::VectorXd gradient(const Eigen::VectorXd& z, double h) const
    {
        const auto u = [&](const Eigen::VectorXd& dz) { return (*this)(z + dz); };
        return test::gradientFD(u, size(), h);
    }
    Eigen::MatrixXd hessian(const Eigen::VectorXd& z, double h) const
    {
        const auto u = [&](const Eigen::VectorXd& dz) { return (*this)(z + dz); };
        return test::hessianFD(u, size(), h);
    }
};

/// The branch followed from no load in small steps with the public loadedEquilibrium (each from
/// the last): the equilibrium at `load` along `wrench`, or not ok where the branch ends first.
LoadedEquilibrium followBranch(const Grasp& g, const Analysis& a, const Eigen::Vector3d& wrench, double load,
                               int steps = 20)
{
    LoadedEquilibrium e;
    Eigen::Vector3d eps = Eigen::Vector3d::Zero();
    for (int k = 1; k <= steps; ++k) {
        e = loadedEquilibrium(g, a, (load * k / steps) * wrench, {}, &eps);
        if (!e.ok) {
            return e;
        }
        eps = e.eps;
    }
    return e;
}

/// The total force of the contacts, N: the unit of the gradients.
double forceScale(const Grasp& g)
{
    double f = 0.0;
    test::forEachContact(const_cast<Grasp&>(g), [&f](Contact& c) { f += c.normalForce; });
    return f;
}

/// At 0.99 of the margin: the equilibrium (reached by small steps) is a stationary point of the
/// explicit energy, its full Hessian over (eps, alpha, beta) is positive definite (a strict
/// minimum: stable), and every contact presses. Returns it.
LoadedEquilibrium expectStableBelow(const Grasp& g, const Analysis& a, const FullMarginDirection& d,
                                    const std::string& what)
{
    const double load = 0.99 * d.margin;
    const LoadedEquilibrium e = followBranch(g, a, d.wrench, load);
    EXPECT_TRUE(e.ok) << what << ": " << e.message;
    if (!e.ok) {
        return e;
    }
    EXPECT_GT(e.normalForces.minCoeff(), 0.0) << what;
    const LoadedEnergy energy{g, load * d.wrench};
    const Eigen::VectorXd z = energy.pack(e.eps, e.displacement);
    // Central differences, Richardson-extrapolated, of an energy of order 1e-3 J: truncation O(h^4)
    // and rounding about 1e-16 J / 1e-6 m, both far below 1e-6 of the forces (about 1 N).
    const Eigen::VectorXd gradient = energy.gradient(z, 1e-6);
    EXPECT_LE(gradient.cwiseAbs().maxCoeff(), 1e-6 * forceScale(g)) << what << ": gradient " << gradient.transpose();
    // Positive definite, judged on the Jacobi-scaled Hessian (its entries mix N/m, N and Nm/rad).
    const Eigen::MatrixXd h = energy.hessian(z, 1e-5);
    const Eigen::VectorXd s = h.diagonal().cwiseAbs().cwiseSqrt().cwiseInverse();
    const Eigen::MatrixXd scaled = s.asDiagonal() * h * s.asDiagonal();
    const double smallest =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (scaled + scaled.transpose()), Eigen::EigenvaluesOnly)
            .eigenvalues()(0);
    EXPECT_GT(smallest, 0.0) << what;
    return e;
}

/// At 1.01 of a margin that ends by losing stability: from the 0.99 equilibrium, a damped Newton
/// descent of the explicit energy under the larger load (finite-difference derivatives; a shift
/// where the Hessian is not positive definite) does not settle near the branch: it carries the
/// object further than `reach` (ten times the distance of the last 1 % of the branch).
void expectNoStableEquilibriumAbove(const Grasp& g, const FullMarginDirection& d, const LoadedEquilibrium& below,
                                    double reach, const std::string& what)
{
    const LoadedEnergy energy{g, 1.01 * d.margin * d.wrench};
    Eigen::VectorXd z = energy.pack(below.eps, below.displacement);
    const Eigen::VectorXd z0 = z;
    const int n = energy.size();
    double value = energy(z);
    bool left = false;
    for (int it = 0; it < 200 && !left; ++it) {
        const Eigen::VectorXd gr = energy.gradient(z, 1e-6);
        Eigen::MatrixXd h = energy.hessian(z, 1e-5);
        h = 0.5 * (h + h.transpose());
        const Eigen::VectorXd s = h.diagonal().cwiseAbs().cwiseSqrt().cwiseInverse();
        const Eigen::MatrixXd scaled = s.asDiagonal() * h * s.asDiagonal();
        const double smallest =
            Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(scaled, Eigen::EigenvaluesOnly).eigenvalues()(0);
        // Newton's step where the Hessian is positive definite (along a soft direction it is long,
        // and the halving keeps it downhill), shifted just enough where it is not.
        const double shift = smallest > 1e-12 ? 0.0 : 1e-9 - smallest;
        const Eigen::VectorXd scaledStep =
            (scaled + shift * Eigen::MatrixXd::Identity(n, n)).ldlt().solve(Eigen::VectorXd(s.asDiagonal() * gr));
        const Eigen::VectorXd step = -(s.asDiagonal() * scaledStep);
        double t = 1.0;
        while (t > 1e-8 && !(energy(z + t * step) < value)) {
            t *= 0.5;
        }
        if (t <= 1e-8) {
            break; // no descent left: a stationary point
        }
        z += t * step;
        value = energy(z);
        left = (z - z0).head<3>().cwiseAbs().maxCoeff() > reach;
    }
    EXPECT_TRUE(left) << what << ": the descent settled " << (z - z0).head<3>().transpose()
                      << " from the 0.99 equilibrium (reach " << reach << ")";
}

/// Both sides of one direction's margin.
void checkDirection(const Grasp& g, const Analysis& a, const FullMarginDirection& d, const std::string& what)
{
    ASSERT_NE(d.end, FullMarginEnd::NotReached) << what;
    EXPECT_LE(d.endsAt - d.margin, 1e-3 * d.endsAt) << what;
    const LoadedEquilibrium below = expectStableBelow(g, a, d, what);
    if (!below.ok) {
        return;
    }
    if (d.end == FullMarginEnd::LosesStability) {
        const LoadedEquilibrium before = followBranch(g, a, d.wrench, 0.98 * d.margin);
        ASSERT_TRUE(before.ok) << what << ": " << before.message;
        const double reach = 10.0 * (below.eps - before.eps).cwiseAbs().maxCoeff();
        expectNoStableEquilibriumAbove(g, d, below, reach, what);
    } else {
        // A contact lets go (or slips): where the search found it end, within the tolerance above
        // the margin, the branch still has its stable equilibrium and that contact's force has
        // crossed zero (or its friction slack has).
        ASSERT_GE(d.contact, 0) << what;
        const LoadedEquilibrium end = loadedEquilibrium(g, a, d.endsAt * d.wrench, {}, &below.eps);
        ASSERT_TRUE(end.ok) << what << ": " << end.message;
        if (d.end == FullMarginEnd::ContactLetsGo) {
            EXPECT_LE(end.normalForces(d.contact), 0.0) << what;
        } else {
            const double mu = loadMargin(g, a, 4).friction(d.contact);
            EXPECT_GE(std::abs(end.tangentialForces(d.contact)), mu * end.normalForces(d.contact)) << what;
        }
    }
}

} // namespace

/// The full margin along the base-frame angle `degrees`, to `tolerance`.
FullMarginDirection fullAlong(const Grasp& g, const Analysis& a, const LoadMargin& linear, double degrees,
                              double tolerance)
{
    const double angle = degrees * std::numbers::pi / 180.0;
    Eigen::Vector3d w = Eigen::Vector3d::Zero();
    w.head<2>() =
        fromPose(g.objectPose).topLeftCorner<2, 2>().transpose() * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    const LoadedEquilibriumSolver solver(g, a);
    FullMarginDirection d = fullMarginAlong(solver, linear, w, 10.0, tolerance);
    d.angle = angle;
    return d;
}

TEST(FullLoadMargin, PaperExampleLosesItsStableEquilibriumFarBelowTheLinearMargin)
{
    // The linear model's weakest force is 2.37 N at 221 deg (360 directions; 2.38 N at 220 deg of 36).
    // In the full energy the object turns away, its stable equilibrium lost before any contact lets go:
    // at 0.609 N along 220 deg (what checkMargin and an outside run found, "0.61 N"), 0.600 N along
    // 221 deg, and at 0.524 N along 300 deg (and its mirror image 240 deg), the weakest of the ring:
    // the full model's weakest direction is not the linear model's.
    const Grasp g = test::paperExample();
    const Analysis a = analyze(g);
    const LoadMargin linear = loadMargin(g, a, 360);
    ASSERT_TRUE(linear.ok) << linear.error;
    const FullLoadMargin m = fullLoadMargin(g, a, linear);
    ASSERT_TRUE(m.ok) << m.error;
    std::printf("paper example: full margin %.6g N at %.1f deg (%s, %d solves), linear %.6g N at %.1f deg; "
                "moments %.6g / %.6g Nm (linear %.6g)\n",
                m.weakest.margin, m.weakest.angle * 180.0 / std::numbers::pi, fullMarginEndName(m.weakest.end),
                m.weakest.solves, linear.weakest.margin, linear.weakest.angle * 180.0 / std::numbers::pi,
                m.counterClockwise.margin, m.clockwise.margin, linear.counterClockwise.margin);
    // The ring of 36, the linear weakest and the two beside the ring's weakest.
    EXPECT_EQ(m.forces.size(), 39u);
    EXPECT_NEAR(linear.weakest.margin, 2.375, 0.001);
    // Each margin is within its tolerance (1e-3) of its end; these numbers to 2e-3 N.
    EXPECT_NEAR(m.weakest.margin, 0.524, 0.002);
    EXPECT_EQ(m.weakest.end, FullMarginEnd::LosesStability);
    const double weakestDegrees = m.weakest.angle * 180.0 / std::numbers::pi;
    EXPECT_TRUE(std::abs(weakestDegrees - 300.0) < 1e-9 || std::abs(weakestDegrees - 240.0) < 1e-9) << weakestDegrees;
    EXPECT_NEAR(fullAlong(g, a, linear, 220.0, 1e-4).margin, 0.609, 0.002);
    const auto linearWeakest = std::find_if(m.forces.begin(), m.forces.end(), [&](const auto& d) {
        return std::abs(d.angle - linear.weakest.angle) < 1e-12;
    });
    ASSERT_NE(linearWeakest, m.forces.end());
    EXPECT_NEAR(linearWeakest->margin, 0.600, 0.002);
    EXPECT_EQ(linearWeakest->end, FullMarginEnd::LosesStability);
    // The grasp is its own mirror image in x = 0: the full margin at t equals that at pi - t (to
    // the tolerance), and the moments either way are equal.
    for (const FullMarginDirection& d : m.forces) {
        EXPECT_LE(d.margin, d.linearMargin * (1.0 + 1e-3)) << d.angle; // the full model never exceeds it here
        const double mirror = std::fmod(3.0 * std::numbers::pi - d.angle, 2.0 * std::numbers::pi);
        const auto other = std::find_if(m.forces.begin(), m.forces.end(),
                                        [&](const auto& e) { return std::abs(e.angle - mirror) < 1e-9; });
        if (other != m.forces.end()) {
            EXPECT_NEAR(other->margin, d.margin, 2e-3 * d.margin) << d.angle;
        }
    }
    EXPECT_NEAR(m.counterClockwise.margin, m.clockwise.margin, 2e-3 * m.clockwise.margin);
    EXPECT_LT(m.counterClockwise.margin, linear.counterClockwise.margin);
    checkDirection(g, a, m.weakest, "paper example, weakest");
    checkDirection(g, a, *linearWeakest, "paper example, linear weakest");
    checkDirection(g, a, m.counterClockwise, "paper example, counter-clockwise moment");
}

TEST(FullLoadMargin, PaperExampleUnderGravityLosesItsStableEquilibriumToo)
{
    // Holding 50 g: the linear weakest force is 1.49 N at 207 deg; the full model loses its stable
    // equilibrium at 0.350 N along it (checkMargin's figure), and at 0.302 N along 310 deg, the
    // weakest of the ring.
    const Grasp g = example("paper-example-under-gravity.grasp.json");
    const Analysis a = analyze(g);
    const LoadMargin linear = loadMargin(g, a, 360);
    ASSERT_TRUE(linear.ok) << linear.error;
    const FullLoadMargin m = fullLoadMargin(g, a, linear);
    ASSERT_TRUE(m.ok) << m.error;
    std::printf("under gravity: full margin %.6g N at %.1f deg (%s), linear %.6g N at %.1f deg\n", m.weakest.margin,
                m.weakest.angle * 180.0 / std::numbers::pi, fullMarginEndName(m.weakest.end), linear.weakest.margin,
                linear.weakest.angle * 180.0 / std::numbers::pi);
    EXPECT_NEAR(linear.weakest.margin, 1.494, 0.001);
    EXPECT_NEAR(m.weakest.margin, 0.302, 0.002);
    EXPECT_EQ(m.weakest.end, FullMarginEnd::LosesStability);
    EXPECT_NEAR(fullAlong(g, a, linear, 207.0, 1e-4).margin, 0.350, 0.002);
    // Over 36 directions the linear weakest is 1.50 N at 210 deg, and the full model's margin there
    // 0.338 N: the outside run's "1.50 N linear against 0.34 N".
    const LoadMargin linear36 = loadMargin(g, a, 36);
    EXPECT_NEAR(linear36.weakest.margin, 1.50, 0.005);
    EXPECT_NEAR(linear36.weakest.angle * 180.0 / std::numbers::pi, 210.0, 1e-9);
    EXPECT_NEAR(fullAlong(g, a, linear, 210.0, 1e-4).margin, 0.338, 0.002);
    checkDirection(g, a, m.weakest, "under gravity, weakest");
}

TEST(FullLoadMargin, ParallelGripperLetsAContactGoWhereTheLinearModelSays)
{
    // The flat faces and prismatic jaws make the forces exactly linear in the load, so the full
    // margin is the closed form 2 sqrt(2) f0 / (|cos t| + |sin t|) (LoadMarginTest), ended by the
    // same contact letting go.
    const Grasp g = example("parallel-gripper.grasp.json");
    const Analysis a = analyze(g);
    const LoadMargin linear = loadMargin(g, a, 360);
    ASSERT_TRUE(linear.ok) << linear.error;
    FullMarginOptions o;
    o.directions = 12;
    const FullLoadMargin m = fullLoadMargin(g, a, linear, o);
    ASSERT_TRUE(m.ok) << m.error;
    for (const FullMarginDirection& d : m.forces) {
        const double expected =
            2.0 * std::sqrt(2.0) * 1.5 / (std::abs(std::cos(d.angle)) + std::abs(std::sin(d.angle)));
        EXPECT_EQ(d.end, FullMarginEnd::ContactLetsGo) << d.angle;
        EXPECT_LE(d.margin, expected * (1.0 + 1e-9)) << d.angle;
        EXPECT_GE(d.margin, expected * (1.0 - 1e-3)) << d.angle;
        EXPECT_GE(d.endsAt, expected * (1.0 - 1e-9)) << d.angle;
        // Secant steps on a linear force: a few solves, not a bisection's dozens.
        EXPECT_LE(d.solves, 6) << d.angle;
    }
    checkDirection(g, a, m.forces[1], "parallel gripper, 30 deg");
}

TEST(FullLoadMargin, HoldsBelowAndEndsAboveOnRandomGrasps)
{
    // The paper's hand with random stiffnesses, curvatures and squeeze, its forces balanced; each
    // direction of a coarse ring checked on both sides of its margin.
    std::mt19937 rng(7);
    const auto uni = [&rng](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    int checked = 0;
    int lost = 0;
    int letGo = 0;
    for (int trial = 0; trial < 40 && checked < 4; ++trial) {
        Grasp g = test::paperExample();
        for (Finger& f : g.fingers) {
            for (Joint& j : f.joints) {
                j.stiffness *= uni(0.3, 3.0);
            }
        }
        test::forEachContact(g, [&](Contact& c) {
            c.kappaObject *= uni(0.6, 1.4);
            c.kappaFinger *= uni(0.6, 1.4);
            c.surfaceStiffness *= uni(0.5, 2.0);
            c.normalForce *= uni(0.5, 2.0);
        });
        const ForceBalance b = balanceForces(g);
        if (!b.balanced) {
            continue;
        }
        g = *b.grasp;
        const Analysis a = analyze(g);
        const LoadMargin linear = loadMargin(g, a, 360);
        if (!linear.ok) {
            continue;
        }
        FullMarginOptions o;
        o.directions = 6;
        o.moments = false;
        const FullLoadMargin m = fullLoadMargin(g, a, linear, o);
        ASSERT_TRUE(m.ok) << m.error;
        for (const FullMarginDirection& d : m.forces) {
            if (d.end == FullMarginEnd::NotReached) {
                continue;
            }
            checkDirection(g, a, d, "trial " + std::to_string(trial) + " at " + std::to_string(d.angle));
            (d.end == FullMarginEnd::LosesStability ? lost : letGo) += 1;
        }
        ++checked;
    }
    std::printf("random grasps: %d checked, %d directions lose stability, %d let a contact go\n", checked, lost, letGo);
    EXPECT_EQ(checked, 4);
    EXPECT_GT(lost + letGo, 12);
}

TEST(FullLoadMargin, ReachesItsToleranceAndStopsWhenCancelled)
{
    const Grasp g = test::paperExample();
    const Analysis a = analyze(g);
    const LoadMargin linear = loadMargin(g, a, 360);
    FullMarginOptions o;
    o.relativeTolerance = 1e-6;
    o.directions = 8;
    const FullLoadMargin fine = fullLoadMargin(g, a, linear, o);
    ASSERT_TRUE(fine.ok) << fine.error;
    FullMarginOptions coarseOptions;
    coarseOptions.directions = 8;
    const FullLoadMargin coarse = fullLoadMargin(g, a, linear, coarseOptions);
    ASSERT_EQ(fine.forces.size(), coarse.forces.size());
    for (std::size_t k = 0; k < fine.forces.size(); ++k) {
        const FullMarginDirection& f = fine.forces[k];
        const FullMarginDirection& c = coarse.forces[k];
        EXPECT_LE(f.endsAt - f.margin, 1e-6 * f.endsAt) << f.angle;
        // The coarse bracket holds the fine one's end: margin <= end <= endsAt.
        EXPECT_LE(c.margin, f.endsAt * (1.0 + 1e-9)) << f.angle;
        EXPECT_GE(c.endsAt, f.margin * (1.0 - 1e-9)) << f.angle;
        EXPECT_EQ(c.end, f.end) << f.angle;
    }
    std::atomic<bool> cancel{true};
    o.cancel = &cancel;
    const FullLoadMargin stopped = fullLoadMargin(g, a, linear, o);
    EXPECT_FALSE(stopped.ok);
    EXPECT_EQ(stopped.error, "cancelled");
}

TEST(FullLoadMargin, NoneWithoutAStableGrasp)
{
    Grasp g = test::paperExample();
    g.fingers[0].joints[0].link.contacts[0].normalForce = 3.0; // out of balance
    const Analysis a = analyze(g);
    const FullLoadMargin m = fullLoadMargin(g, a, loadMargin(g, a));
    EXPECT_FALSE(m.ok);
    EXPECT_NE(m.error.find("not in equilibrium"), std::string::npos) << m.error;
}
