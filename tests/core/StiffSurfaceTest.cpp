// Stiff surfaces (docs/analysis.md, "Stiff surfaces"): the compliance form keeps H^fs's digits as
// S_p grows without bound, where the stiffness form's Schur complement cancels.

#include "RandomGrasps.h"
#include "io/ProjectFile.h"
#include "mechanics/Analysis.h"
#include "mechanics/ContactJacobian.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace prehensile;

namespace {

Grasp frictionalPinch()
{
    const LoadResult r = loadProjectFile(std::string(PREHENSILE_SOURCE_DIR) + "/projects/frictional-pinch.grasp.json");
    EXPECT_TRUE(r.ok()) << r.error.message;
    return *r.grasp;
}

void setSurfaceStiffness(Grasp& g, double k)
{
    for (Finger& f : g.fingers) {
        for (Joint& j : f.joints) {
            for (Contact& c : j.link.contacts) {
                // N/m along and across the normal, and k times (1 cm)^2 in Nm/rad for the turn.
                c.surfaceStiffness = Eigen::Vector3d(k, k, 1e-4 * k).asDiagonal();
            }
        }
    }
}

} // namespace

TEST(StiffSurfaces, PinchApproachesItsRigidClosedFormAtOneOverS)
{
    // Two prismatic jaws (stiffness s, along x) pinch a disc of radius R between convex pads of
    // radius rho with normal force f; frictionless sliding, object origin at the centre. With
    // rigid surfaces the pads' centres stay R + rho from the disc's: a sideways shift y pushes
    // each jaw out by y^2 / (2 (R + rho)) against f, and the spin moves nothing, so
    //   H_rigid = diag(2 s, -2 f / (R + rho), 0).
    // With springs S_p = diag(k, k, 1e-4 k) each jaw is in series with its pad's normal spring,
    // H_xx = 2 s k / (s + k) exactly, and H approaches H_rigid at O(1/k). The stiffness form lost
    // H_yy entirely by k = 1e16; the compliance form keeps it to rounding at every k.
    Grasp g = frictionalPinch();
    const Contact& pad = g.fingers[0].joints[0].link.contacts[0];
    const double s = g.fingers[0].joints[0].stiffness;
    const double f = pad.normalForce;
    const double radius = 1.0 / pad.kappaObject;
    const double rho = 1.0 / pad.kappaFinger;
    const Eigen::Matrix3d rigid = Eigen::Vector3d(2.0 * s, -2.0 * f / (radius + rho), 0.0).asDiagonal();
    const double scale = rigid.cwiseAbs().maxCoeff();
    std::vector<double> ks;
    std::vector<double> distance;
    for (int e = 2; e <= 16; ++e) {
        const double k = std::pow(10.0, e);
        setSurfaceStiffness(g, k);
        const Analysis a = analyze(g);
        ASSERT_TRUE(a.valid()) << "k = " << k << ": " << a.reason;
        EXPECT_NEAR(a.stiffness(0, 0), 2.0 * s * k / (s + k), 1e-12 * scale) << "k = " << k;
        // Rounding of the compliance form: about 1e-16 of the terms (at most a few thousand N/m);
        // the verdict's digits stay.
        EXPECT_GE(a.accuracy.digits, 10.0) << "k = " << k << ": " << a.accuracy.warning;
        ks.push_back(k);
        distance.push_back((a.stiffness - rigid).cwiseAbs().maxCoeff());
        if (e >= 8) {
            EXPECT_TRUE(a.fingers[0].complianceForm) << "k = " << k;
        }
    }
    // O(1/k): the coefficient measured at k = 1e3 and 1e4 bounds every stiffer k, plus rounding.
    const double coefficient = 2.0 * std::max(distance[1] * ks[1], distance[2] * ks[2]);
    for (std::size_t i = 0; i < ks.size(); ++i) {
        EXPECT_LE(distance[i], coefficient / ks[i] + 1e-9 * scale) << "k = " << ks[i];
        if (i > 0) {
            EXPECT_LE(distance[i], distance[i - 1] + 1e-9 * scale) << "not monotone at k = " << ks[i];
        }
    }
    // The O(1/k) term is there: the soft pads differ from the rigid limit by far more than rounding.
    EXPECT_GT(distance[0], 1e3 * 1e-9 * scale);
    EXPECT_LT(distance.back(), 1e-9 * scale);
}

