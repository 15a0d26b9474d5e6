// The load margin: the normal-force rates against finite differences of the explicit energy's
// contact forces, the margin's rule, its symmetry, and the linear margin against the nonlinear
// energy minimiser.
#include "quality/LoadMargin.h"
#include "ExampleProjects.h"
#include "RandomGrasps.h"
#include "TestGrasps.h"
#include "design/ParameterSweep.h"
#include "equilibrium/ForceBalance.h"
#include "mechanics/Analysis.h"
#include "mechanics/LargeMotionSolver.h"
#include "mechanics/LoadedEquilibrium.h"
#include "mechanics/ParameterPath.h"
#include "quality/GraspQuality.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <gtest/gtest.h>
#include <numbers>

using namespace prehensile;

namespace {

/// The normal forces of every contact with the fingers at their energy minimum for eps.
Eigen::VectorXd normalForcesAt(const LargeMotionSolver& solver, const Eigen::Vector3d& eps)
{
    const LargeMotionResult r = solver.solve(eps);
    EXPECT_TRUE(r.ok) << r.message;
    std::vector<double> out;
    for (int i = 0; i < solver.fingerCount(); ++i) {
        const FingerDisplacement& d = r.displacement[static_cast<std::size_t>(i)];
        Eigen::VectorXd w(d.alpha.size() + d.beta.size());
        w << d.alpha, d.beta;
        Eigen::Matrix3Xd f;
        solver.energy(i).evaluate(eps, w, nullptr, nullptr, &f);
        for (Eigen::Index c = 0; c < f.cols(); ++c) {
            out.push_back(-f(0, c));
        }
    }
    return Eigen::Map<Eigen::VectorXd>(out.data(), static_cast<Eigen::Index>(out.size()));
}

} // namespace

TEST(LoadMargin, NormalForceRatesMatchFiniteDifferencesOfTheEnergyMinimum)
{
    // d f_n / d eps with (alpha, beta) following: central differences of the contact forces at the
    // fingers' energy minimum (the nonlinear model) at eps = +-h e_k, h = 2e-6 and 1e-6 (m or rad),
    // Richardson-extrapolated. Truncation is O(h^4) (1e-4 relative at h = 1e-5 on the most curved
    // grasp, so 1e-8 here); what is left is the minimum's own convergence, about 1e-9 N on the
    // stiffest finger, which over 2h is 1e-6 of rates of 1e3 N/m. 1e-5 bounds it with room.
    int checked = 0;
    double worst = 0.0;
    for (int seed = 1; seed <= 100; ++seed) {
        const Grasp g = test::randomGrasp(static_cast<std::uint32_t>(seed));
        const Analysis a = analyze(g);
        ASSERT_TRUE(a.valid()) << a.reason;
        const LargeMotionSolver solver(g);
        if (!solver.problem().empty()) {
            continue; // a finger unstable by itself has no energy minimum to differentiate
        }
        Eigen::Matrix3Xd analytic(3, 0);
        for (const FingerAnalysis& f : a.fingers) {
            analytic.conservativeResize(3, analytic.cols() + f.normalForceRates.cols());
            analytic.rightCols(f.normalForceRates.cols()) = f.normalForceRates;
        }
        // Central differences at h and h/2, Richardson-extrapolated: truncation O(h^4).
        const auto central = [&](double h) {
            Eigen::Matrix3Xd d(3, analytic.cols());
            for (int k = 0; k < 3; ++k) {
                Eigen::Vector3d e = Eigen::Vector3d::Zero();
                e(k) = h;
                d.row(k) = ((normalForcesAt(solver, e) - normalForcesAt(solver, -e)) / (2.0 * h)).transpose();
            }
            return d;
        };
        const Eigen::Matrix3Xd fd = (4.0 * central(1e-6) - central(2e-6)) / 3.0;
        const double scale = analytic.cwiseAbs().maxCoeff();
        const double error = (analytic - fd).cwiseAbs().maxCoeff() / scale;
        worst = std::max(worst, error);
        EXPECT_LE(error, 1e-5) << "seed " << seed << "\nanalytic\n" << analytic << "\nfd\n" << fd;
        ++checked;
    }
    std::printf("normal force rates: %d random grasps, worst relative error %.3g\n", checked, worst);
    EXPECT_GT(checked, 60);
}

