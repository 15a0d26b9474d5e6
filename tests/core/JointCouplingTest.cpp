// Coupled joint stiffness and tendons (fingers[i].joint_stiffness, fingers[i].tendons, version 8):
// H^fs and G^fs against the explicit energy, a tendon against the joint_stiffness it equals, the
// stiffness and compliance forms against each other, the refusals in words, and the file keys.

#include "model/JointCoupling.h"
#include "EnergyOracle.h"
#include "RandomGrasps.h"
#include "TestGrasps.h"
#include "io/ProjectFile.h"
#include "mechanics/Analysis.h"

#include <gtest/gtest.h>
#include <random>

using namespace prehensile;

namespace {

/// A random coupling for every finger of g: a joint_stiffness D^1/2 (M - 0.3 I) D^1/2 with M = B B^T / 2
/// (D = diag(s_a): each joint's units; K_q = D^1/2 (0.7 I + M) D^1/2 stays positive definite while
/// the diagonal may drop below s_a) on some fingers, and 0 to 2 tendons (stiffness 0 on some) on others.
void addRandomCoupling(Grasp& g, std::uint32_t seed)
{
    std::mt19937 rng(seed * 7919u + 17u);
    auto uni = [&rng](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    auto pick = [&rng](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
    for (Finger& f : g.fingers) {
        const int n = static_cast<int>(f.joints.size());
        if (n == 0) {
            continue;
        }
        const int kind = pick(0, 3); // 0: none, 1: joint_stiffness, 2: tendons, 3: both
        if (kind == 1 || kind == 3) {
            Eigen::MatrixXd b(n, n);
            for (int e = 0; e < n * n; ++e) {
                b(e / n, e % n) = uni(-1.0, 1.0);
            }
            const Eigen::MatrixXd m = 0.5 * b * b.transpose() - 0.3 * Eigen::MatrixXd::Identity(n, n);
            f.jointStiffness.assign(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(n)));
            for (int r = 0; r < n; ++r) {
                for (int c = r; c < n; ++c) {
                    const double v = std::sqrt(f.joints[static_cast<std::size_t>(r)].stiffness *
                                               f.joints[static_cast<std::size_t>(c)].stiffness) *
                                     m(r, c);
                    f.jointStiffness[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = v;
                    f.jointStiffness[static_cast<std::size_t>(c)][static_cast<std::size_t>(r)] = v;
                }
            }
        }
        if (kind >= 2) {
            const int tendons = pick(1, 2);
            for (int t = 0; t < tendons; ++t) {
                Tendon tendon;
                for (const Joint& j : f.joints) {
                    tendon.radii.push_back(j.type == JointType::Revolute ? uni(-0.015, 0.015) : uni(-1.0, 1.0));
                }
                tendon.stiffness = pick(0, 3) == 0 ? 0.0 : uni(10.0, 5e4);
                tendon.tension = uni(0.0, 20.0);
                f.tendons.push_back(tendon);
            }
        }
    }
}

double relativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double scale)
{
    return (a - b).cwiseAbs().maxCoeff() / scale;
}

/// The paper example with a tendon of k_t and r on finger 0.
Grasp paperWithTendon(double stiffness, const std::vector<double>& radii)
{
    Grasp g = test::paperExample();
    g.fingers[0].tendons.push_back({radii, stiffness, 3.0});
    return g;
}

} // namespace

// H^fs, G^fs and Q_i with coupled joints against central differences of the explicit energy
// (Energy.h: 1/2 beta^T K_c beta beside the joints' own springs). 1e-6 relative on H^fs: the
// oracle's Richardson-extrapolated differences keep about 8 digits of U_zz (step 3e-5, error
// O(h^4) ~ 1e-18 against round-off ~ 1e-16 / h^2 ~ 1e-7 relative), as in StiffnessOracleTest.
TEST(JointCoupling, StiffnessMatchesEnergyOracleOnRandomCoupledGrasps)
{
    constexpr int grasps = 200;
    int coupled = 0;
    int tendons = 0;
    double worstH = 0.0;
    for (int seed = 1; seed <= grasps; ++seed) {
        Grasp g = test::randomGrasp(static_cast<std::uint32_t>(seed));
        addRandomCoupling(g, static_cast<std::uint32_t>(seed));
        for (const Finger& f : g.fingers) {
            coupled += !f.jointStiffness.empty();
            tendons += static_cast<int>(f.tendons.size());
        }
        const Analysis a = analyze(g);
        ASSERT_TRUE(a.valid()) << "seed " << seed << ": " << a.reason;
        Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
        Eigen::Vector3d wrench = Eigen::Vector3d::Zero();
        for (std::size_t i = 0; i < g.fingers.size(); ++i) {
            const test::OracleFinger o = test::oracleFinger(g, static_cast<int>(i));
            h += o.h;
            wrench += o.gradient.head<3>();
            const double forceScale = o.gradient.head<3>().cwiseAbs().maxCoeff() + 1.0;
            // the coupling carries no pre-torque: dU/dbeta = 0 still (eq. (27))
            EXPECT_LE(o.gradient.tail(o.gradient.size() - 3).cwiseAbs().maxCoeff(), 1e-7 * forceScale)
                << "seed " << seed << " finger " << i;
            const FingerAnalysis& fa = a.fingers[i];
            if (fa.q.size() > 0) {
                EXPECT_LE(relativeError(fa.q, o.q, std::max(1.0, o.q.cwiseAbs().maxCoeff())), 1e-5)
                    << "seed " << seed << " finger " << i;
            }
        }
        const double eh = relativeError(a.stiffness, h, a.stiffness.cwiseAbs().maxCoeff());
        worstH = std::max(worstH, eh);
        EXPECT_LE(eh, 1e-6) << "seed " << seed << "\nanalytic\n" << a.stiffness << "\noracle\n" << h;
        EXPECT_LE(relativeError(a.wrench, wrench, wrench.cwiseAbs().maxCoeff() + 1.0), 1e-8) << "seed " << seed;
    }
    std::printf("coupled grasps: %d, fingers with joint_stiffness %d, tendons %d, worst relative error H %.3g\n",
                grasps, coupled, tendons, worstH);
    EXPECT_GT(coupled, 100);
    EXPECT_GT(tendons, 100);
}

// The fast condensed path (every contact slides, Stiffness form) and the compliance form add the
// coupling each their own way; they agree to rounding (1e-11 relative: both backward stable, the
// condition numbers of these U_ww stay below ~1e4).
TEST(JointCoupling, StiffnessAndComplianceFormsAgree)
{
    for (int seed = 1; seed <= 100; ++seed) {
        Grasp g = test::randomGrasp(static_cast<std::uint32_t>(seed));
        addRandomCoupling(g, static_cast<std::uint32_t>(seed));
        AnalysisOptions stiffness;
        stiffness.form = SolveForm::Stiffness;
        AnalysisOptions compliance;
        compliance.form = SolveForm::Compliance;
        const Analysis a = analyze(g, stiffness);
        const Analysis b = analyze(g, compliance);
        ASSERT_TRUE(a.valid() && b.valid()) << "seed " << seed;
        EXPECT_LE(relativeError(a.stiffness, b.stiffness, a.stiffness.cwiseAbs().maxCoeff()), 1e-9) << "seed " << seed;
    }
}

// The acceptance: a tendon of k_t and r gives exactly the H^fs of joint_stiffness = k_t r r^T
// (the same products in the same order: bit for bit), and differs from the bare finger's.
TEST(JointCoupling, TendonEqualsJointStiffnessOfItsOuterProduct)
{
    const std::vector<double> r = {0.012, -0.007};
    const double kt = 2.5e4;
    const Grasp tendon = paperWithTendon(kt, r);
    Grasp matrix = test::paperExample();
    matrix.fingers[0].jointStiffness = {{kt * r[0] * r[0], kt * r[0] * r[1]}, {kt * r[0] * r[1], kt * r[1] * r[1]}};
    const Analysis a = analyze(tendon);
    const Analysis b = analyze(matrix);
    const Analysis bare = analyze(test::paperExample());
    ASSERT_TRUE(a.valid() && b.valid()) << a.reason << " / " << b.reason;
    for (int e = 0; e < 9; ++e) {
        EXPECT_EQ(a.stiffness(e / 3, e % 3), b.stiffness(e / 3, e % 3)) << "entry " << e;
    }
    EXPECT_EQ(a.wrench, b.wrench);
    EXPECT_GT((a.stiffness - bare.stiffness).cwiseAbs().maxCoeff(), 1e-4 * bare.stiffness.cwiseAbs().maxCoeff());
    // A force-controlled tendon (k_t = 0) holds its tension whatever the joints do: no stiffness.
    const Analysis force = analyze(paperWithTendon(0.0, r));
    EXPECT_EQ(force.stiffness, bare.stiffness);
}

// Closed form: one revolute joint of stiffness s with a tendon of k_t and r is a joint of stiffness
// s + k_t r^2 (the same analysis to rounding, 1e-13 relative).
TEST(JointCoupling, TendonOnOneJointAddsKtRSquared)
{
    Grasp g = test::paperExample();
    const double r0 = 0.01;
    const double kt = 3e4;
    Grasp stiffer = g;
    stiffer.fingers[0].joints[0].stiffness += kt * r0 * r0;
    g.fingers[0].tendons.push_back({{r0, 0.0}, kt, 1.0});
    const Analysis a = analyze(g);
    const Analysis b = analyze(stiffer);
    ASSERT_TRUE(a.valid() && b.valid());
    EXPECT_LE(relativeError(a.stiffness, b.stiffness, b.stiffness.cwiseAbs().maxCoeff()), 1e-13);
}

TEST(JointCoupling, IndefiniteSumIsRefusedNamingTheDirection)
{
    Grasp g = test::paperExample(); // s_a = 10 Nm/rad on every joint
    g.fingers[1].jointStiffness = {{0.0, 15.0}, {15.0, 0.0}};
    const std::vector<GraspProblem> problems = validateGrasp(g);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].path, "fingers[1].joint_stiffness");
    // K_q = [10 15; 15 10]: eigenvalue -5 along (1, -1)
    EXPECT_NE(problems[0].message.find("eigenvalue -5 Nm/rad along the joint direction (1, -1)"), std::string::npos)
        << problems[0].message;
    const Analysis a = analyze(g);
    EXPECT_EQ(a.verdict, Verdict::Degenerate);
    // Semidefinite is accepted: [10 10; 10 10] is singular, not negative.
    g.fingers[1].jointStiffness = {{0.0, 10.0}, {10.0, 0.0}};
    EXPECT_TRUE(validateGrasp(g).empty());
}

