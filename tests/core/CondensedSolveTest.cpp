// The solve of a finger whose contacts all slide (each contact's alphas condensed on their own,
// then the joints' block) on fingers up to the file format's 10 joints, against the explicit
// energy's finite differences and against the compliance form, which shares none of its
// elimination; and the fixed-size 3 x 3 eigensolver against Eigen's.

#include "EnergyOracle.h"
#include "RandomGrasps.h"
#include "mechanics/Analysis.h"
#include "mechanics/SymmetricEigen3.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <random>

using namespace prehensile;

namespace {

double maxAbs(const Eigen::MatrixXd& m)
{
    return m.size() == 0 ? 0.0 : m.cwiseAbs().maxCoeff();
}

/// Random grasps of long fingers: up to 10 joints, prismatic and revolute, bare links, links with
/// two contacts and palm contacts (RandomGrasps.h), every contact sliding.
Grasp longFingerGrasp(std::uint32_t seed)
{
    test::RandomGraspSpec spec;
    spec.maxFingers = 2;
    spec.maxJoints = GraspLimits::maxJoints;
    return test::randomGrasp(seed, spec);
}

} // namespace

TEST(CondensedSolve, MatchesTheEnergyOracleOnFingersOfUpToTenJoints)
{
    int longest = 0;
    int checked = 0;
    double worstH = 0.0;
    double worstQ = 0.0;
    // The stiffness form throughout (Automatic takes the compliance form for some long fingers,
    // where the stiffness form keeps fewer than 10 digits).
    AnalysisOptions stiffness;
    stiffness.form = SolveForm::Stiffness;
    for (std::uint32_t seed = 1; seed <= 40; ++seed) {
        const Grasp g = longFingerGrasp(seed);
        const Analysis a = analyze(g, stiffness);
        ASSERT_TRUE(a.valid()) << "seed " << seed << ": " << a.reason;
        Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
        for (std::size_t i = 0; i < g.fingers.size(); ++i) {
            longest = std::max(longest, static_cast<int>(g.fingers[i].joints.size()));
            const test::OracleFinger o = test::oracleFinger(g, static_cast<int>(i));
            h += o.h;
            const FingerAnalysis& fa = a.fingers[i];
            EXPECT_FALSE(fa.complianceForm) << "seed " << seed;
            if (fa.q.size() > 0) {
                // As the random-grasp oracle test: Q_i multiplies by U_ww^-1, which amplifies the
                // finite differences' error (about 1e-8 of the energy's scale) by its condition.
                const double eq = maxAbs(fa.q - o.q) / std::max(1.0, maxAbs(o.q));
                worstQ = std::max(worstQ, eq);
                EXPECT_LE(eq, 1e-5) << "seed " << seed << " finger " << i;
            }
        }
        const double scale = maxAbs(a.stiffness);
        const double eh = maxAbs(a.stiffness - h) / scale;
        worstH = std::max(worstH, eh);
        // Central second differences at 3e-5: truncation about 1e-9 and rounding about 1e-7 of the
        // energy's scale, the random-grasp oracle test's bound.
        EXPECT_LE(eh, 1e-6) << "seed " << seed << "\nanalytic\n" << a.stiffness << "\noracle\n" << h;
        ++checked;
    }
    std::printf("long fingers: %d grasps (up to %d joints), worst relative error H %.3g, Q %.3g\n", checked, longest,
                worstH, worstQ);
    EXPECT_EQ(longest, GraspLimits::maxJoints);
}

TEST(CondensedSolve, AgreesWithTheComplianceFormToTheDigitsEitherKeeps)
{
    AnalysisOptions stiffness;
    stiffness.form = SolveForm::Stiffness;
    AnalysisOptions compliance;
    compliance.form = SolveForm::Compliance;
    double worst = 0.0;
    for (std::uint32_t seed = 100; seed < 300; ++seed) {
        const Grasp g = longFingerGrasp(seed);
        const Analysis a = analyze(g, stiffness);
        const Analysis b = analyze(g, compliance);
        ASSERT_TRUE(a.valid() && b.valid()) << "seed " << seed << ": " << a.reason << " / " << b.reason;
        // Each form's own rounding bound, with a factor 10 of slack (as StiffSurfaceTest).
        const double bound =
            10.0 * (a.accuracy.stiffnessError + b.accuracy.stiffnessError) + 1e-13 * maxAbs(a.stiffness);
        const double dh = maxAbs(a.stiffness - b.stiffness);
        worst = std::max(worst, dh / maxAbs(a.stiffness));
        EXPECT_LE(dh, bound) << "seed " << seed;
        for (std::size_t i = 0; i < a.fingers.size(); ++i) {
            const FingerAnalysis& fa = a.fingers[i];
            const FingerAnalysis& fb = b.fingers[i];
            EXPECT_EQ(fa.internalNegativeModes, fb.internalNegativeModes) << "seed " << seed;
            if (fa.q.size() > 0) {
                // Q_i = -(U_ww^-1 U_w eps)^T in the two eliminations: to a few digits short of
                // kappa(U_ww) eps (the random fingers' conditions reach about 1e8).
                EXPECT_LE(maxAbs(fa.q - fb.q), 1e-7 * std::max(1.0, maxAbs(fa.q))) << "seed " << seed;
                EXPECT_LE(maxAbs(fa.normalForceRates - fb.normalForceRates),
                          1e-7 * std::max(1.0, maxAbs(fa.normalForceRates)))
                    << "seed " << seed;
            }
        }
    }
    std::printf("long fingers: worst relative difference of H between the forms %.3g\n", worst);
}