TEST(LoadMargin, FollowsItsRuleAndTheGraspsSymmetry)
{
    const Grasp g = test::paperExample();
    const Analysis a = analyze(g);
    ASSERT_EQ(a.verdict, Verdict::Stable);
    const LoadMargin m = loadMargin(g, a, 360);
    ASSERT_TRUE(m.ok) << m.error;
    ASSERT_EQ(m.forces.size(), 360u);
    ASSERT_EQ(m.contacts.size(), 4u);
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(a.stiffness);
    for (const MarginDirection& d : m.forces) {
        // The rule, recomputed: the smallest f0 / -(r_c . H^-1 d) over the contacts whose force falls.
        const Eigen::Vector3d eps = ldlt.solve(d.wrench);
        double expected = std::numeric_limits<double>::infinity();
        int c = 0;
        for (const FingerAnalysis& f : a.fingers) {
            for (Eigen::Index k = 0; k < f.normalForceRates.cols(); ++k, ++c) {
                const double rate = f.normalForceRates.col(k).dot(eps);
                if (rate < 0.0) {
                    expected = std::min(expected, m.normalForces(c) / -rate);
                }
            }
        }
        EXPECT_NEAR(d.margin, expected, 1e-12 * expected);
        EXPECT_LE(m.weakest.margin, d.margin * (1.0 + 1e-12)); // ties go to the first direction
    }
    // The grasp is its own mirror image in x = 0: the margin at angle t equals that at pi - t,
    // and the moments either way are equal.
    for (int k = 0; k < 360; ++k) {
        const int mirror = (180 - k + 360) % 360;
        EXPECT_NEAR(m.forces[static_cast<std::size_t>(k)].margin, m.forces[static_cast<std::size_t>(mirror)].margin,
                    1e-9 * m.forces[static_cast<std::size_t>(k)].margin)
            << k;
    }
    EXPECT_NEAR(m.counterClockwise.margin, m.clockwise.margin, 1e-9 * m.clockwise.margin);
    // Pulling the object straight out of the hand (+y) is where it is weakest... or not: print it,
    // and check that it is finite and positive.
    EXPECT_GT(m.weakest.margin, 0.0);
    EXPECT_TRUE(std::isfinite(m.weakest.margin));
    std::printf("paper example margin: weakest %.6g N at %.1f deg (contact %d), moments %.6g / %.6g Nm\n",
                m.weakest.margin, m.weakest.angle * 180.0 / std::numbers::pi, m.weakest.firstContact,
                m.counterClockwise.margin, m.clockwise.margin);
}

TEST(LoadMargin, UnstableGraspsHaveNone)
{
    Grasp g = test::paperExample();
    g.fingers[0].joints[0].link.contacts[0].normalForce = 3.0; // out of balance
    const LoadMargin m = loadMargin(g, analyze(g));
    EXPECT_FALSE(m.ok);
    EXPECT_NE(m.error.find("not in equilibrium"), std::string::npos) << m.error;
}

TEST(LoadMargin, ParallelGripperHasTheClosedFormMargin)
{
    // Two mirrored jaws, each with two pads at +-45 deg (f0 = 1.5 N each), symmetric about both
    // axes through the block: a load F along x changes every pad's force by +-F / (2 sqrt 2) (the
    // mirror in x makes the jaws' changes opposite, the mirror in y the pads' of a jaw equal, and
    // the x balance of four 45 deg normals fixes the size), likewise along y, so by superposition
    // the first pad lets go at F = 2 sqrt(2) f0 / (|cos t| + |sin t|), whatever the stiffnesses.
    // The flat object faces and prismatic jaws make the energy's force exactly linear in the load,
    // so the minimiser agrees all the way to the margin.
    const auto examples = test::exampleGrasps();
    const auto it = std::find_if(examples.begin(), examples.end(),
                                 [](const auto& e) { return e.first == "parallel-gripper.grasp.json"; });
    ASSERT_NE(it, examples.end());
    const Grasp& g = it->second;
    const Analysis a = analyze(g);
    const LoadMargin m = loadMargin(g, a, 360);
    ASSERT_TRUE(m.ok) << m.error;
    for (const MarginDirection& d : m.forces) {
        const double expected =
            2.0 * std::sqrt(2.0) * 1.5 / (std::abs(std::cos(d.angle)) + std::abs(std::sin(d.angle)));
        EXPECT_NEAR(d.margin, expected, 1e-9 * expected) << d.angle;
    }
    for (int k : {0, 45, 100}) {
        const MarginDirection& d = m.forces[static_cast<std::size_t>(k)];
        const MarginCheck check = checkMargin(g, a, m, d, {0.1, 0.5, 0.9});
        EXPECT_EQ(check.agreesUpTo, 0.9) << check.note;
        EXPECT_NEAR(check.nonlinearMargin, d.margin, 1e-7 * d.margin) << check.note;
    }
}

