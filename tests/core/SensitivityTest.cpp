// Every sensitivity dH^fs/dp (eqs. (34)-(38)) against central finite differences: of the analytic
// H^fs in p on many grasps, and of the explicit-energy oracle's H^fs in p on a few.

#include "EnergyOracle.h"
#include "ParameterAccess.h"
#include "RandomGrasps.h"
#include "TestGrasps.h"
#include "mechanics/Analysis.h"
#include "mechanics/SensitivityRanking.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>
#include <limits>

using namespace prehensile;

namespace {

double stepFor(double value)
{
    return 1e-5 * std::max(std::abs(value), 1.0);
}

Eigen::Matrix3d analyticStiffness(const Grasp& g)
{
    AnalysisOptions o;
    o.sensitivities = false;
    return analyze(g, o).stiffness;
}

Eigen::Matrix3d oracleStiffness(const Grasp& g)
{
    return test::oracleStiffness(g);
}

Eigen::Matrix3d centralDifference(const Grasp& g, const Sensitivity& s, double h,
                                  Eigen::Matrix3d (*stiffness)(const Grasp&))
{
    Grasp plus = g;
    Grasp minus = g;
    test::parameterRef(plus, s) += h;
    test::parameterRef(minus, s) -= h;
    return (stiffness(plus) - stiffness(minus)) / (2.0 * h);
}

/// The smallest error of a central difference over a sweep of steps: near a pole of H(p) (a
/// finger close to a free motion) large steps are wrong, and round-off spoils tiny ones, so the
/// derivative check looks for the step where the difference quotient converges. A wrong
/// analytic derivative agrees at no step.
double bestError(const Grasp& g, const Sensitivity& s, const Eigen::Matrix3d& analytic)
{
    const double p = test::parameterRef(const_cast<Grasp&>(g), s);
    double best = std::numeric_limits<double>::infinity();
    for (double rel : {1e-3, 1e-4, 1e-5, 1e-6, 1e-7}) {
        const double h = rel * std::max(std::abs(p), 1.0);
        const Eigen::Matrix3d fd = (4.0 * centralDifference(g, s, h / 2.0, analyticStiffness) -
                                    centralDifference(g, s, h, analyticStiffness)) /
                                   3.0;
        best = std::min(best, (fd - analytic).cwiseAbs().maxCoeff());
    }
    return best;
}

void checkAgainstAnalyticH(const Grasp& g, const std::string& label)
{
    const Analysis a = analyze(g);
    ASSERT_TRUE(a.valid()) << label << ": " << a.reason;
    ASSERT_FALSE(a.sensitivities.empty());
    const double hScale = a.stiffness.cwiseAbs().maxCoeff();
    for (const Sensitivity& s : a.sensitivities) {
        const double p = test::parameterRef(const_cast<Grasp&>(g), s);
        const Eigen::Matrix3d an = s.stiffnessDerivative();
        // Sensitivities whose whole effect (dH/dp times p) is below 1e-4 of H are judged
        // against that floor, not against round-off.
        const double scale = std::max(an.cwiseAbs().maxCoeff(), 1e-4 * hScale / std::max(std::abs(p), 1.0));
        EXPECT_LE(bestError(g, s, an), 1e-4 * scale) << label << " " << parameterPath(s) << "\nanalytic\n" << an;
        // Sign: curvatures soften the grasp (eqs. (34)-(35)), stiffnesses stiffen it (eqs. (37)-(38)).
        const bool curvature = s.kind == ParameterKind::KappaObject || s.kind == ParameterKind::KappaFinger;
        EXPECT_EQ(s.coefficient < 0.0, curvature);
    }
}

} // namespace

TEST(Sensitivity, MatchesFiniteDifferenceOfStiffnessOnPaperExample)
{
    checkAgainstAnalyticH(test::paperExample(), "paper example");
}

TEST(Sensitivity, MatchesFiniteDifferenceOfStiffnessOnRandomGrasps)
{
    for (int seed = 1; seed <= 40; ++seed) {
        checkAgainstAnalyticH(test::randomGrasp(static_cast<std::uint32_t>(seed)), "seed " + std::to_string(seed));
    }
}

