// The paper's Section 6 example: eq. (41), Table 1 and Table 2, with the errata of docs/paper-notes.md.

#include "TestGrasps.h"
#include "mechanics/Analysis.h"

#include <gtest/gtest.h>

using namespace prehensile;

namespace {

const Analysis& paperAnalysis()
{
    static const Analysis a = analyze(test::paperExample());
    return a;
}

const Sensitivity& find(const Analysis& a, const std::string& path)
{
    for (const Sensitivity& s : a.sensitivities) {
        if (parameterPath(s) == path) {
            return s;
        }
    }
    throw std::runtime_error("no sensitivity " + path);
}

/// Rounds to the printed number of decimals, as the paper prints them.
double printed(double value, int decimals)
{
    const double scale = std::pow(10.0, decimals);
    return std::round(value * scale) / scale + 0.0; // + 0.0 turns -0 into 0
}

void expectPrinted(const Eigen::Vector3d& v, const Eigen::Vector3d& table, int decimals, const std::string& what)
{
    for (int k = 0; k < 3; ++k) {
        EXPECT_DOUBLE_EQ(printed(v(k), decimals), table(k) + 0.0) << what << " component " << k << " = " << v(k);
    }
}

} // namespace

TEST(StiffnessMatrix, MatchesPaperEq41)
{
    const Analysis& a = paperAnalysis();
    ASSERT_TRUE(a.valid()) << a.reason;
    const Eigen::Matrix3d& h = a.stiffness;
    // The printed digits of eq. (41).
    EXPECT_DOUBLE_EQ(printed(h(0, 0), 1), 620.7);
    EXPECT_DOUBLE_EQ(printed(h(1, 1), 1), 630.1);
    EXPECT_DOUBLE_EQ(printed(h(0, 2), 3), -0.092);
    EXPECT_DOUBLE_EQ(printed(h(2, 0), 3), -0.092);
    EXPECT_DOUBLE_EQ(printed(h(2, 2), 2), 0.01);
    EXPECT_NEAR(h(0, 1), 0.0, 1e-9);
    EXPECT_NEAR(h(1, 2), 0.0, 1e-9);
}

TEST(StiffnessMatrix, MatchesBruteForceValuesOfNotes)
{
    const Eigen::Matrix3d& h = paperAnalysis().stiffness;
    EXPECT_NEAR(h(0, 0), 620.704239, 1e-6 * 620.704239);
    EXPECT_NEAR(h(1, 1), 630.146174, 1e-6 * 630.146174);
    EXPECT_NEAR(h(0, 2), -0.0916309, 1e-6 * 0.0916309);
    EXPECT_NEAR(h(2, 2), 0.0064461, 0.5e-7); // NOTES prints 5 significant digits here
    const Eigen::Vector3d& l = paperAnalysis().eigenvalues;
    EXPECT_NEAR(l(2), 630.146174, 1e-6 * 630.146174);
    EXPECT_NEAR(l(1), 620.704252, 1e-6 * 620.704252);
    EXPECT_NEAR(l(0), 0.0064325, 1e-5 * 0.0064325); // NOTES prints 5 significant digits
}

