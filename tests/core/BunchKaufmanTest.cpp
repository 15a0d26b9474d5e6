// The symmetric indefinite L D L^T of the compliance form (mechanics/detail/BunchKaufman.h)
// against Eigen's dense answers: the solve against FullPivLU's, the inertia against the
// eigenvalues' signs, the condition estimate against FullPivLU::rcond(), on random symmetric
// matrices and on saddle-point matrices with the zero diagonal block of rigid constraints.

#include "mechanics/detail/BunchKaufman.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <random>

using prehensile::detail::BunchKaufman;

namespace {

constexpr int maxSize = 40;
using Matrix = BunchKaufman<maxSize>::Matrix;

/// A random symmetric matrix of n rows; with constraints > 0, the saddle point [A B^T; B 0] whose
/// last `constraints` rows have a zero diagonal block (rigid axes: no compliance).
Matrix randomSymmetric(std::mt19937& rng, int n, int constraints)
{
    std::uniform_real_distribution<double> entry(-1.0, 1.0);
    std::uniform_int_distribution<int> exponent(-3, 3);
    Matrix a(n, n);
    for (int j = 0; j < n; ++j) {
        for (int i = j; i < n; ++i) {
            a(i, j) = entry(rng) * std::pow(10.0, exponent(rng));
            a(j, i) = a(i, j);
        }
    }
    a.bottomRightCorner(constraints, constraints).setZero();
    return a;
}

TEST(BunchKaufman, SolvesCountsAndEstimatesAsEigenDoes)
{
    std::mt19937 rng(33);
    int compared = 0;
    int saddles = 0;
    int twoByTwo = 0;
    double worstResidual = 0.0;
    double worstRcond = 0.0;
    for (int trial = 0; trial < 400; ++trial) {
        const int n = 1 + trial % 24;
        const int constraints = trial % 3 == 0 ? n / 3 : 0;
        const Matrix a = randomSymmetric(rng, n, constraints);
        const Eigen::SelfAdjointEigenSolver<Matrix> eig(a, Eigen::EigenvaluesOnly);
        const double norm = eig.eigenvalues().cwiseAbs().maxCoeff();
        if (eig.eigenvalues().cwiseAbs().minCoeff() < 1e-8 * norm) {
            continue; // near-singular: no sign to compare
        }
        BunchKaufman<maxSize> ldlt;
        ASSERT_TRUE(ldlt.compute(a)) << "trial " << trial;
        // Sylvester: the signs of D's blocks are the eigenvalues' (exact away from zero).
        EXPECT_EQ(ldlt.negativeEigenvalues(), static_cast<int>((eig.eigenvalues().array() < 0.0).count()))
            << "trial " << trial;
        // The solve is backward stable: its residual is rounding of ||A|| ||x||, well inside
        // 1e-12 at these sizes (n eps times a modest growth of the entries).
        Eigen::Matrix<double, Eigen::Dynamic, 3, 0, maxSize, 3> x(n, 3);
        std::uniform_real_distribution<double> entry(-1.0, 1.0);
        for (int i = 0; i < n; ++i) {
            for (int c = 0; c < 3; ++c) {
                x(i, c) = entry(rng);
            }
        }
        const Eigen::Matrix<double, Eigen::Dynamic, 3, 0, maxSize, 3> b = x;
        ldlt.solveInPlace(x);
        const double residual = (a * x - b).norm() / (a.norm() * x.norm());
        worstResidual = std::max(worstResidual, residual);
        EXPECT_LT(residual, 1e-12) << "trial " << trial;
        // The condition estimate is Hager-Higham's on A^-1, as FullPivLU::rcond() takes it: the
        // same inverse, so the same estimate to rounding (1e-8 relative leaves room for the
        // inverses' rounding, 1e-16 times the condition numbers here, up to 1e8).
        const Eigen::FullPivLU<Matrix> lu(a);
        const double relative = std::abs(ldlt.rcond() - lu.rcond()) / lu.rcond();
        worstRcond = std::max(worstRcond, relative);
        EXPECT_LT(relative, 1e-8) << "trial " << trial << ": " << ldlt.rcond() << " vs " << lu.rcond();
        ++compared;
        saddles += constraints > 0 ? 1 : 0;
        twoByTwo += ldlt.twoByTwoBlocks() > 0 ? 1 : 0;
    }
    std::printf("matrices: %d (%d saddle points, %d with 2 x 2 pivots); worst residual %.2g, worst rcond "
                "difference %.2g\n",
                compared, saddles, twoByTwo, worstResidual, worstRcond);
    EXPECT_GE(compared, 300);
    EXPECT_GE(saddles, 80);
    EXPECT_GE(twoByTwo, 50); // the 2 x 2 pivots, which a zero diagonal needs, are exercised
}

TEST(BunchKaufman, ASingularMatrixIsRefused)
{
    Matrix a = Matrix::Zero(4, 4);
    a(0, 1) = a(1, 0) = 2.0;
    a(2, 2) = 3.0; // row and column 3 zero
    BunchKaufman<maxSize> ldlt;
    EXPECT_FALSE(ldlt.compute(a));
    // [0 1; 1 0] needs a 2 x 2 pivot (no diagonal one): one eigenvalue of each sign.
    Matrix swap = Matrix::Zero(2, 2);
    swap(0, 1) = swap(1, 0) = 1.0;
    ASSERT_TRUE(ldlt.compute(swap));
    EXPECT_EQ(ldlt.negativeEigenvalues(), 1);
    EXPECT_EQ(ldlt.twoByTwoBlocks(), 1);
    EXPECT_DOUBLE_EQ(ldlt.rcond(), 1.0);
}

} // namespace