TEST(LoadMargin, MatchesTheNonlinearMinimiserToFirstOrderOnTheExamples)
{
    // The margin is the linear model's; the energy minimum under a load lambda implies the margin
    // lambda f0 / (f0 - f(lambda)), which departs from it in proportion to lambda (the energy's
    // third derivatives). So at 1e-4 of the margin the two agree to 1e-3 on every example and in
    // every direction, and tenfold the load gives about tenfold the difference. How far 1e-3
    // holds depends on the grasp: to 10 % of the margin for forces on the flat-link grasps, less
    // for their moments and where a soft turning mode (lambda_1 of 0.006 Nm/rad on the paper
    // example) turns the object far.
    int checkedProjects = 0;
    for (auto [name, grasp] : test::exampleGrasps()) {
        Analysis a = analyze(grasp);
        if (a.verdict != Verdict::Stable) {
            continue;
        }
        const LoadMargin m = loadMargin(grasp, a, 8);
        if (a.immobilised > 0) { // forces statically indeterminate: no margin, and it says why
            EXPECT_FALSE(m.ok) << name;
            EXPECT_NE(m.error.find("statically indeterminate"), std::string::npos) << m.error;
            continue;
        }
        ASSERT_TRUE(m.ok) << name << ": " << m.error;
        std::vector<MarginDirection> directions = m.forces;
        directions.push_back(m.counterClockwise);
        directions.push_back(m.clockwise);
        const bool flat = name == "parallel-gripper.grasp.json" || name == "flat-links.grasp.json";
        int checked = 0;
        double upTo = 1.0;
        for (const MarginDirection& d : directions) {
            if (!std::isfinite(d.margin)) {
                continue;
            }
            const bool moment = std::isnan(d.angle);
            const MarginCheck check = checkMargin(grasp, a, m, d, {1e-4, 1e-3, 1e-2, 0.1});
            ASSERT_EQ(check.points.size(), 4u);
            for (const MarginCheckPoint& p : check.points) {
                ASSERT_TRUE(p.ok) << name << ": " << p.message;
            }
            EXPECT_LE(check.points[0].relativeDifference, 1e-3) << name << ": " << check.note;
            // First order: the difference grows no faster than the load (plus rounding, 1e-9).
            EXPECT_LE(check.points[2].relativeDifference, 15.0 * check.points[1].relativeDifference + 1e-9)
                << name << " " << d.angle;
            if (flat && !moment) {
                EXPECT_LE(check.points[3].relativeDifference, 1e-3) << name << " " << d.angle << ": " << check.note;
            }
            upTo = std::min(upTo, check.agreesUpTo);
            ++checked;
        }
        std::printf("%s: the linear margin holds to 1e-3 up to %.3g of it in every direction checked\n", name.c_str(),
                    upTo);
        EXPECT_GT(checked, 2) << name;
        ++checkedProjects;
    }
    EXPECT_GE(checkedProjects, 5);
}

