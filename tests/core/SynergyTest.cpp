// Hands with synergies (top-level `synergies`, version 9, SynGrasp's model): H^fs and G^fs against
// central differences of the explicit total energy, H^fs against SynGrasp's published formula at
// vanishing preload, the pre-force term with preload, rigid synergies, and dH/dk_z.

#include "ParameterAccess.h"
#include "RandomGrasps.h"
#include "SynergyOracle.h"
#include "TestGrasps.h"
#include "mechanics/Analysis.h"
#include "model/Synergies.h"

#include <cstdio>
#include <gtest/gtest.h>
#include <limits>
#include <random>

using namespace prehensile;

namespace {

double relativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double scale)
{
    return (a - b).cwiseAbs().maxCoeff() / scale;
}

/// A random tendon (k_t > 0 on most) on about half the fingers of g.
void addRandomTendons(Grasp& g, std::uint32_t seed)
{
    std::mt19937 rng(seed * 7919u + 5u);
    auto uni = [&rng](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    for (Finger& f : g.fingers) {
        if (f.joints.empty() || uni(0.0, 1.0) < 0.5) {
            continue;
        }
        Tendon t;
        for (const Joint& j : f.joints) {
            t.radii.push_back(j.type == JointType::Revolute ? uni(-0.015, 0.015) : uni(-1.0, 1.0));
        }
        t.stiffness = uni(0.0, 1.0) < 0.25 ? 0.0 : uni(10.0, 5e4);
        t.tension = uni(0.0, 20.0);
        f.tendons.push_back(t);
    }
}

/// A random grasp with tendons and synergies that analyses (some random hands have a joint on no
/// contact, which leaves U_ww singular with or without synergies: the next seed is taken).
Grasp randomSynergyGrasp(std::uint32_t& seed, double rigidShare = 0.25)
{
    for (;; ++seed) {
        Grasp g = test::randomGrasp(seed);
        addRandomTendons(g, seed);
        test::addRandomSynergies(g, seed, rigidShare);
        if (g.synergies.any() && analyze(g).valid()) {
            return g;
        }
    }
}

/// Every contact of g sticking, with friction and a vanishing force: SynGrasp's setting.
void stickEverywhere(Grasp& g, double normalForce)
{
    const auto stick = [normalForce](Contact& c) {
        c.model = ContactModel::Sticking;
        c.friction = 1.0;
        c.normalForce = normalForce;
        c.tangentialForce = 0.0;
    };
    for (Finger& f : g.fingers) {
        for (Contact& c : f.baseContacts) {
            stick(c);
        }
        for (Joint& j : f.joints) {
            for (Contact& c : j.link.contacts) {
                stick(c);
            }
        }
    }
}

} // namespace

// H^fs and G^fs of hands with tendons and synergies (finite and rigid k_z) against central
// differences of the explicit total energy (Energy.h: the joint springs about S dz, the synergy
// springs 1/2 k_z (z_0 + dz)^2). 1e-6 relative on H^fs: the Richardson-extrapolated differences
// keep about 8 digits of U (step 3e-5, truncation O(h^4) ~ 1e-18, round-off ~ 1e-16 / h^2 ~ 1e-7
// relative), as in StiffnessOracleTest. The gradient in w and dz vanishes: z_0 balances S^T tau.
TEST(Synergies, StiffnessMatchesTotalEnergyOnRandomHandsWithTendonsAndSynergies)
{
    constexpr int hands = 200;
    double worstH = 0.0;
    int synergies = 0;
    int rigid = 0;
    std::uint32_t seed = 1;
    for (int trial = 0; trial < hands; ++trial, ++seed) {
        const Grasp g = randomSynergyGrasp(seed);
        synergies += static_cast<int>(g.synergies.count());
        rigid += static_cast<int>(g.synergies.count() - test::flexibleColumns(g).size());
        const Analysis a = analyze(g);
        ASSERT_TRUE(a.valid()) << "seed " << seed << ": " << a.reason;
        const test::HandOracle o = test::handOracle(g);
        const double eh = relativeError(a.stiffness, o.h, a.stiffness.cwiseAbs().maxCoeff());
        worstH = std::max(worstH, eh);
        EXPECT_LE(eh, 1e-6) << "seed " << seed << "\nanalytic\n" << a.stiffness << "\noracle\n" << o.h;
        const double forceScale = o.gradient.head<3>().cwiseAbs().maxCoeff() + 1.0;
        EXPECT_LE(relativeError(a.wrench, o.gradient.head<3>(), forceScale), 1e-8) << "seed " << seed;
        EXPECT_LE(o.gradient.tail(o.gradient.size() - 3).cwiseAbs().maxCoeff(), 1e-7 * forceScale)
            << "seed " << seed << ": the total energy is not stationary in w and dz";
    }
    std::printf("hands %d, synergies %d (rigid %d), worst relative error H %.3g\n", hands, synergies, rigid, worstH);
}