namespace {

/// ||m||_F without overflow near the largest doubles: scaled by its largest entry first (Eigen's
/// stableNorm asserts on a fixed-size matrix in a build with assertions).
double scaledNorm(const Eigen::Matrix3d& m)
{
    const double largest = m.cwiseAbs().maxCoeff();
    return largest > 0.0 ? largest * (m / largest).norm() : 0.0;
}

/// ||A V - V diag(lambda)||_F, ||V^T V - I||_F, relative to ||A||_F where it is not zero.
void expectEigenDecomposition(const Eigen::Matrix3d& a, const Eigen::Vector3d& values, const Eigen::Matrix3d& vectors,
                              const char* what)
{
    // Backward stability: the decomposition is exact for A + E, ||E|| a small multiple of
    // n eps ||A|| (Householder, two to a few QR steps of Givens rotations); 20 eps ||A||_F.
    constexpr double eps = std::numeric_limits<double>::epsilon();
    const double norm = scaledNorm(a);
    const Eigen::Matrix3d residual = a * vectors - vectors * values.asDiagonal();
    EXPECT_LE(scaledNorm(residual), 20.0 * eps * norm) << what << "\n" << a;
    EXPECT_LE((vectors.transpose() * vectors - Eigen::Matrix3d::Identity()).norm(), 20.0 * eps) << what << "\n" << a;
    EXPECT_LE(values(0), values(1)) << what;
    EXPECT_LE(values(1), values(2)) << what;
    // Each eigenvalue as Eigen's SelfAdjointEigenSolver has it, to the same rounding (Weyl: both
    // are within ||E|| of the exact ones).
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(a);
    EXPECT_LE((values - eig.eigenvalues()).cwiseAbs().maxCoeff(), 40.0 * eps * norm) << what << "\n" << a;
}

} // namespace

TEST(SymmetricEigen3, DecomposesRandomGradedAndDegenerateMatricesAsEigenDoes)
{
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const char* kinds[] = {"symmetric",   "positive semi-definite", "diagonal",  "rank one", "nearly a multiple of I",
                           "graded 1e12", "scaled 1e+-150",         "paper-like"};
    for (int t = 0; t < 80000; ++t) {
        Eigen::Matrix3d r;
        for (int i = 0; i < 9; ++i) {
            r(i) = u(rng);
        }
        Eigen::Matrix3d a = r + r.transpose();
        const int kind = t % 8;
        switch (kind) {
        case 1:
            a = r * r.transpose();
            break;
        case 2:
            a = Eigen::Vector3d(u(rng), u(rng), u(rng)).asDiagonal();
            break;
        case 3:
            a = r.col(0) * r.col(0).transpose();
            break;
        case 4:
            a = u(rng) * Eigen::Matrix3d::Identity();
            a(0, 1) = a(1, 0) = 1e-17 * u(rng);
            break;
        case 5: {
            const Eigen::Matrix3d q =
                Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
            a = q * Eigen::Vector3d(1e6 * u(rng), u(rng), 1e-6 * u(rng)).asDiagonal() * q.transpose();
            a = 0.5 * (a + a.transpose()).eval();
            break;
        }
        case 6:
            a *= std::pow(10.0, 150.0 * u(rng));
            break;
        case 7: // two close eigenvalues and a small one, weakly coupled: H^fs of the paper example's kind
        {
            Eigen::Matrix3d upper;
            upper << 620.7, 1e-15 * u(rng), 0.09 * u(rng), 0.0, 630.1 + u(rng), 5e-15 * u(rng), 0.0, 0.0, 0.0064;
            a = upper.selfadjointView<Eigen::Upper>();
            break;
        }
        default:
            break;
        }
        Eigen::Vector3d values;
        Eigen::Matrix3d vectors;
        ASSERT_TRUE(symmetricEigen3(a, values, vectors)) << kinds[kind];
        expectEigenDecomposition(a, values, vectors, kinds[kind]);
    }
}

TEST(SymmetricEigen3, HandlesZeroSubnormalHugeAndNonFiniteMatrices)
{
    Eigen::Vector3d values;
    Eigen::Matrix3d vectors;
    ASSERT_TRUE(symmetricEigen3(Eigen::Matrix3d::Zero(), values, vectors));
    EXPECT_EQ(values, Eigen::Vector3d::Zero());
    EXPECT_EQ(vectors, Eigen::Matrix3d::Identity());

    // Subnormal entries (no exact power-of-two scale): Eigen's own solver, its answer exactly.
    Eigen::Matrix3d tiny;
    tiny << 3e-310, 1e-310, 0.0, 1e-310, 2e-310, 5e-311, 0.0, 5e-311, 1e-310;
    ASSERT_TRUE(symmetricEigen3(tiny, values, vectors));
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> tinyEig(tiny);
    EXPECT_EQ(values, tinyEig.eigenvalues());

    // Near overflow: scaled by a power of two, nothing overflows on the way.
    Eigen::Matrix3d huge;
    huge << 1e307, -4e306, 2e306, -4e306, 8e306, 1e306, 2e306, 1e306, 3e306;
    ASSERT_TRUE(symmetricEigen3(huge, values, vectors));
    EXPECT_TRUE(values.allFinite());
    expectEigenDecomposition(huge, values, vectors, "near overflow");

    // inf and NaN: as Eigen's solver has them (not finite), without a hang.
    Eigen::Matrix3d bad = Eigen::Matrix3d::Identity();
    bad(1, 1) = std::numeric_limits<double>::infinity();
    symmetricEigen3(bad, values, vectors);
    EXPECT_FALSE(values.allFinite() && vectors.allFinite());
    bad(1, 1) = std::numeric_limits<double>::quiet_NaN();
    symmetricEigen3(bad, values, vectors);
    EXPECT_FALSE(values.allFinite() && vectors.allFinite());
}
