// balanceForces under loads from 1 g to 1e6 kg, against an independent feasibility check of the
// same constraints (W f = the load less the tangential forces, every f_c >= the minimum force).
#include "RandomGrasps.h"
#include "equilibrium/ContactWrenches.h"
#include "equilibrium/ForceBalance.h"
#include "io/ProjectFile.h"
#include "mechanics/Analysis.h"
#include "mechanics/Load.h"

#include <Eigen/QR>
#include <cmath>
#include <gtest/gtest.h>
#include <random>

using namespace prehensile;

namespace {

/// The linear program's question, answered without balanceForces' null-space LSI -> LDP -> NNLS:
/// is there an f with W f = load and f >= fMin? With g = f - fMin: W g = r, r = load - fMin W 1,
/// g >= 0, i.e. r lies in the cone of W's columns. By Caratheodory's theorem it does exactly when
/// it is a non-negative combination of some linearly independent set of at most 3 columns (the
/// basic solutions a simplex method visits), so every such set is solved directly by QR. The
/// moment row is divided by `length` so that residuals in N and Nm compare.
bool feasibleByBasicSolutions(const ContactWrenches& w, const Eigen::Vector3d& load, double fMin, double length)
{
    const Eigen::Index n = w.unit.cols();
    Eigen::MatrixXd scaled = w.unit;
    scaled.row(2) /= length;
    Eigen::Vector3d r = load;
    r.z() /= length;
    r -= fMin * scaled.rowwise().sum();
    const double tolerance = 1e-9 * (r.norm() + fMin * static_cast<double>(n));
    if (r.norm() <= tolerance) {
        return true; // g = 0
    }
    std::vector<Eigen::Index> set;
    const auto trySet = [&]() {
        Eigen::MatrixXd columns(3, static_cast<Eigen::Index>(set.size()));
        for (std::size_t k = 0; k < set.size(); ++k) {
            columns.col(static_cast<Eigen::Index>(k)) = scaled.col(set[k]);
        }
        Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(columns);
        qr.setThreshold(1e-10);
        if (qr.rank() != columns.cols()) {
            return false;
        }
        const Eigen::VectorXd g = qr.solve(r);
        return (columns * g - r).norm() <= tolerance && g.minCoeff() >= -1e-12 * g.cwiseAbs().maxCoeff();
    };
    for (Eigen::Index a = 0; a < n; ++a) {
        set = {a};
        if (trySet()) {
            return true;
        }
        for (Eigen::Index b = a + 1; b < n; ++b) {
            set = {a, b};
            if (trySet()) {
                return true;
            }
            for (Eigen::Index c = b + 1; c < n; ++c) {
                set = {a, b, c};
                if (trySet()) {
                    return true;
                }
            }
        }
    }
    return false;
}

/// The load balanceForces must carry: the loads' wrench less the tangential forces'.
Eigen::Vector3d loadToCarry(const Grasp& g, const ContactWrenches& w)
{
    return (g.load.any() ? loadTerms(g).wrench : Eigen::Vector3d::Zero()) - w.tangentialWrench;
}

Grasp paperExampleUnderGravity()
{
    LoadResult r =
        loadProjectFile(std::string(PREHENSILE_SOURCE_DIR) + "/projects/paper-example-under-gravity.grasp.json");
    if (!r.ok()) {
        throw std::runtime_error(r.error.message);
    }
    return std::move(*r.grasp);
}

} // namespace

TEST(BalanceUnderLoad, PaperExampleBalancesEveryMassFromOneGramToAThousandTonnes)
{
    // 1000 kg, 3000 kg, 7000 kg and 1e5 to 3e5 kg were refused ("every way of carrying it needs
    // some contact to pull") while 700 kg, 2000 kg and 1e4 kg balanced: the least-distance
    // problem decided by rounding once the forces it needs were far from the grasp's own.
    const Grasp base = paperExampleUnderGravity();
    const double minimum = BalanceOptions{}.minimumForce;
    int checked = 0;
    for (int k = 0; k <= 900; ++k) {
        Grasp g = base;
        g.load.mass = 1e-3 * std::pow(10.0, 9.0 * k / 900.0);
        const ContactWrenches w = contactWrenches(g);
        const ForceBalance b = balanceForces(g);
        ASSERT_TRUE(feasibleByBasicSolutions(w, loadToCarry(g, w), 1.01 * minimum, 0.02))
            << g.load.mass << " kg; balance: " << b.balanced << " " << b.forces.transpose();
        ASSERT_TRUE(b.balanced) << g.load.mass << " kg: " << b.error;
        ASSERT_GE(b.forces.minCoeff(), minimum) << g.load.mass << " kg";
        const Analysis a = analyze(*b.grasp);
        EXPECT_TRUE(a.inEquilibrium) << g.load.mass << " kg: " << a.reason;
        ++checked;
    }
    EXPECT_EQ(checked, 901);
    // The masses of the report, exactly.
    for (const double mass : {700.0, 1000.0, 2000.0, 3000.0, 7000.0, 1e4, 7e4, 1e5, 2e5, 3e5}) {
        Grasp g = base;
        g.load.mass = mass;
        const ForceBalance b = balanceForces(g);
        EXPECT_TRUE(b.balanced) << mass << " kg: " << b.error;
    }
}

TEST(BalanceUnderLoad, RandomLoadsOnRandomGraspsBalanceExactlyWhenALinearProgramFindsForces)
{
    // Random grasps under random weights and external wrenches from 1e-3 N to 1e6 N. Where the
    // basic solutions find forces of at least 1.01 times the minimum, the balance must succeed;
    // where they find none of even 0.99 times it, it must fail. Both outcomes are counted, so
    // the test cannot pass on grasps that all balance or all fail.
    std::mt19937 rng(20261222);
    auto uni = [&rng](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    const double minimum = BalanceOptions{}.minimumForce;
    int feasible = 0;
    int infeasible = 0;
    for (std::uint32_t seed = 1; seed <= 400; ++seed) {
        Grasp g = test::randomGrasp(seed);
        const double size = std::pow(10.0, uni(-3.0, 6.0));
        const double angle = uni(-std::numbers::pi, std::numbers::pi);
        if (seed % 2 == 0) {
            g.load.mass = size / 9.81;
            g.load.gravity = 9.81 * Eigen::Vector2d(std::cos(angle), std::sin(angle));
            g.load.centreOfMass = Eigen::Vector2d(uni(-0.01, 0.01), uni(-0.01, 0.01));
        } else {
            g.load.externalWrench =
                Eigen::Vector3d(size * std::cos(angle), size * std::sin(angle), size * uni(-0.02, 0.02));
        }
        const ContactWrenches w = contactWrenches(g);
        const Eigen::Vector3d load = loadToCarry(g, w);
        const ForceBalance b = balanceForces(g);
        if (feasibleByBasicSolutions(w, load, 1.01 * minimum, 0.05)) {
            ++feasible;
            ASSERT_TRUE(b.balanced) << "seed " << seed << ", load " << size << " N: " << b.error;
            EXPECT_GE(b.forces.minCoeff(), minimum) << "seed " << seed;
            EXPECT_TRUE(analyze(*b.grasp).inEquilibrium) << "seed " << seed;
        } else if (!feasibleByBasicSolutions(w, load, 0.99 * minimum, 0.05)) {
            ++infeasible;
            EXPECT_FALSE(b.balanced) << "seed " << seed << ", load " << size << " N";
        }
    }
    EXPECT_GE(feasible, 50);
    EXPECT_GE(infeasible, 50);
}
