// The accuracy estimate of H^fs (Analysis::accuracy, docs/analysis.md "Accuracy") measured, not
// trusted: it must bound the rounding error that exact symmetries of the mechanics expose, and
// the verdict must never be stable or unstable on digits the estimate says are not there.
//
// Two symmetries leave the true H^fs unchanged and move only the rounding:
// - translating the whole grasp (object frame and every finger base) by t: H^fs is expressed in
//   the object frame, so it does not depend on where the base origin is; computed in double, the
//   lever arms are differences of coordinates of size |t| and keep eps |t| of them;
// - turning the whole grasp about the base origin: the object frame turns with it, so H^fs is
//   the same; every entry of U_zz is rounded anew, which exposes the cancellation of the Schur
//   complement when U_ww is stiff.
#include "ExampleProjects.h"
#include "RandomGrasps.h"
#include "TestGrasps.h"
#include "mechanics/Analysis.h"
#include "model/Validation.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <numbers>
#include <random>

using namespace prehensile;

namespace {

Grasp translated(Grasp g, const Eigen::Vector2d& t)
{
    g.objectPose.x += t.x();
    g.objectPose.y += t.y();
    for (Finger& f : g.fingers) {
        f.base.x += t.x();
        f.base.y += t.y();
    }
    return g;
}

/// The whole grasp turned by phi about the base origin.
Grasp turned(Grasp g, double phi)
{
    const Eigen::Rotation2Dd r(phi);
    auto turn = [&](Pose2& p) {
        const Eigen::Vector2d q = r * Eigen::Vector2d(p.x, p.y);
        p.x = q.x();
        p.y = q.y();
        p.theta += phi;
    };
    turn(g.objectPose);
    for (Finger& f : g.fingers) {
        turn(f.base);
    }
    return g;
}

Grasp withSurfaceStiffnessScaled(Grasp g, double factor)
{
    for (Finger& f : g.fingers) {
        for (Contact& c : f.baseContacts) {
            c.surfaceStiffness *= factor;
        }
        for (Joint& j : f.joints) {
            for (Contact& c : j.link.contacts) {
                c.surfaceStiffness *= factor;
            }
        }
    }
    return g;
}

double spectralNorm(const Eigen::Matrix3d& m)
{
    return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(0.5 * (m + m.transpose()))
        .eigenvalues()
        .cwiseAbs()
        .maxCoeff();
}

AnalysisOptions quick()
{
    return AnalysisOptions{.sensitivities = false, .tolerances = {}};
}

} // namespace

TEST(Accuracy, ExamplesAndRandomGraspsKeepTheirDigits)
{
    // Well-posed grasps near the origin: at least 10 digits of H^fs, no warning.
    for (const auto& [name, grasp] : test::exampleGrasps()) {
        const Analysis a = analyze(grasp, quick());
        ASSERT_TRUE(a.valid()) << name;
        EXPECT_GE(a.accuracy.digits, 10.0) << name;
        EXPECT_TRUE(a.accuracy.warning.empty()) << name << ": " << a.accuracy.warning;
    }
    int analysed = 0;
    for (std::uint32_t seed = 1; seed <= 120; ++seed) {
        const Analysis a = analyze(test::randomGrasp(seed), quick());
        if (!a.valid()) {
            continue;
        }
        ++analysed;
        EXPECT_GE(a.accuracy.digits, 8.0) << "seed " << seed;
        EXPECT_NE(a.verdict, Verdict::Unresolved) << "seed " << seed << ": " << a.reason;
    }
    EXPECT_GE(analysed, 100);
}

TEST(Accuracy, TheEstimateBoundsTheErrorOfATranslatedGrasp)
{
    // For each grasp and each distance, the change of H^fs under a translation (all rounding) is
    // within the sum of the two estimates; and the estimate is no vacuous bound: where the
    // change is well above round-off, the estimate is within a factor 1e4 of it.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
    int compared = 0;
    int large = 0;
    for (std::uint32_t seed = 1; seed <= 60; ++seed) {
        const Grasp g = test::randomGrasp(seed);
        const Analysis a0 = analyze(g, quick());
        if (!a0.valid()) {
            continue;
        }
        for (const double distance : {1e-2, 1.0, 1e3, 1e6, 1e9, 1e12}) {
            const double phi = angle(rng);
            const Analysis at =
                analyze(translated(g, distance * Eigen::Vector2d(std::cos(phi), std::sin(phi))), quick());
            if (!at.valid()) {
                continue; // far away a finger may come out singular: degenerate, with its reason
            }
            const double observed = spectralNorm(at.stiffness - a0.stiffness);
            const double bound = at.accuracy.stiffnessError + a0.accuracy.stiffnessError;
            EXPECT_LE(observed, bound) << "seed " << seed << ", moved " << distance << " m";
            ++compared;
            if (observed > 1e3 * a0.accuracy.stiffnessError) {
                ++large;
                EXPECT_LE(bound, 1e4 * observed) << "seed " << seed << ", moved " << distance << " m";
            }
        }
    }
    EXPECT_GE(compared, 300);
    EXPECT_GE(large, 60);
}