TEST(LoadMargin, ReportsWhereTheLinearModelAndTheEnergyPart)
{
    const Grasp g = test::paperExample();
    const Analysis a = analyze(g);
    const LoadMargin m = loadMargin(g, a, 36);
    const MarginCheck check = checkMargin(g, a, m, m.weakest, {1e-5, 1e-3, 0.1, 0.2});
    ASSERT_EQ(check.points.size(), 4u);
    ASSERT_TRUE(std::isfinite(check.nonlinearMargin)) << check.note;
    // At 1e-5 of the margin the two agree far inside 1e-3; the difference grows with the load.
    for (const MarginCheckPoint& p : check.points) {
        ASSERT_TRUE(p.ok) << p.message;
    }
    EXPECT_LT(check.points[0].relativeDifference, 1e-4);
    EXPECT_LT(check.points[1].relativeDifference, check.points[2].relativeDifference);
    EXPECT_LT(check.points[2].relativeDifference, check.points[3].relativeDifference);
    // Along its weakest direction the paper example turns ever further as the load grows (its
    // turning mode is soft) and loses its stable equilibrium before any contact lets go: a load
    // 1e-6 below the reported limit still has a stable minimum with every contact pressing.
    EXPECT_FALSE(check.nonlinearLetsGo) << check.note;
    EXPECT_LT(check.nonlinearMargin, m.weakest.margin) << check.note;
    Eigen::Vector3d eps = Eigen::Vector3d::Zero();
    for (double f = 0.1; f < 0.99; f += 0.1) { // follow the equilibrium up, as checkMargin does
        const LoadedEquilibrium e = loadedEquilibrium(g, a, f * check.nonlinearMargin * m.weakest.wrench, {}, &eps);
        ASSERT_TRUE(e.ok) << f << ": " << e.message;
        eps = e.eps;
    }
    const LoadedEquilibrium below =
        loadedEquilibrium(g, a, (1.0 - 1e-6) * check.nonlinearMargin * m.weakest.wrench, {}, &eps);
    ASSERT_TRUE(below.ok) << below.message;
    EXPECT_GT(below.normalForces.minCoeff(), 0.0);
    const LoadedEquilibrium above =
        loadedEquilibrium(g, a, (1.0 + 1e-6) * check.nonlinearMargin * m.weakest.wrench, {}, &below.eps);
    EXPECT_FALSE(above.ok);
    EXPECT_NE(check.note.find("loses its stable equilibrium"), std::string::npos) << check.note;
    std::printf("paper example, weakest direction: %s\n", check.note.c_str());
}

TEST(LoadMargin, SweepsCarryTheMeasuresOfEachPoint)
{
    // Each point's force closure, epsilon and margins are those of the grasp with that value, as
    // analyze, graspQuality and loadMargin give them; where the grasp is unstable, no margin.
    const Grasp g = test::paperExample();
    const std::string path = "fingers[0].joints[1].contacts[0].kappa_o";
    SweepOptions options;
    options.measures = true;
    const SweepResult r = sweepParameter(g, path, 0.0, 300.0, 7, options);
    ASSERT_TRUE(r.ok) << r.error;
    int stable = 0;
    int unstable = 0;
    for (const SweepPoint& p : r.points) {
        Grasp copy = g;
        resolveParameter(copy, path).ref.set(p.value);
        const Analysis a = analyze(copy, options.analysis);
        const LoadMargin m = loadMargin(copy, a, 360);
        const GraspQuality q = graspQuality(copy);
        EXPECT_EQ(p.forceClosed, q.forceClosure);
        EXPECT_EQ(p.epsilonL1, q.epsilonL1);
        if (m.ok) {
            EXPECT_EQ(p.marginWeakest, m.weakest.margin) << p.value;
            EXPECT_EQ(p.marginCounterClockwise, m.counterClockwise.margin);
            EXPECT_EQ(p.marginClockwise, m.clockwise.margin);
            ++stable;
        } else {
            EXPECT_TRUE(std::isnan(p.marginWeakest)) << p.value;
            ++unstable;
        }
    }
    EXPECT_GT(stable, 0);
    EXPECT_GT(unstable, 0);
    // Without the option the measures stay unset.
    const SweepResult plain = sweepParameter(g, path, 0.0, 300.0, 7);
    EXPECT_TRUE(std::isnan(plain.points[3].marginWeakest));
    EXPECT_EQ(plain.points[3].epsilonL1, 0.0);
}
