// analyzeInto() on one Analysis reused across many designs gives what analyze() gives on each,
// to the last bit and in every field: nothing of an earlier design survives (fingers, problems,
// sensitivities, warnings, rigid directions), whatever the sequence of verdicts.

#include "LimitGrasp.h"
#include "RandomGrasps.h"
#include "TestGrasps.h"
#include "mechanics/Analysis.h"
#include "model/PaperExample.h"

#include <gtest/gtest.h>
#include <random>
#include <string>

using namespace prehensile;

namespace {

using test::forEachContact;

/// Random grasps of every kind analyze() tells apart: sliding, rolling and sticking contacts,
/// rigid axes, bad values, a stiff surface (compliance form) and loads.
Grasp variant(std::uint32_t seed)
{
    Grasp g = seed % 9 == 0 ? test::paperExample() : test::randomGrasp(seed);
    std::mt19937 rng(seed * 2654435761u);
    auto uni = [&rng](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    switch (seed % 6) {
    case 1: // rolling and sticking contacts inside their friction cones
        forEachContact(g, [&](Contact& c) {
            const int pick = std::uniform_int_distribution<int>(0, 2)(rng);
            c.model = pick == 0 ? ContactModel::Sliding : pick == 1 ? ContactModel::Rolling : ContactModel::Sticking;
            c.friction = uni(0.2, 1.5);
            c.tangentialForce = c.model == ContactModel::Sliding ? 0.0 : uni(-0.9, 0.9) * c.friction * c.normalForce;
        });
        break;
    case 2: // a rigid normal axis
        forEachContact(g, [&](Contact& c) {
            c.surfaceStiffness = Eigen::Vector3d(uni(100.0, 1000.0), uni(100.0, 1000.0), uni(1.0, 10.0)).asDiagonal();
            c.rigid = {true, false, false};
        });
        break;
    case 3: // a bad value: degenerate with a problem
        g.fingers.front().joints.empty() ? g.fingers.front().base.x = std::nan("")
                                         : g.fingers.front().joints.front().stiffness = -1.0;
        break;
    case 4: // a very stiff surface: the compliance form decides
        forEachContact(g, [&](Contact& c) { c.surfaceStiffness = Eigen::Vector3d(1e13, 1e13, 1e9).asDiagonal(); });
        break;
    case 5: // weight and an external wrench
        g.load.mass = uni(0.01, 1.0);
        g.load.gravity = Eigen::Vector2d(0.0, -9.81);
        g.load.externalWrench = Eigen::Vector3d(uni(-1.0, 1.0), uni(-1.0, 1.0), uni(-0.01, 0.01));
        break;
    default:
        break;
    }
    return g;
}

void expectSame(const Analysis& fresh, const Analysis& reused, const std::string& where)
{
    SCOPED_TRACE(where);
    EXPECT_EQ(reused.verdict, fresh.verdict);
    EXPECT_EQ(reused.reason, fresh.reason);
    ASSERT_EQ(reused.problems.size(), fresh.problems.size());
    for (std::size_t k = 0; k < fresh.problems.size(); ++k) {
        EXPECT_EQ(reused.problems[k].path, fresh.problems[k].path);
        EXPECT_EQ(reused.problems[k].message, fresh.problems[k].message);
    }
    EXPECT_EQ(reused.wrench, fresh.wrench);
    EXPECT_EQ(reused.stiffness, fresh.stiffness);
    EXPECT_EQ(reused.loadWrench, fresh.loadWrench);
    EXPECT_EQ(reused.loadStiffness, fresh.loadStiffness);
    EXPECT_EQ(reused.eigenvalues, fresh.eigenvalues);
    EXPECT_EQ(reused.eigenvectors, fresh.eigenvectors);
    EXPECT_EQ(reused.immobilised, fresh.immobilised);
    EXPECT_EQ(reused.inEquilibrium, fresh.inEquilibrium);
    EXPECT_EQ(reused.accuracy.stiffnessError, fresh.accuracy.stiffnessError);
    EXPECT_EQ(reused.accuracy.digits, fresh.accuracy.digits);
    EXPECT_EQ(reused.accuracy.lambdaMinDigits, fresh.accuracy.lambdaMinDigits);
    EXPECT_EQ(reused.accuracy.warning, fresh.accuracy.warning);
    ASSERT_EQ(reused.fingers.size(), fresh.fingers.size());
    for (std::size_t i = 0; i < fresh.fingers.size(); ++i) {
        const FingerAnalysis& f = fresh.fingers[i];
        const FingerAnalysis& r = reused.fingers[i];
        EXPECT_EQ(r.wrench, f.wrench) << "finger " << i;
        EXPECT_EQ(r.stiffness, f.stiffness) << "finger " << i;
        EXPECT_EQ(r.q, f.q) << "finger " << i;
        EXPECT_EQ(r.jointTorques, f.jointTorques) << "finger " << i;
        ASSERT_EQ(r.contacts.size(), f.contacts.size()) << "finger " << i;
        for (std::size_t c = 0; c < f.contacts.size(); ++c) {
            EXPECT_EQ(r.contacts[c].finger, f.contacts[c].finger) << "finger " << i << " contact " << c;
            EXPECT_EQ(r.contacts[c].joint, f.contacts[c].joint) << "finger " << i << " contact " << c;
            EXPECT_EQ(r.contacts[c].contact, f.contacts[c].contact) << "finger " << i << " contact " << c;
        }
        EXPECT_EQ(r.normalForceRates, f.normalForceRates) << "finger " << i;
        EXPECT_EQ(r.tangentialForceRates, f.tangentialForceRates) << "finger " << i;
        EXPECT_EQ(r.frictionNeeded, f.frictionNeeded) << "finger " << i;
        EXPECT_EQ(r.internalNegativeModes, f.internalNegativeModes) << "finger " << i;
        EXPECT_EQ(r.complianceForm, f.complianceForm) << "finger " << i;
        EXPECT_EQ(r.immobilised, f.immobilised) << "finger " << i;
    }
    ASSERT_EQ(reused.sensitivities.size(), fresh.sensitivities.size());
    for (std::size_t k = 0; k < fresh.sensitivities.size(); ++k) {
        EXPECT_EQ(parameterPath(reused.sensitivities[k]), parameterPath(fresh.sensitivities[k]));
        EXPECT_EQ(reused.sensitivities[k].coefficient, fresh.sensitivities[k].coefficient);
        EXPECT_EQ(reused.sensitivities[k].direction, fresh.sensitivities[k].direction);
        EXPECT_EQ(reused.sensitivities[k].eigenvalueDerivatives, fresh.sensitivities[k].eigenvalueDerivatives);
    }
}

} // namespace

TEST(AnalyzeInto, ReusedAnalysisEqualsAFreshOneAcrossEveryKindOfDesign)
{
    Analysis reused;
    int verdicts[6] = {0, 0, 0, 0, 0, 0};
    int complianceFingers = 0;
    int rigidGrasps = 0;
    for (bool sensitivities : {true, false}) {
        AnalysisOptions o;
        o.sensitivities = sensitivities;
        for (std::uint32_t seed = 1; seed <= 240; ++seed) {
            const Grasp g = variant(seed);
            const Analysis fresh = analyze(g, o);
            analyzeInto(g, o, reused);
            expectSame(fresh, reused, "seed " + std::to_string(seed) + (sensitivities ? "" : ", no sensitivities"));
            ++verdicts[static_cast<int>(fresh.verdict)];
            rigidGrasps += fresh.immobilised > 0 ? 1 : 0;
            for (const FingerAnalysis& f : fresh.fingers) {
                complianceFingers += f.complianceForm ? 1 : 0;
            }
        }
    }
    // The sequence visits what it means to: valid and degenerate designs, both solve forms and
    // rigid directions, so that a field left over from one kind shows in the next.
    EXPECT_GT(verdicts[static_cast<int>(Verdict::Degenerate)], 40);
    EXPECT_GT(verdicts[static_cast<int>(Verdict::Stable)] + verdicts[static_cast<int>(Verdict::Unstable)] +
                  verdicts[static_cast<int>(Verdict::NotInEquilibrium)],
              200);
    EXPECT_GT(complianceFingers, 40);
    EXPECT_GT(rigidGrasps, 10);
}

// A FingerAnalysis holds its joint torques, contact list and normal force rates in place up to the
// file format's limits (the contact list only its first 8 contacts, the rest on the heap): the
// grasp at every limit (88 contacts and 10 joints per finger) fills them to the top, and a result
// reused between it and the paper example, or copied, is the fresh one to the last bit.
TEST(AnalyzeInto, ResultsAtEveryFileLimitAreHeldWholeAndReusedAcrossSizes)
{
    const Grasp limit = test::limitGrasp();
    const Grasp paper = paperExample();
    AnalysisOptions o;
    const Analysis freshLimit = analyze(limit, o);
    const Analysis freshPaper = analyze(paper, o);
    ASSERT_TRUE(freshLimit.valid()) << freshLimit.reason;
    ASSERT_EQ(freshLimit.fingers.size(), std::size_t{GraspLimits::maxFingers});
    for (const FingerAnalysis& f : freshLimit.fingers) {
        ASSERT_EQ(static_cast<int>(f.contacts.size()), maxFingerContacts);
        EXPECT_EQ(f.normalForceRates.cols(), maxFingerContacts);
        EXPECT_EQ(f.jointTorques.size(), GraspLimits::maxJoints);
        EXPECT_EQ(f.q.cols(), 2 * maxFingerContacts + GraspLimits::maxJoints);
        EXPECT_TRUE(f.normalForceRates.allFinite() && f.jointTorques.allFinite());
        // w's order: the base's contacts, then link by link.
        EXPECT_EQ(f.contacts.front().joint, -1);
        EXPECT_EQ(f.contacts.back().joint, GraspLimits::maxJoints - 1);
        EXPECT_EQ(f.contacts.back().contact, GraspLimits::maxContactsPerLink - 1);
    }
    Analysis reused;
    for (int round = 0; round < 2; ++round) {
        analyzeInto(paper, o, reused);
        expectSame(freshPaper, reused, "paper example, round " + std::to_string(round));
        analyzeInto(limit, o, reused);
        expectSame(freshLimit, reused, "limit grasp, round " + std::to_string(round));
    }
    const Analysis copied = reused; // the contact lists past their 8 in place are copied too
    expectSame(freshLimit, copied, "a copy of the limit grasp's analysis");
    Analysis moved = std::move(reused);
    expectSame(freshLimit, moved, "a moved analysis");
}