TEST(JointCoupling, BadShapesAndValuesAreRefusedInWords)
{
    const auto first = [](const Grasp& g) {
        const std::vector<GraspProblem> p = validateGrasp(g);
        return p.empty() ? std::string() : p.front().message;
    };
    Grasp g = test::paperExample();
    g.fingers[0].jointStiffness = {{1.0, 0.5}};
    EXPECT_EQ(first(g), "fingers[0].joint_stiffness: expected 2 rows (one per joint of the finger), got 1");
    g.fingers[0].jointStiffness = {{1.0, 0.5}, {0.25, 1.0}};
    EXPECT_EQ(first(g), "fingers[0].joint_stiffness[0][1]: the coupled joint stiffness must be symmetric, got 0.5 "
                        "here and 0.25 at [1][0]");
    g.fingers[0].jointStiffness = {{1.0, 0.5}, {0.5}};
    EXPECT_EQ(first(g), "fingers[0].joint_stiffness[1]: expected 2 numbers (one per joint of the finger), got 1");
    g = test::paperExample();
    g.fingers[0].tendons.push_back({{0.01}, 100.0, 1.0});
    EXPECT_EQ(first(g), "fingers[0].tendons[0].radii: expected 2 radii (one per joint of the finger), got 1");
    g.fingers[0].tendons[0] = {{0.01, 0.01}, -1.0, 1.0};
    EXPECT_EQ(first(g), "fingers[0].tendons[0].stiffness: expected a number >= 0 N/m (0: a force-controlled motor), "
                        "got -1");
    g.fingers[0].tendons[0] = {{0.01, 0.01}, 1.0, -2.0};
    EXPECT_EQ(first(g), "fingers[0].tendons[0].tension: expected a number >= 0 N (a tendon pulls), got -2");
}