// At vanishing preload (1e-9 N per contact, every contact sticking) H^fs equals SynGrasp's
// K = G (Kc^-1 + J Kq^-1 J^T + J S Kz^-1 S^T J^T)^-1 G^T on 200 random hands with full-rank S and
// finite and rigid k_z. 1e-9 relative: both are exact up to rounding of well-conditioned
// solves (~1e-13 here) and the pre-force term left by 1e-9 N (~1e-9 N x curvatures of 300 1/m
// against stiffnesses of 1e2 and more: below 1e-10 relative).
TEST(Synergies, StiffnessEqualsSynGraspFormulaAtVanishingPreload)
{
    constexpr int hands = 200;
    double worst = 0.0;
    std::uint32_t seed = 1000;
    for (int trial = 0; trial < hands; ++trial, ++seed) {
        Grasp g = randomSynergyGrasp(seed, 0.3);
        stickEverywhere(g, 1e-9);
        for (Finger& f : g.fingers) {
            for (Tendon& t : f.tendons) {
                t.tension = 0.0; // no preload from the tendons either
            }
        }
        const Analysis a = analyze(g);
        ASSERT_TRUE(a.valid()) << "seed " << seed << ": " << a.reason;
        const Eigen::Matrix3d k = test::synGraspStiffness(g);
        const double e = relativeError(a.stiffness, k, k.cwiseAbs().maxCoeff());
        worst = std::max(worst, e);
        EXPECT_LE(e, 1e-9) << "seed " << seed << "\nPrehensile\n" << a.stiffness << "\nSynGrasp\n" << k;
    }
    std::printf("hands %d, worst relative difference from SynGrasp's K %.3g\n", hands, worst);
}

// With preload the difference from SynGrasp's K is the pre-force term: the contact forces' own
// U_zz term, linear in the forces, so H^fs(t f) - K = t D + O(t^2) with D fixed and not zero. Over
// t = 1e-2 and 5e-3 the slopes agree to 2e-2 relative (the O(t) remainder), and the difference
// itself is far above the 1e-9 of the vanishing preload.
TEST(Synergies, DifferenceFromSynGraspWithPreloadIsThePreForceTerm)
{
    std::uint32_t seed = 3000;
    for (int trial = 0; trial < 20; ++trial, ++seed) {
        Grasp g = randomSynergyGrasp(seed);
        const auto differenceAt = [&g](double scale) {
            Grasp scaled = g;
            stickEverywhere(scaled, 1.0);
            for (Finger& f : scaled.fingers) {
                for (Tendon& t : f.tendons) {
                    t.tension = 0.0;
                }
            }
            const Eigen::Matrix3d k = test::synGraspStiffness(scaled);
            stickEverywhere(scaled, 10.0 * scale);
            return Eigen::Matrix3d(analyze(scaled).stiffness - k);
        };
        const Eigen::Matrix3d d1 = differenceAt(1e-2) / 1e-2;
        const Eigen::Matrix3d d2 = differenceAt(5e-3) / 5e-3;
        const double size = d2.cwiseAbs().maxCoeff();
        EXPECT_GT(size, 1e-6) << "seed " << seed << ": no pre-force term";
        EXPECT_LE(relativeError(d1, d2, size), 2e-2) << "seed " << seed << "\n" << d1 << "\n" << d2;
    }
}