TEST(Accuracy, TheEstimateBoundsTheCancellationOfStiffSurfaces)
{
    // Surface stiffness scaled from 1e2 to 1e16 times: the rounding exposed by turning the whole
    // grasp stays within the estimate in either form, and the stiffness form's estimate grows to
    // cover the digits it loses. Where the stiff surfaces do not fix the object at first order (H^fs
    // stays bounded as S_p grows) the automatic choice, the compliance form there, keeps at least 6
    // digits. Where they do (H^fs grows with S_p: a palm pad or a finger with more contacts than
    // joints), H^fs's smallest eigenvalues are differences of terms of the size of S_p in any form,
    // and the estimate says so; those grasps are the second-order classification's to judge.
    int compared = 0;
    int lost = 0;
    int kept = 0;
    int immobilised = 0;
    for (std::uint32_t seed = 1; seed <= 40; ++seed) {
        const Grasp g = test::randomGrasp(seed);
        const Analysis soft = analyze(withSurfaceStiffnessScaled(g, 1.0), quick());
        for (double factor = 1e2; factor <= 1e16; factor *= 100.0) {
            const Grasp stiff = withSurfaceStiffnessScaled(g, factor);
            for (const SolveForm form : {SolveForm::Stiffness, SolveForm::Automatic}) {
                AnalysisOptions o = quick();
                o.form = form;
                const Analysis a = analyze(stiff, o);
                const Analysis b = analyze(turned(stiff, 0.1 * seed), o);
                if (!a.valid() || !b.valid() || !soft.valid()) {
                    continue;
                }
                const double observed = spectralNorm(b.stiffness - a.stiffness);
                EXPECT_LE(observed, a.accuracy.stiffnessError + b.accuracy.stiffnessError)
                    << "seed " << seed << ", S_p x " << factor << (form == SolveForm::Stiffness ? " stiffness" : "");
                ++compared;
                if (form == SolveForm::Stiffness) {
                    lost += a.accuracy.digits < 6.0 ? 1 : 0;
                    continue;
                }
                const double growth = a.eigenvalues.cwiseAbs().maxCoeff() / soft.eigenvalues.cwiseAbs().maxCoeff();
                if (growth > 1e3) {
                    ++immobilised;
                    continue;
                }
                EXPECT_GE(a.accuracy.digits, 6.0)
                    << "seed " << seed << ", S_p x " << factor << ": " << a.accuracy.warning;
                ++kept;
            }
        }
    }
    std::printf("stiff grasps compared: %d; the stiffness form below 6 digits in %d; the automatic form keeps 6 or "
                "more in all %d with bounded H^fs (%d fixed at first order by their stiff surfaces)\n",
                compared, lost, kept, immobilised);
    EXPECT_GE(compared, 400);
    EXPECT_GE(lost, 20); // the stiffest cases do lose digits in the stiffness form, and it says so
    EXPECT_GE(kept, 50); // coverage: 71 bounded stiff grasps in this seeded set
}

TEST(Accuracy, NoConfidentVerdictOnDigitsThatAreNotThere)
{
    // The paper example moved 1e15 m and with S_p of 1e20: the verdict is unresolved and the
    // reason says why; the paper example itself is stable with all its digits.
    const Grasp paper = test::paperExample();
    EXPECT_EQ(analyze(paper).verdict, Verdict::Stable);
    const Analysis moved = analyze(translated(paper, {1e15, 0.0}));
    EXPECT_EQ(moved.verdict, Verdict::Unresolved) << moved.reason;
    EXPECT_NE(moved.reason.find("from the base origin"), std::string::npos) << moved.reason;
    Grasp stiff = paper;
    for (Finger& f : stiff.fingers) {
        for (Joint& j : f.joints) {
            for (Contact& c : j.link.contacts) {
                c.surfaceStiffness = Eigen::Vector3d(1e20, 1e20, 1e20).asDiagonal();
            }
        }
    }
    // In the stiffness form S_p = 1e20 leaves no digit, and the verdict says so; the automatic
    // choice takes the compliance form there and keeps the paper example's stable verdict.
    AnalysisOptions stiffnessForm;
    stiffnessForm.form = SolveForm::Stiffness;
    const Analysis s = analyze(stiff, stiffnessForm);
    EXPECT_EQ(s.verdict, Verdict::Unresolved) << s.reason;
    EXPECT_NE(s.reason.find("U_ww spans too many orders of magnitude"), std::string::npos) << s.reason;
    EXPECT_LT(s.accuracy.digits, 1.0);
    const Analysis rescued = analyze(stiff);
    EXPECT_EQ(rescued.verdict, Verdict::Stable) << rescued.reason;
    EXPECT_GE(rescued.accuracy.digits, 10.0);
    EXPECT_TRUE(rescued.fingers[0].complianceForm);
    // Stable or unstable verdicts keep lambda_1 above the rounding bound everywhere above.
    for (const Analysis& a : {moved, s}) {
        EXPECT_FALSE(a.stable());
    }
}