TEST(JointCoupling, FileKeysRoundTripAndAreOptional)
{
    Grasp g = paperWithTendon(2e4, {0.01, 0.008});
    g.fingers[1].jointStiffness = {{2.0, -0.5}, {-0.5, 1.0}};
    const std::string text = serializeProject(g);
    EXPECT_NE(text.find("\"version\": " + std::to_string(projectFormatVersion)), std::string::npos);
    EXPECT_NE(text.find("\"joint_stiffness\""), std::string::npos);
    EXPECT_NE(text.find("\"tendons\""), std::string::npos);
    const LoadResult back = parseProject(text);
    ASSERT_TRUE(back.grasp) << back.error.message;
    EXPECT_EQ(*back.grasp, g);
    // Without them nothing is written: a file reads as before.
    const std::string plain = serializeProject(test::paperExample());
    EXPECT_EQ(plain.find("joint_stiffness"), std::string::npos);
    EXPECT_EQ(plain.find("tendons"), std::string::npos);
    // An indefinite coupling in a file is refused at the field.
    std::string bad = text;
    const std::size_t at = bad.find("-0.5");
    ASSERT_NE(at, std::string::npos);
    bad.replace(at, 4, "-9.5");
    const LoadResult refused = parseProject(bad);
    EXPECT_FALSE(refused.grasp);
    EXPECT_EQ(refused.error.path, "fingers[1].joint_stiffness[0][1]") << refused.error.message;
    // A rigid tendon is not supported yet: refused in words, not misread.
    std::string rigid = text;
    rigid.replace(rigid.find("\"stiffness\": 20000.0"), 20, "\"stiffness\": \"rigid\"");
    const LoadResult noRigid = parseProject(rigid);
    EXPECT_FALSE(noRigid.grasp);
    EXPECT_EQ(noRigid.error.path, "fingers[0].tendons[0].stiffness") << noRigid.error.message;
}