// Rigid synergies hold every joint reference: the fingers stay independent, and H^fs, Q_i and the
// sensitivities are those of the hand without synergies, bit for bit.
TEST(Synergies, RigidSynergiesLeaveTheFingersIndependentBitForBit)
{
    for (std::uint32_t seed = 1; seed <= 50; ++seed) {
        Grasp g = test::randomGrasp(seed);
        const Analysis plain = analyze(g);
        test::addRandomSynergies(g, seed, 1.0);
        if (!g.synergies.any()) {
            continue;
        }
        const Analysis held = analyze(g);
        EXPECT_EQ(held.verdict, plain.verdict) << "seed " << seed;
        EXPECT_EQ(held.stiffness, plain.stiffness) << "seed " << seed;
        ASSERT_EQ(held.sensitivities.size(), plain.sensitivities.size()) << "seed " << seed;
        for (std::size_t i = 0; i < held.fingers.size(); ++i) {
            EXPECT_EQ(held.fingers[i].q, plain.fingers[i].q) << "seed " << seed;
        }
    }
}

// Every sensitivity of a hand with synergies (curvatures, surface and joint stiffnesses, tendons
// and each k_z) against central differences of analyze() in that parameter, the best of relative
// steps 1e-4, 1e-5 and 1e-6 (truncation against round-off, as SensitivityTest): 1e-4 of the change
// p dH/dp, or 1e-8 of H^fs where the parameter barely moves it, the house's tolerance for these.
TEST(Synergies, SensitivitiesMatchDifferencesOfTheAnalysis)
{
    std::uint32_t seed = 5000;
    int checked = 0;
    int synergyEntries = 0;
    for (int trial = 0; trial < 40; ++trial, ++seed) {
        Grasp g = randomSynergyGrasp(seed);
        const Analysis a = analyze(g);
        for (const Sensitivity& s : a.sensitivities) {
            if (s.kind == ParameterKind::JointCoupling) {
                continue; // an entry moves with its mirror: JointCouplingTest's case
            }
            const double value = test::parameterRef(g, s);
            if (value == 0.0) {
                continue; // k_t = 0 is the domain's edge (a negative k_t is refused): no central difference
            }
            const Eigen::Matrix3d analytic = s.stiffnessDerivative();
            // in units of H^fs (derivative times the value): 1e-4 of the change, or 1e-8 of H^fs for a
            // parameter that barely moves it; the best of three steps, as SensitivityTest does
            const double p = std::abs(value);
            double best = std::numeric_limits<double>::infinity();
            for (const double rel : {1e-4, 1e-5, 1e-6}) {
                Grasp plus = g;
                Grasp minus = g;
                const double h = rel * p;
                test::parameterRef(plus, s) = value + h;
                test::parameterRef(minus, s) = value - h;
                const Eigen::Matrix3d fd = (analyze(plus).stiffness - analyze(minus).stiffness) / (2.0 * h);
                const double scale = std::max(fd.cwiseAbs().maxCoeff() * p, 1e-4 * a.stiffness.cwiseAbs().maxCoeff());
                best = std::min(best, relativeError(analytic * p, fd * p, scale));
            }
            EXPECT_LE(best, 1e-4) << "seed " << seed << " " << parameterPath(s) << "\nanalytic\n" << analytic;
            ++checked;
            synergyEntries += s.kind == ParameterKind::SynergyStiffness;
        }
    }
    EXPECT_GT(synergyEntries, 20);
    std::printf("sensitivities checked %d, of them k_z %d\n", checked, synergyEntries);
}