namespace {

/// Every force, stiffness and load times `factor`: the mechanics are homogeneous of degree one
/// in them, so H^fs and its eigenvalues scale by exactly `factor` (a power of 2 rounds nothing).
Grasp scaledLoads(Grasp g, double factor)
{
    const auto scaleContact = [factor](Contact& c) {
        c.normalForce *= factor;
        c.tangentialForce *= factor;
        c.surfaceStiffness *= factor;
    };
    for (Finger& f : g.fingers) {
        for (Contact& c : f.baseContacts) {
            scaleContact(c);
        }
        for (Joint& j : f.joints) {
            j.stiffness *= factor;
            for (Contact& c : j.link.contacts) {
                scaleContact(c);
            }
        }
        for (std::vector<double>& row : f.jointStiffness) { // version 8: the coupling and the tendons
            for (double& k : row) {
                k *= factor;
            }
        }
        for (Tendon& t : f.tendons) {
            t.stiffness *= factor;
            t.tension *= factor;
        }
    }
    g.load.mass *= factor;
    g.load.externalWrench *= factor;
    return g;
}

} // namespace

TEST(Accuracy, DigitsDoNotDependOnTheScaleOfForcesAndStiffnesses)
{
    // `close --squeeze 1e153` reported "0 significant digits, rounding error up to inf": the
    // estimate squared norms of 1e155 N/m. Scaled by 2^k from 2^-480 (1e-144) to 2^500 (3e150),
    // every example and some random grasps keep their verdict, eigenvalues scaled exactly, and
    // digits within 0.5 of the unscaled ones.
    std::vector<std::pair<std::string, Grasp>> grasps = test::exampleGrasps();
    for (std::uint32_t seed = 1; seed <= 6; ++seed) {
        grasps.emplace_back("random " + std::to_string(seed), test::randomGrasp(seed));
    }
    int compared = 0;
    for (const auto& [name, grasp] : grasps) {
        const Analysis reference = analyze(grasp);
        // Rigid axes enter the compliance form's saddle-point matrix as constraints of unit
        // size beside compliances of 1 / S: that solve, and its estimate, are not scale-free.
        bool rigid = false;
        for (const Finger& f : grasp.fingers) {
            for (const Joint& j : f.joints) {
                for (const Contact& c : j.link.contacts) {
                    rigid = rigid || c.anyRigid();
                }
            }
            for (const Contact& c : f.baseContacts) {
                rigid = rigid || c.anyRigid();
            }
        }
        if (!reference.valid() || rigid) {
            continue;
        }
        for (int k = -480; k <= 500; k += 20) {
            const double factor = std::ldexp(1.0, k);
            const Grasp scaled = scaledLoads(grasp, factor);
            if (!validateLoad(scaled.load).empty()) {
                continue; // a mass past 1e6 kg is refused: that grasp only as far as it goes
            }
            const Analysis a = analyze(scaled);
            ASSERT_EQ(a.verdict, reference.verdict) << name << " times 2^" << k << ": " << a.reason;
            for (int p = 0; p < 3; ++p) {
                if (std::isinf(reference.eigenvalues(p))) { // immobilised
                    EXPECT_EQ(a.eigenvalues(p), reference.eigenvalues(p)) << name << " times 2^" << k;
                    continue;
                }
                EXPECT_NEAR(a.eigenvalues(p) / factor, reference.eigenvalues(p),
                            1e-9 * reference.eigenvalues.head(3 - reference.immobilised).cwiseAbs().maxCoeff())
                    << name << " times 2^" << k;
            }
            EXPECT_NEAR(a.accuracy.digits, reference.accuracy.digits, 0.5) << name << " times 2^" << k;
            EXPECT_NEAR(a.accuracy.lambdaMinDigits, reference.accuracy.lambdaMinDigits, 0.5)
                << name << " times 2^" << k;
            EXPECT_TRUE(std::isfinite(a.accuracy.stiffnessError)) << name << " times 2^" << k;
            ++compared;
        }
    }
    EXPECT_GE(compared, 10 * 40);
}