TEST(Sensitivity, MatchesFiniteDifferenceOfEnergyOracle)
{
    // The oracle H^fs needs no formula at all; differentiate it in each parameter. Its own
    // round-off (about 1e-7 of |H|) limits the step, so the check runs on grasps whose stiffness
    // is not dominated by a near-free finger: the paper example and the first random grasps of
    // moderate conditioning.
    std::vector<Grasp> grasps{test::paperExample()};
    for (std::uint32_t seed = 1; grasps.size() < 4; ++seed) {
        Grasp g = test::randomGrasp(seed, {1, 2, 3, 0.4});
        const Analysis a = analyze(g);
        if (a.valid() && a.eigenvalues.cwiseAbs().minCoeff() > 1e-3 * a.eigenvalues.cwiseAbs().maxCoeff()) {
            grasps.push_back(std::move(g));
        }
    }
    int checked = 0;
    for (const Grasp& g : grasps) {
        const Analysis a = analyze(g);
        ASSERT_TRUE(a.valid());
        const double hScale = a.stiffness.cwiseAbs().maxCoeff();
        for (const Sensitivity& s : a.sensitivities) {
            const double p = test::parameterRef(const_cast<Grasp&>(g), s);
            // Steps on the parameter's natural scale: curvatures vary on ~100 1/m.
            const bool curvature = s.kind == ParameterKind::KappaObject || s.kind == ParameterKind::KappaFinger;
            const double h = 5e-2 * (curvature ? std::max(std::abs(p), 100.0) : std::abs(p));
            const Eigen::Matrix3d fd = (4.0 * centralDifference(g, s, h / 2.0, oracleStiffness) -
                                        centralDifference(g, s, h, oracleStiffness)) /
                                       3.0;
            const Eigen::Matrix3d an = s.stiffnessDerivative();
            const double scale = std::max(an.cwiseAbs().maxCoeff(), 1e-4 * hScale / std::max(std::abs(p), 1.0));
            EXPECT_LE((fd - an).cwiseAbs().maxCoeff(), 1e-3 * scale) << g.name << " " << parameterPath(s);
            ++checked;
        }
    }
    EXPECT_GT(checked, 40);
}

TEST(Sensitivity, EigenvalueDerivativesMatchFiniteDifferences)
{
    for (int seed = 1; seed <= 20; ++seed) {
        const Grasp g = test::randomGrasp(static_cast<std::uint32_t>(seed));
        const Analysis a = analyze(g);
        ASSERT_TRUE(a.valid());
        const double gap = std::min(a.eigenvalues(1) - a.eigenvalues(0), a.eigenvalues(2) - a.eigenvalues(1));
        if (gap < 1e-3 * a.eigenvalues.cwiseAbs().maxCoeff()) {
            continue; // repeated eigenvalues have no individual derivative
        }
        for (const Sensitivity& s : a.sensitivities) {
            const double p = test::parameterRef(const_cast<Grasp&>(g), s);
            double best = std::numeric_limits<double>::infinity();
            for (double rel : {1e-3, 1e-4, 1e-5}) {
                Grasp plus = g;
                Grasp minus = g;
                const double h = rel * std::max(std::abs(p), 1.0);
                test::parameterRef(plus, s) += h;
                test::parameterRef(minus, s) -= h;
                const Eigen::Vector3d fd = (analyze(plus).eigenvalues - analyze(minus).eigenvalues) / (2.0 * h);
                best = std::min(best, (fd - s.eigenvalueDerivatives).cwiseAbs().maxCoeff());
            }
            const double scale = std::max(s.eigenvalueDerivatives.cwiseAbs().maxCoeff(),
                                          1e-4 * a.eigenvalues.cwiseAbs().maxCoeff() / std::max(std::abs(p), 1.0));
            EXPECT_LE(best, 1e-4 * scale) << "seed " << seed << " " << parameterPath(s);
        }
    }
}

