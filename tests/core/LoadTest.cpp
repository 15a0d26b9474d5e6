// The loads (weight and external wrench): their part of G^fs and H^fs against finite differences
// of the total energy and a closed form, force balancing with a load, and the file round trip.
#include "mechanics/Load.h"
#include "EnergyOracle.h"
#include "RandomGrasps.h"
#include "TestGrasps.h"
#include "equilibrium/ForceBalance.h"
#include "io/ProjectFile.h"
#include "mechanics/Analysis.h"
#include "mechanics/LargeMotionSolver.h"
#include "mechanics/LoadedEquilibrium.h"
#include "mechanics/ParameterPath.h"

#include <gtest/gtest.h>
#include <numbers>
#include <random>

using namespace prehensile;

namespace {

/// A random load: mass 0.01 to 2 kg at a centre of mass up to 60 mm from the object origin,
/// gravity of 1 to 20 m/s^2 in any direction, and (half the time) an external wrench.
ObjectLoad randomLoad(std::mt19937& rng)
{
    auto uni = [&rng](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    ObjectLoad load;
    load.mass = uni(0.01, 2.0);
    load.centreOfMass = {uni(-0.06, 0.06), uni(-0.06, 0.06)};
    const double g = uni(1.0, 20.0);
    const double angle = uni(-std::numbers::pi, std::numbers::pi);
    load.gravity = {g * std::cos(angle), g * std::sin(angle)};
    if (uni(0.0, 1.0) < 0.5) {
        load.externalWrench = {uni(-5.0, 5.0), uni(-5.0, 5.0), uni(-0.2, 0.2)};
    }
    return load;
}

double maxAbs(const Eigen::MatrixXd& m)
{
    return m.cwiseAbs().maxCoeff();
}

} // namespace

TEST(Load, GradientAndStiffnessMatchFiniteDifferencesOfTheTotalEnergyOnRandomGrasps)
{
    // U = sum_i U_iq(eps, w_i) + V(eps): the loads depend on eps only, so the Schur complement of
    // the total energy's Hessian is the fingers' oracle H_i plus V's own Hessian, each from central
    // differences (Richardson, O(h^4)) of the explicit energies (fingerEnergy, loadEnergy).
    constexpr int grasps = 120;
    std::mt19937 rng(20261215);
    double worstH = 0.0;
    double worstG = 0.0;
    int turnedObjects = 0;
    for (int seed = 1; seed <= grasps; ++seed) {
        Grasp g = test::randomGrasp(static_cast<std::uint32_t>(seed));
        g.load = randomLoad(rng);
        g.objectPose.theta = std::uniform_real_distribution<double>(-3.0, 3.0)(rng);
        turnedObjects += std::abs(g.objectPose.theta) > 0.5 ? 1 : 0;
        const Analysis a = analyze(g);
        ASSERT_TRUE(a.valid()) << "seed " << seed << ": " << a.reason;
        Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
        Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
        for (std::size_t i = 0; i < g.fingers.size(); ++i) {
            const test::OracleFinger o = test::oracleFinger(g, static_cast<int>(i));
            h += o.h;
            gradient += o.gradient.head<3>();
        }
        const auto v = [&g](const Eigen::VectorXd& eps) { return loadEnergy(g, eps.head<3>()); };
        h += test::hessianFD(v, 3);
        gradient += test::gradientFD(v, 3);
        const double eh = maxAbs(a.stiffness - h) / maxAbs(a.stiffness);
        const double eg = maxAbs(a.wrench - gradient) / (maxAbs(gradient) + 1.0);
        worstH = std::max(worstH, eh);
        worstG = std::max(worstG, eg);
        // The same bounds as the fingers' own oracle test: the differences' truncation and
        // rounding (h = 3e-5 on energies of order 1 J) stay below 1e-7 of H and 1e-8 of G.
        EXPECT_LE(eh, 1e-6) << "seed " << seed << "\nanalytic\n" << a.stiffness << "\noracle\n" << h;
        EXPECT_LE(eg, 1e-8) << "seed " << seed;
        // The load's part is there: without it G^fs and H^fs differ by exactly its terms.
        Grasp unloaded = g;
        unloaded.load = ObjectLoad{};
        const Analysis b = analyze(unloaded);
        const LoadTerms t = loadTerms(g);
        EXPECT_LE(maxAbs(a.wrench - b.wrench - t.gradient), 1e-12 * (maxAbs(b.wrench) + maxAbs(t.gradient)));
        EXPECT_LE(maxAbs(a.stiffness - b.stiffness - t.stiffness), 1e-12 * maxAbs(b.stiffness));
        EXPECT_NE(t.gradient, Eigen::Vector3d::Zero());
    }
    std::printf("loaded random grasps: %d, worst relative error H %.3g, G %.3g\n", grasps, worstH, worstG);
    EXPECT_GT(turnedObjects, 50);
}

TEST(Load, PendulumHasTheClosedFormStiffness)
{
    // A weight m g hanging a distance l below the object origin (gravity along -y, the object
    // turned by theta): V(zeta) = m g l (1 - cos(zeta + theta)) + const, so d2V/dzeta2 at 0 is
    // m g l cos(theta), dV/dzeta = m g l sin(theta), and the force is (0, -m g) in the base frame.
    for (const double theta : {0.0, 0.4, -1.1, 2.5}) {
        Grasp g = test::paperExample();
        g.objectPose.theta = theta;
        g.load.mass = 0.2;
        g.load.centreOfMass = {0.0, -0.03};
        const double mgl = 0.2 * standardGravity * 0.03;
        const LoadTerms t = loadTerms(g);
        EXPECT_NEAR(t.stiffness(2, 2), mgl * std::cos(theta), 1e-15);
        EXPECT_NEAR(t.gradient.z(), mgl * std::sin(theta), 1e-15);
        const Eigen::Vector2d forceBase = Eigen::Rotation2Dd(theta).toRotationMatrix() * t.wrench.head<2>();
        EXPECT_NEAR(forceBase.x(), 0.0, 1e-15);
        EXPECT_NEAR(forceBase.y(), -0.2 * standardGravity, 1e-15);
        EXPECT_TRUE(t.stiffness.topRows<2>().isZero(0.0));
    }
    // A weight above the origin softens the turn by the same amount.
    Grasp g = test::paperExample();
    const double before = analyze(g).stiffness(2, 2);
    g.load.mass = 0.01;
    g.load.centreOfMass = {0.0, 0.005};
    const Analysis a = analyze(g);
    EXPECT_NEAR(a.stiffness(2, 2), before - 0.01 * standardGravity * 0.005, 1e-15);
}

TEST(Load, ExternalWrenchIsADeadLoadAtTheObjectOrigin)
{
    Grasp g = test::paperExample();
    g.objectPose.theta = 0.3;
    g.load.externalWrench = {1.5, -2.0, 0.05};
    const LoadTerms t = loadTerms(g);
    EXPECT_EQ(t.wrench, g.load.externalWrench);
    EXPECT_EQ(t.stiffness, Eigen::Matrix3d::Zero());
    // Its potential is exactly linear in (x, y, zeta).
    const Eigen::Vector3d eps(0.01, -0.02, 0.7);
    EXPECT_NEAR(loadEnergy(g, eps), -g.load.externalWrench.dot(eps), 1e-15);
}

TEST(Load, BalancedForcesCarryTheLoadOnRandomGrasps)
{
    std::mt19937 rng(7);
    int balanced = 0;
    int refused = 0;
    for (int seed = 1; seed <= 150; ++seed) {
        Grasp g = test::randomGrasp(static_cast<std::uint32_t>(seed), {2, 4, 4, 0.3});
        g.load = randomLoad(rng);
        const ForceBalance b = balanceForces(g);
        if (!b.balanced) {
            EXPECT_FALSE(b.error.empty());
            ++refused;
            continue;
        }
        ++balanced;
        ASSERT_TRUE(b.grasp.has_value());
        EXPECT_GE(b.forces.minCoeff(), 0.1 - 1e-9) << "seed " << seed;
        const Analysis a = analyze(*b.grasp);
        ASSERT_TRUE(a.valid()) << a.reason;
        EXPECT_TRUE(a.inEquilibrium) << "seed " << seed << ": " << a.reason;
        const double scale = b.forces.sum() + a.loadWrench.head<2>().norm();
        EXPECT_LE(a.wrench.head<2>().norm(), 1e-9 * scale) << "seed " << seed;
        // Without the load the same forces do not balance (the load is carried, not ignored).
        Grasp unloaded = *b.grasp;
        unloaded.load = ObjectLoad{};
        EXPECT_FALSE(analyze(unloaded).inEquilibrium) << "seed " << seed;
    }
    std::printf("loaded random grasps balanced: %d, refused with a reason: %d\n", balanced, refused);
    EXPECT_GT(balanced, 30);
}

TEST(Load, PaperExampleHoldsFiftyGramsAgainstGravity)
{
    Grasp g = test::paperExample();
    g.load.mass = 0.05;
    // As drawn, the contact forces do not carry the weight.
    const Analysis unbalanced = analyze(g);
    EXPECT_EQ(unbalanced.verdict, Verdict::NotInEquilibrium);
    EXPECT_NE(unbalanced.reason.find("do not balance the load"), std::string::npos) << unbalanced.reason;
    const ForceBalance b = balanceForces(g);
    ASSERT_TRUE(b.balanced) << b.error;
    const Analysis a = analyze(*b.grasp);
    EXPECT_TRUE(a.inEquilibrium) << a.reason;
    // The weight acts at the object origin (the centre of mass by default), so H^fs changes only
    // through the forces that now carry it: the grasp stays stable, and the lower contacts press
    // harder than the upper ones (the weight pulls the object towards the palm).
    EXPECT_EQ(a.verdict, Verdict::Stable) << a.reason;
    EXPECT_EQ(a.reason, "G^fs = 0 and H^fs is positive definite");
    EXPECT_NEAR(a.loadWrench.y(), -0.05 * standardGravity, 1e-15);
    std::printf("paper example with 50 g: forces %.6f %.6f %.6f %.6f N, lambda %.6g %.6g %.6g\n", b.forces(0),
                b.forces(1), b.forces(2), b.forces(3), a.eigenvalues(0), a.eigenvalues(1), a.eigenvalues(2));
}

TEST(Load, ForceBalanceSaysWhyALoadCannotBeCarried)
{
    // The right finger alone presses the object towards -x and up: a pull towards -x (away from
    // it) would need its contacts to pull.
    Grasp g = test::paperExample();
    g.fingers.pop_back();
    g.load.externalWrench = {-1.0, 0.0, 0.0};
    const ForceBalance b = balanceForces(g);
    ASSERT_FALSE(b.balanced);
    EXPECT_NE(b.error.find("carry the load (-1 N, 0 N, 0 Nm; object frame)"), std::string::npos) << b.error;
    // The paper example's two fingers can squeeze the object, so they carry any load: pressing
    // harder on every contact makes room for it.
    Grasp both = test::paperExample();
    both.load.externalWrench = {0.0, 100.0, 0.3};
    const ForceBalance c = balanceForces(both);
    ASSERT_TRUE(c.balanced) << c.error;
    EXPECT_TRUE(analyze(*c.grasp).inEquilibrium);
}

TEST(Load, ModeEnergyAndLargeMotionIncludeTheLoad)
{
    Grasp g = test::paperExample();
    g.load.mass = 0.05;
    g = *balanceForces(g).grasp;
    const LargeMotionSolver solver(g);
    Grasp unloaded = g;
    unloaded.load = ObjectLoad{};
    const LargeMotionSolver without(unloaded);
    const Eigen::Vector3d eps(1e-4, -2e-4, 3e-3);
    const LargeMotionResult r = solver.solve(eps);
    const LargeMotionResult s = without.solve(eps);
    ASSERT_TRUE(r.ok && s.ok);
    EXPECT_NEAR(r.energy - s.energy, loadEnergy(g, eps), 1e-15);
}

TEST(Load, LoadedEquilibriumWithoutAnExtraWrenchStaysAtTheDrawnPose)
{
    Grasp g = test::paperExample();
    g.load.mass = 0.05;
    g = *balanceForces(g).grasp;
    const Analysis a = analyze(g);
    const LoadedEquilibrium e = loadedEquilibrium(g, a, Eigen::Vector3d::Zero());
    ASSERT_TRUE(e.ok) << e.message;
    EXPECT_LE(e.eps.head<2>().norm(), 1e-12);
    EXPECT_LE(std::abs(e.eps.z()), 1e-9);
    for (std::size_t c = 0; c < 4; ++c) {
        EXPECT_NEAR(e.normalForces(static_cast<Eigen::Index>(c)), balanceForces(g).forces(static_cast<Eigen::Index>(c)),
                    1e-6);
    }
}

TEST(Load, FileRoundTripAndMigration)
{
    Grasp g = test::paperExample();
    g.load.mass = 0.125;
    g.load.centreOfMass = {0.001, -0.002};
    g.load.gravity = {0.5, -9.0};
    g.load.externalWrench = {0.25, 0.0, -0.01};
    const std::string text = serializeProject(g);
    EXPECT_NE(text.find("\"version\": " + std::to_string(projectFormatVersion)), std::string::npos);
    EXPECT_NE(text.find("\"centre_of_mass\""), std::string::npos);
    const LoadResult r = parseProject(text);
    ASSERT_TRUE(r.ok()) << r.error.message;
    EXPECT_EQ(r.grasp->load, g.load);
    // Without loads none of the keys is written.
    const std::string plain = serializeProject(test::paperExample());
    for (const char* key : {"mass", "centre_of_mass", "external_wrench", "gravity"}) {
        EXPECT_EQ(plain.find(key), std::string::npos) << key;
    }
    // A version 3 file with a load key was not written by a version 3 writer.
    std::string v3 = text;
    v3.replace(v3.find("\"version\": " + std::to_string(projectFormatVersion)), 12, "\"version\": 3");
    const LoadResult old = parseProject(v3);
    ASSERT_FALSE(old.ok());
    EXPECT_NE(old.error.message.find("came with version 4"), std::string::npos) << old.error.message;
}

TEST(Load, BadLoadsAreRefusedByName)
{
    struct Case {
        const char* json;
        const char* path;
    };
    const Case cases[] = {
        {R"("mass": -1)", "object.mass"},
        {R"("mass": 1e7)", "object.mass"},
        {R"("centre_of_mass": {"x": 1e5, "y": 0})", "object.centre_of_mass.x"},
        {R"("external_wrench": {"x": 0, "y": 2e9, "moment": 0})", "object.external_wrench.y"},
    };
    const std::string base = serializeProject(test::paperExample());
    for (const Case& c : cases) {
        std::string text = base;
        text.insert(text.find("\"pose\""), std::string(c.json) + ", ");
        const LoadResult r = parseProject(text);
        ASSERT_FALSE(r.ok()) << c.json;
        EXPECT_NE(r.error.message.find(c.path), std::string::npos) << r.error.message;
    }
    std::string text = base;
    text.insert(text.find("\"fingers\""), R"("gravity": {"x": 0, "y": 1e300}, )");
    const LoadResult r = parseProject(text);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error.message.find("gravity.y"), std::string::npos) << r.error.message;
}

TEST(Load, ParameterPathsReachTheLoads)
{
    Grasp g = test::paperExample();
    for (const char* path :
         {"object.mass", "object.centre_of_mass.x", "object.centre_of_mass.y", "gravity.x", "gravity.y",
          "object.external_wrench.x", "object.external_wrench.y", "object.external_wrench.moment"}) {
        const ParameterResolution r = resolveParameter(g, path);
        ASSERT_TRUE(r.ok()) << path << ": " << r.error;
        r.ref.set(0.5);
    }
    EXPECT_EQ(g.load.mass, 0.5);
    EXPECT_EQ(g.load.centreOfMass, Eigen::Vector2d(0.5, 0.5));
    EXPECT_EQ(g.load.gravity, Eigen::Vector2d(0.5, 0.5));
    EXPECT_EQ(g.load.externalWrench, Eigen::Vector3d(0.5, 0.5, 0.5));
    EXPECT_EQ(resolveParameter(g, "object.mass").unit, "kg");
    EXPECT_EQ(resolveParameter(g, "object.external_wrench.moment").unit, "Nm");
    const ParameterResolution bad = resolveParameter(g, "object.external_wrench.z");
    EXPECT_NE(bad.error.find("moment"), std::string::npos) << bad.error;
}