TEST(StiffSurfaces, TheComplianceFormEqualsTheStiffnessForm)
{
    // The two forms are one Schur complement: on random grasps of every model (soft surfaces,
    // where the stiffness form keeps its digits) H^fs, Q_i, the normal-force rates, the inertia of
    // U_ww and every sensitivity agree to rounding, amplified by U_ww's conditioning.
    int checked = 0;
    double worst = 0.0;
    for (int seed = 1; seed <= 120; ++seed) {
        Grasp g = test::randomGrasp(static_cast<std::uint32_t>(seed));
        if (seed % 3 != 0) {
            int k = 0;
            for (Finger& f : g.fingers) {
                for (Joint& j : f.joints) {
                    for (Contact& c : j.link.contacts) {
                        c.model = ++k % 2 == 0 ? ContactModel::Rolling : ContactModel::Sticking;
                        c.friction = 1.0;
                    }
                }
            }
        }
        AnalysisOptions stiffness;
        stiffness.form = SolveForm::Stiffness;
        AnalysisOptions compliance;
        compliance.form = SolveForm::Compliance;
        const Analysis a = analyze(g, stiffness);
        const Analysis b = analyze(g, compliance);
        ASSERT_EQ(a.valid(), b.valid()) << "seed " << seed << ": " << a.reason << " / " << b.reason;
        if (!a.valid()) {
            continue;
        }
        // Judged against the stiffness form's own rounding bound (its accuracy estimate) and the
        // compliance form's, with a factor 10 of slack: agreement to the digits either keeps.
        const double bound =
            10.0 * (a.accuracy.stiffnessError + b.accuracy.stiffnessError) + 1e-13 * a.stiffness.cwiseAbs().maxCoeff();
        const double dh = (a.stiffness - b.stiffness).cwiseAbs().maxCoeff();
        worst = std::max(worst, dh / a.stiffness.cwiseAbs().maxCoeff());
        EXPECT_LE(dh, bound) << "seed " << seed;
        for (std::size_t i = 0; i < a.fingers.size(); ++i) {
            EXPECT_TRUE(b.fingers[i].complianceForm || b.fingers[i].q.size() == 0);
            EXPECT_EQ(a.fingers[i].internalNegativeModes, b.fingers[i].internalNegativeModes) << "seed " << seed;
            if (a.fingers[i].q.size() > 0) {
                const double qScale = std::max(1.0, a.fingers[i].q.cwiseAbs().maxCoeff());
                EXPECT_LE((a.fingers[i].q - b.fingers[i].q).cwiseAbs().maxCoeff(), 1e-7 * qScale) << "seed " << seed;
            }
            if (a.fingers[i].normalForceRates.size() > 0) {
                const double rateScale = std::max(1.0, a.fingers[i].normalForceRates.cwiseAbs().maxCoeff());
                EXPECT_LE((a.fingers[i].normalForceRates - b.fingers[i].normalForceRates).cwiseAbs().maxCoeff(),
                          1e-7 * rateScale)
                    << "seed " << seed;
            }
        }
        ASSERT_EQ(a.sensitivities.size(), b.sensitivities.size());
        for (std::size_t k = 0; k < a.sensitivities.size(); ++k) {
            const Eigen::Matrix3d da = a.sensitivities[k].stiffnessDerivative();
            const Eigen::Matrix3d db = b.sensitivities[k].stiffnessDerivative();
            EXPECT_LE((da - db).cwiseAbs().maxCoeff(), 1e-7 * std::max(1e-12, da.cwiseAbs().maxCoeff()))
                << "seed " << seed << " " << parameterPath(a.sensitivities[k]);
        }
        ++checked;
    }
    std::printf("grasps: %d, worst relative difference of H between the forms %.3g\n", checked, worst);
    EXPECT_GT(checked, 100);
}

TEST(StiffSurfaces, SoftExamplesKeepTheStiffnessForm)
{
    // The automatic choice leaves every soft shipped example in the stiffness form (their numbers,
    // and the goldens, are the paper's formulation's), and switches the pinch once its pads are
    // stiff enough for the stiffness form to drop below 10 digits.
    const LoadResult r = loadProjectFile(std::string(PREHENSILE_SOURCE_DIR) + "/projects/paper-example.grasp.json");
    ASSERT_TRUE(r.ok());
    for (const FingerAnalysis& f : analyze(*r.grasp).fingers) {
        EXPECT_FALSE(f.complianceForm);
    }
    Grasp g = frictionalPinch();
    int switched = -1;
    for (int e = 3; e <= 16 && switched < 0; ++e) {
        setSurfaceStiffness(g, std::pow(10.0, e));
        if (analyze(g).fingers[0].complianceForm) {
            switched = e;
        }
    }
    EXPECT_GE(switched, 5);
    EXPECT_LE(switched, 9);
}

TEST(StiffSurfaces, AStiffnessNear1e300KeepsABoundedRoundingEstimate)
{
    // S_p near 1e300: the rounding bound of H^fs used to overflow (its norms squared the
    // entries), leaving the verdict unresolved. Taken scaled, the bound is finite and the verdict
    // is that of the same surfaces at 1e200 (both in the stiff limit), with the same lambda_1.
    const auto stiffened = [](double s) {
        Grasp g = frictionalPinch();
        for (Finger& f : g.fingers) {
            for (Joint& j : f.joints) {
                for (Contact& c : j.link.contacts) {
                    c.surfaceStiffness = Eigen::Vector3d(s, s, 1e-4 * s).asDiagonal();
                }
            }
        }
        return g;
    };
    const Analysis a = analyze(stiffened(1e300));
    const Analysis b = analyze(stiffened(1e200));
    ASSERT_TRUE(a.valid()) << a.reason;
    EXPECT_TRUE(std::isfinite(a.accuracy.stiffnessError));
    EXPECT_NE(a.verdict, Verdict::Unresolved) << a.reason;
    EXPECT_EQ(a.verdict, b.verdict) << a.reason;
    EXPECT_NEAR(a.eigenvalues(0), b.eigenvalues(0), 1e-9 * std::abs(b.eigenvalues(0)));
}