TEST(Sensitivity, CurvatureEffectsAreNegativeAndStiffnessEffectsPositiveSemiDefinite)
{
    const Analysis a = analyze(test::randomGrasp(5));
    for (const Sensitivity& s : a.sensitivities) {
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(s.stiffnessDerivative());
        const double big = eig.eigenvalues().cwiseAbs().maxCoeff();
        if (s.coefficient < 0.0) {
            EXPECT_LE(eig.eigenvalues()(2), 1e-12 * big) << parameterPath(s);
        } else {
            EXPECT_GE(eig.eigenvalues()(0), -1e-12 * big) << parameterPath(s);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The relative sensitivity e = (p / lambda_1) d lambda_1 / dp = d ln lambda_1 / d ln p, by which
// the editor ranks parameters of different units.

TEST(SensitivityRanking, RelativeSensitivityIsTheLogLogSlopeOfTheWeakestEigenvalue)
{
    // Against a central difference in ln p: p (1 +- h), h = 1e-4, of ln lambda_1. The difference
    // is accurate to O(h^2) times the third log-derivative (~1e-8 here) plus round-off of
    // ln lambda_1 over 2h (~1e-12 / 1e-4): a tolerance of 1e-5 (|e| + 1e-3) holds both.
    int checked = 0;
    int skipped = 0;
    for (int seed = 1; seed <= 20; ++seed) {
        const Grasp g = test::randomGrasp(static_cast<std::uint32_t>(seed));
        const Analysis a = analyze(g);
        ASSERT_TRUE(a.valid());
        const double gap = a.eigenvalues(1) - a.eigenvalues(0);
        if (std::abs(a.eigenvalues(0)) < 1e-6 * a.eigenvalues.cwiseAbs().maxCoeff() ||
            gap < 1e-3 * a.eigenvalues.cwiseAbs().maxCoeff()) {
            ++skipped; // lambda_1 must be simple and away from 0 for ln |lambda_1| to have a slope
            continue;
        }
        for (const RankedSensitivity& r : rankSensitivities(a, g)) {
            const Sensitivity& s = a.sensitivities[static_cast<std::size_t>(r.index)];
            ASSERT_EQ(r.value, test::parameterRef(const_cast<Grasp&>(g), s)) << parameterPath(s);
            if (r.value == 0.0) {
                EXPECT_EQ(r.relative, 0.0); // a zero changes by nothing in relative terms
                continue;
            }
            const double h = 1e-4;
            Grasp plus = g;
            Grasp minus = g;
            test::parameterRef(plus, s) = r.value * (1.0 + h);
            test::parameterRef(minus, s) = r.value * (1.0 - h);
            // ln |lambda_1|: the same slope for a negative lambda_1 (an unstable grasp).
            const double lp = analyze(plus).eigenvalues(0) / a.eigenvalues(0);
            const double lm = analyze(minus).eigenvalues(0) / a.eigenvalues(0);
            ASSERT_GT(lp, 0.0);
            ASSERT_GT(lm, 0.0);
            const double fd = (std::log(lp) - std::log(lm)) / (std::log1p(h) - std::log1p(-h));
            EXPECT_NEAR(r.relative, fd, 1e-5 * (std::abs(fd) + 1e-3)) << "seed " << seed << " " << parameterPath(s);
            ++checked;
        }
    }
    EXPECT_GT(checked, 150);
    EXPECT_LE(skipped, 4) << "too few random grasps with a simple lambda_1 away from 0";
}

TEST(SensitivityRanking, RanksByRelativeEffectAndNamesParametersInWords)
{
    const Grasp g = test::paperExample();
    const Analysis a = analyze(g);
    const std::vector<RankedSensitivity> ranked = rankSensitivities(a, g);
    ASSERT_EQ(ranked.size(), a.sensitivities.size());
    for (std::size_t i = 1; i < ranked.size(); ++i) {
        EXPECT_GE(std::abs(ranked[i - 1].relative), std::abs(ranked[i].relative));
    }
    // The paper's grasp: two fingers "right" and "left" of two links with one contact each.
    for (const Sensitivity& s : a.sensitivities) {
        const std::string label = parameterLabel(s, g);
        const std::string finger = g.fingers[static_cast<std::size_t>(s.finger)].name;
        EXPECT_EQ(label.rfind(finger + ", ", 0), 0u) << label;
        EXPECT_EQ(label.find("contact"), std::string::npos) << label; // one contact per link
        EXPECT_EQ(label.find("fingers["), std::string::npos) << label;
    }
    Sensitivity kappa;
    kappa.kind = ParameterKind::KappaObject;
    kappa.finger = 0;
    kappa.joint = 1;
    kappa.contact = 0;
    EXPECT_EQ(parameterLabel(kappa, g), g.fingers[0].name + ", link 2: κ_o");
    Sensitivity joint;
    joint.kind = ParameterKind::JointStiffness;
    joint.finger = 1;
    joint.joint = 0;
    EXPECT_EQ(parameterLabel(joint, g), g.fingers[1].name + ", joint 1: stiffness");
    // A finger without a name is numbered; a link with two contacts numbers them.
    Grasp two = g;
    two.fingers[0].name.clear();
    two.fingers[0].joints[1].link.contacts.push_back(two.fingers[0].joints[1].link.contacts[0]);
    Sensitivity second = kappa;
    second.contact = 1;
    second.kind = ParameterKind::SurfaceStiffnessZeta;
    EXPECT_EQ(parameterLabel(second, two), "finger 1, link 2, contact 2: surface stiffness ζ");
    // lambda_1 = 0: no relative sensitivity, ranked last.
    Analysis zero = a;
    zero.eigenvalues(0) = 0.0;
    for (const RankedSensitivity& r : rankSensitivities(zero, g)) {
        EXPECT_TRUE(std::isnan(r.relative));
    }
}