namespace {

Eigen::Matrix3d stiffnessWith(Grasp g, const Sensitivity& s, double delta)
{
    Finger& f = g.fingers[static_cast<std::size_t>(s.finger)];
    if (s.kind == ParameterKind::TendonStiffness) {
        f.tendons[static_cast<std::size_t>(s.index)].stiffness += delta;
    } else {
        const auto a = static_cast<std::size_t>(s.joint);
        const auto b = static_cast<std::size_t>(s.index);
        f.jointStiffness[a][b] += delta;
        if (a != b) {
            f.jointStiffness[b][a] += delta; // the entry and its mirror: the matrix stays symmetric
        }
    }
    AnalysisOptions o;
    o.sensitivities = false;
    return analyze(g, o).stiffness;
}

} // namespace

// Every joint_stiffness entry's and tendon stiffness's dH^fs/dp (eq. (37) generalised) against a
// Richardson-extrapolated central difference of the analytic H^fs, and d lambda_p / dp against the
// eigenvalues' difference. 1e-6 relative: the steps (1e-4 of the joint stiffness scale) leave
// O(h^4) ~ 1e-16 truncation and ~1e-16 / 1e-4 = 1e-12 round-off; the margin covers H's spread.
TEST(JointCoupling, SensitivitiesMatchCentralDifferences)
{
    int checked = 0;
    int paired = 0;
    double worst = 0.0;
    for (int seed = 1; seed <= 200; ++seed) {
        Grasp g = test::randomGrasp(static_cast<std::uint32_t>(seed));
        addRandomCoupling(g, static_cast<std::uint32_t>(seed));
        const Analysis a = analyze(g);
        ASSERT_TRUE(a.valid()) << "seed " << seed << ": " << a.reason;
        const double scale = a.stiffness.cwiseAbs().maxCoeff();
        for (const Sensitivity& s : a.sensitivities) {
            if (s.kind != ParameterKind::JointCoupling && s.kind != ParameterKind::TendonStiffness) {
                continue;
            }
            const Finger& f = g.fingers[static_cast<std::size_t>(s.finger)];
            // the parameter's scale: sqrt(K_aa K_bb) of the entry's joints, or the tendon's own k_t
            // (a force-controlled tendon, k_t = 0, has no central difference: k_t < 0 is refused)
            const Eigen::MatrixXd kq = jointStiffnessMatrix(f);
            double size = 0.0;
            if (s.kind == ParameterKind::TendonStiffness) {
                size = f.tendons[static_cast<std::size_t>(s.index)].stiffness;
                if (size == 0.0) {
                    continue;
                }
            } else {
                size = std::sqrt(kq(s.joint, s.joint) * kq(s.index, s.index));
            }
            const double h = 1e-4 * size;
            const auto diff = [&](double step) {
                return Eigen::Matrix3d((stiffnessWith(g, s, step) - stiffnessWith(g, s, -step)) / (2.0 * step));
            };
            const Eigen::Matrix3d fd = (4.0 * diff(h / 2.0) - diff(h)) / 3.0;
            const double e = (fd - s.stiffnessDerivative()).cwiseAbs().maxCoeff() * size / scale;
            worst = std::max(worst, e);
            EXPECT_LE(e, 1e-6) << "seed " << seed << " " << parameterPath(s) << "\nanalytic\n"
                               << s.stiffnessDerivative() << "\ndifference\n"
                               << fd;
            for (int p = 0; p < 3; ++p) {
                EXPECT_NEAR(s.eigenvalueDerivatives(p), a.eigenvectors.col(p).dot(fd * a.eigenvectors.col(p)),
                            1e-6 * scale / size)
                    << "seed " << seed << " " << parameterPath(s) << " eigenvalue " << p;
            }
            ++checked;
            paired += s.paired();
        }
    }
    std::printf("coupling sensitivities checked: %d (%d off-diagonal), worst relative error %.3g\n", checked, paired,
                worst);
    EXPECT_GT(checked, 300);
    EXPECT_GT(paired, 100);
}

TEST(JointCoupling, SensitivityPathsAndUnits)
{
    Grasp g = paperWithTendon(1e4, {0.01, 0.01});
    g.fingers[1].jointStiffness = {{1.0, 0.5}, {0.5, 1.0}};
    const Analysis a = analyze(g);
    ASSERT_TRUE(a.valid()) << a.reason;
    std::vector<std::string> paths;
    for (const Sensitivity& s : a.sensitivities) {
        if (s.kind == ParameterKind::JointCoupling || s.kind == ParameterKind::TendonStiffness) {
            paths.push_back(parameterPath(s) + " " + parameterUnit(s, g));
        }
    }
    const std::vector<std::string> expected = {
        "fingers[0].tendons[0].stiffness N/m", "fingers[1].joint_stiffness[0][0] Nm/rad",
        "fingers[1].joint_stiffness[0][1] Nm/rad", "fingers[1].joint_stiffness[1][1] Nm/rad"};
    EXPECT_EQ(paths, expected);
}