TEST(Verdict, PaperExampleIsStableAndInEquilibrium)
{
    const Analysis& a = paperAnalysis();
    EXPECT_EQ(a.verdict, Verdict::Stable);
    EXPECT_TRUE(a.stable());
    EXPECT_TRUE(a.inEquilibrium);
    EXPECT_LT(a.wrench.cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Eigen, MatchesPaperTable1)
{
    const Analysis& a = paperAnalysis();
    // Table 1 lists the modes from the largest eigenvalue; ours are ascending.
    EXPECT_DOUBLE_EQ(printed(a.eigenvalues(2), 1), 630.1);
    EXPECT_DOUBLE_EQ(printed(a.eigenvalues(1), 1), 620.7);
    EXPECT_DOUBLE_EQ(printed(a.eigenvalues(0), 4), 0.0064);
    expectPrinted(a.eigenvectors.col(2), {0.0, 1.0, 0.0}, 2, "mode 1");
    expectPrinted(a.eigenvectors.col(1), {1.0, 0.0, 0.0}, 2, "mode 2");
    expectPrinted(a.eigenvectors.col(0), {0.0, 0.0, 1.0}, 2, "mode 3");
    for (int p = 0; p < 3; ++p) {
        EXPECT_NEAR(a.eigenvectors.col(p).norm(), 1.0, 1e-12);
        EXPECT_LT((a.stiffness * a.eigenvectors.col(p) - a.eigenvalues(p) * a.eigenvectors.col(p)).norm(), 1e-9);
    }
}

TEST(Sensitivity, MatchesPaperTable2)
{
    const Analysis& a = paperAnalysis();
    const std::string c1 = "fingers[0].joints[0].contacts[0].";
    const std::string c2 = "fingers[0].joints[1].contacts[0].";
    expectPrinted(find(a, c1 + "kappa_o").direction, {-0.64, -0.64, -0.02}, 2, "b_o11");
    expectPrinted(find(a, c2 + "kappa_o").direction, {0.63, -0.65, -0.02}, 2, "b_o12");
    expectPrinted(find(a, c1 + "kappa_f").direction, {-0.32, -0.32, -0.00}, 2, "b_f11");
    expectPrinted(find(a, c2 + "kappa_f").direction, {0.32, -0.32, -0.00}, 2, "b_f12");
    expectPrinted(find(a, "fingers[0].joints[0].stiffness").direction, {-0.66, -0.27, -0.00}, 2, "b_sa11");
    expectPrinted(find(a, "fingers[0].joints[1].stiffness").direction, {-0.57, -0.47, -0.00}, 2, "b_sa12");
    // Surface stiffnesses: where Table 2 is right it is matched to its decimals...
    // b_sp11y = (0.2537, 0.2558, 0.0026): Table 2's (0.25, 0.25, 0.00) holds to the printed
    // digits if they were truncated rather than rounded.
    EXPECT_LT((find(a, c1 + "surface_stiffness.y").direction - Eigen::Vector3d(0.25, 0.25, 0.0)).cwiseAbs().maxCoeff(),
              0.006);
    expectPrinted(find(a, c1 + "surface_stiffness.zeta").direction, {-0.06, -0.06, -0.00}, 2, "b_sp11z");
    expectPrinted(find(a, c2 + "surface_stiffness.zeta").direction, {0.06, -0.06, 0.00}, 2, "b_sp12z");
    // ...and where eq. (39) misleads it, to the true derivative of docs/paper-notes.md.
    expectPrinted(find(a, c1 + "surface_stiffness.x").direction, {-0.697, 0.711, 0.007}, 3, "b_sp11x");
    expectPrinted(find(a, c2 + "surface_stiffness.x").direction, {-0.689, -0.696, -0.007}, 3, "b_sp12x");
    expectPrinted(find(a, c2 + "surface_stiffness.y").direction, {-0.257, 0.256, 0.003}, 3, "b_sp12y");
    // The curvature effects carry f_x = -2 N (eqs. (34)-(35)).
    EXPECT_DOUBLE_EQ(find(a, c1 + "kappa_o").coefficient, -2.0);
    EXPECT_DOUBLE_EQ(find(a, c1 + "surface_stiffness.x").coefficient, 1.0);
}

TEST(Sensitivity, SecondFingerMirrorsTheFirst)
{
    const Analysis& a = paperAnalysis();
    for (const char* p : {"joints[0].contacts[0].kappa_o", "joints[1].contacts[0].kappa_f", "joints[0].stiffness",
                          "joints[1].contacts[0].surface_stiffness.x"}) {
        const Eigen::Vector3d b1 = find(a, std::string("fingers[0].") + p).direction;
        const Eigen::Vector3d b2 = find(a, std::string("fingers[1].") + p).direction;
        // Mirror about the y axis: (x, y, zeta) -> (-x, y, -zeta), up to the sign of b.
        const Eigen::Vector3d mirrored(-b1.x(), b1.y(), -b1.z());
        EXPECT_LT(std::min((b2 - mirrored).norm(), (b2 + mirrored).norm()), 1e-12) << p;
    }
}

TEST(JointTorques, MatchNotes)
{
    const Analysis& a = paperAnalysis();
    EXPECT_NEAR(a.fingers[0].jointTorques(0), -0.06, 1e-12);
    EXPECT_NEAR(a.fingers[0].jointTorques(1), -0.03, 1e-12);
    EXPECT_NEAR(a.fingers[1].jointTorques(0), 0.06, 1e-12);
    EXPECT_NEAR(a.fingers[1].jointTorques(1), 0.03, 1e-12);
}
