// Every sensitivity dH^fs/dp (eq. 34-38) against central finite differences: of the analytic
// H^fs in p on many grasps, and of the explicit-energy oracle's H^fs in p on a few.

#include "EnergyOracle.h"
#include "ParameterAccess.h"
#include "RandomGrasps.h"
#include "TestGrasps.h"
#include "mechanics/Analysis.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>
#include <limits>

using namespace prehensile;

namespace {

double stepFor(double value) { return 1e-5 * std::max(std::abs(value), 1.0); }

Eigen::Matrix3d analyticStiffness(const Grasp& g)
{
    AnalysisOptions o;
    o.sensitivities = false;
    return analyze(g, o).stiffness;
}

Eigen::Matrix3d oracleStiffness(const Grasp& g) { return test::oracleStiffness(g); }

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
        // Sign: curvatures soften the grasp (eq. 34-35), stiffnesses stiffen it (eq. 37-38).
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
            const Eigen::Matrix3d fd =
                (4.0 * centralDifference(g, s, h / 2.0, oracleStiffness) - centralDifference(g, s, h, oracleStiffness)) /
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
