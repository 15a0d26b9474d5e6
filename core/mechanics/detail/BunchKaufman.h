#pragma once

// Internal to core/mechanics: the symmetric indefinite factorisation P A P^T = L D L^T with
// Bunch-Kaufman pivoting (1 x 1 and 2 x 2 blocks in D), for the compliance form's saddle-point
// matrix. Eigen has none (its LDLT pivots on the diagonal only, and a saddle point's zero diagonal
// defeats it); LAPACK's dsytf2 is this algorithm, and dsycon's estimate of the reciprocal
// condition number is the one below. One factorisation gives the solve, the inertia (Sylvester:
// the signs of D's blocks are those of A's eigenvalues) and the 1-norm condition estimate that
// Eigen's FullPivLU::rcond() computes from its own solves.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace prehensile::detail {

template <int MaxSize> class BunchKaufman {
public:
    using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, MaxSize, MaxSize>;
    using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, MaxSize, 1>;

    /// Factors the symmetric a (its lower triangle is read). False where a pivot block is
    /// exactly singular; the factorisation is then of no use.
    bool compute(const Matrix& a)
    {
        const int n = static_cast<int>(a.rows());
        n_ = n;
        f_ = a;
        work0_.resize(n);
        work1_.resize(n);
        pivot_.resize(n);
        block_.resize(n);
        l1Norm_ = 0.0;
        for (int j = 0; j < n; ++j) { // the 1-norm of the symmetric a, from its lower triangle
            double sum = 0.0;
            for (int i = 0; i < n; ++i) {
                sum += std::abs(i >= j ? a(i, j) : a(j, i));
            }
            l1Norm_ = std::max(l1Norm_, sum);
        }
        negative_ = 0;
        const double alpha = (1.0 + std::sqrt(17.0)) / 8.0; // bounds the growth of the entries
        for (int k = 0; k < n;) {
            const double absakk = std::abs(f_(k, k));
            int imax = k;
            double colmax = 0.0;
            for (int i = k + 1; i < n; ++i) {
                if (std::abs(f_(i, k)) > colmax) {
                    colmax = std::abs(f_(i, k));
                    imax = i;
                }
            }
            if (std::max(absakk, colmax) == 0.0) {
                return false; // a zero column: singular
            }
            int kp = k;
            int size = 1;
            if (absakk < alpha * colmax) {
                double rowmax = 0.0; // the largest off-diagonal entry of row imax in the trailing matrix
                for (int j = k; j < imax; ++j) {
                    rowmax = std::max(rowmax, std::abs(f_(imax, j)));
                }
                for (int i = imax + 1; i < n; ++i) {
                    rowmax = std::max(rowmax, std::abs(f_(i, imax)));
                }
                if (absakk >= alpha * colmax * (colmax / rowmax)) {
                    kp = k;
                } else if (std::abs(f_(imax, imax)) >= alpha * rowmax) {
                    kp = imax;
                } else {
                    kp = imax;
                    size = 2;
                }
            }
            const int kk = k + size - 1;
            if (kp != kk) {
                swapSymmetric(kk, kp, k);
            }
            pivot_(k) = kp;
            block_(k) = size;
            if (size == 1) {
                const double d = f_(k, k);
                negative_ += d < 0.0 ? 1 : 0;
                const double r = 1.0 / d;
                for (int j = k + 1; j < n; ++j) {
                    const double ljd = f_(j, k); // (L D)_jk
                    for (int i = j; i < n; ++i) {
                        f_(i, j) -= f_(i, k) * r * ljd;
                    }
                }
                for (int i = k + 1; i < n; ++i) {
                    f_(i, k) *= r;
                }
            } else {
                block_(k + 1) = 0;
                pivot_(k + 1) = kp;
                const double d11 = f_(k, k);
                const double d21 = f_(k + 1, k);
                const double d22 = f_(k + 1, k + 1);
                const double det = d11 * d22 - d21 * d21;
                if (det == 0.0) {
                    return false;
                }
                // One eigenvalue of each sign where det < 0; both of trace's sign where det > 0.
                negative_ += det < 0.0 ? 1 : (d11 + d22 < 0.0 ? 2 : 0);
                for (int j = k + 2; j < n; ++j) { // [l_jk, l_jk+1] = [a_jk, a_jk+1] D^-1
                    const double aj0 = f_(j, k);
                    const double aj1 = f_(j, k + 1);
                    work0_(j) = (d22 * aj0 - d21 * aj1) / det;
                    work1_(j) = (d11 * aj1 - d21 * aj0) / det;
                }
                for (int j = k + 2; j < n; ++j) {
                    const double aj0 = f_(j, k);
                    const double aj1 = f_(j, k + 1);
                    for (int i = j; i < n; ++i) {
                        f_(i, j) -= work0_(i) * aj0 + work1_(i) * aj1;
                    }
                }
                for (int j = k + 2; j < n; ++j) {
                    f_(j, k) = work0_(j);
                    f_(j, k + 1) = work1_(j);
                }
            }
            k += size;
        }
        return true;
    }

    /// The number of negative eigenvalues of the factored matrix.
    int negativeEigenvalues() const { return negative_; }

    /// The number of 2 x 2 blocks in D.
    int twoByTwoBlocks() const { return static_cast<int>((block_.array() == 2).count()); }

    /// Solves A x = b in place: up to three columns together (each by the same steps as alone, so
    /// that its divisions and sums overlap with the others'), more three at a time.
    template <class Block> void solveInPlace(Block& b) const
    {
        for (Eigen::Index c = 0; c < b.cols(); c += 3) {
            const int count = static_cast<int>(std::min<Eigen::Index>(3, b.cols() - c));
            Columns x(n_, count);
            x = b.middleCols(c, count);
            if (count == 3) {
                solveColumns<3>(x);
            } else if (count == 2) {
                solveColumns<2>(x);
            } else {
                solveColumns<1>(x);
            }
            b.middleCols(c, count) = x;
        }
    }

    /// 1 / (||A||_1 ||A^-1||_1), ||A^-1||_1 estimated by Hager's method with Higham's
    /// refinements: the steps of Eigen's rcond_invmatrix_L1_norm_estimate (A^-T = A^-1 here).
    double rcond() const
    {
        const int n = n_;
        if (n == 0) {
            return 1.0;
        }
        // The first vector, constant, and the last, alternating, do not depend on the steps between:
        // solved together.
        Columns first(n, n > 1 ? 2 : 1);
        first.col(0).setConstant(1.0 / n);
        if (n > 1) {
            double alternating = 1.0;
            for (int i = 0; i < n; ++i) {
                first(i, 1) = alternating * (1.0 + static_cast<double>(i) / static_cast<double>(n - 1));
                alternating = -alternating;
            }
            solveColumns<2>(first);
        } else {
            solveColumns<1>(first);
        }
        Vector v = first.col(0);
        double lower = v.template lpNorm<1>();
        if (n > 1) {
            double oldLower = lower;
            Vector sign(n);
            Vector oldSign(n);
            Eigen::Index at = -1;
            Eigen::Index oldAt = -1;
            for (int k = 0; k < 4; ++k) {
                for (int i = 0; i < n; ++i) {
                    sign(i) = v(i) < 0.0 ? -1.0 : 1.0;
                }
                if (k > 0 && sign == oldSign) {
                    break;
                }
                v = sign;
                solveVector(v);
                v.cwiseAbs().maxCoeff(&at);
                if (at == oldAt) {
                    break;
                }
                v = Vector::Unit(n, at);
                solveVector(v);
                lower = v.template lpNorm<1>();
                if (lower <= oldLower) {
                    break;
                }
                oldSign = sign;
                oldAt = at;
                oldLower = lower;
            }
            lower = std::max(lower, 2.0 * first.col(1).template lpNorm<1>() / (3.0 * n));
        }
        if (lower == 0.0 || l1Norm_ == 0.0) {
            return 0.0;
        }
        return (1.0 / lower) / l1Norm_;
    }

private:
    /// Swaps rows and columns p < q of the trailing matrix from column k on (lower triangle).
    void swapSymmetric(int p, int q, int k)
    {
        const int n = n_;
        for (int j = k; j < p; ++j) {
            std::swap(f_(p, j), f_(q, j));
        }
        for (int i = q + 1; i < n; ++i) {
            std::swap(f_(i, p), f_(i, q));
        }
        for (int j = p + 1; j < q; ++j) {
            std::swap(f_(j, p), f_(q, j));
        }
        std::swap(f_(p, p), f_(q, q));
    }

    /// The columns of a block solve: up to three.
    using Columns = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, MaxSize, 3>;

    void solveVector(Vector& x) const
    {
        Columns block(n_, 1);
        block.col(0) = x;
        solveColumns<1>(block);
        x = block.col(0);
    }

    /// x = A^-1 x for the K columns of x: P, L, D, L^T, P^T by the blocks as factored (LAPACK's
    /// dsytrs, lower), each column by the same steps in the same order as alone.
    template <int K> void solveColumns(Columns& x) const
    {
        const int n = n_;
        for (int k = 0; k < n;) {
            const int size = block_(k);
            const int kk = k + size - 1;
            const int kp = pivot_(k);
            if (kp != kk) {
                for (int c = 0; c < K; ++c) {
                    std::swap(x(kk, c), x(kp, c));
                }
            }
            if (size == 1) {
                double xk[K];
                for (int c = 0; c < K; ++c) {
                    xk[c] = x(k, c);
                }
                for (int i = k + 1; i < n; ++i) {
                    const double l = f_(i, k);
                    for (int c = 0; c < K; ++c) {
                        x(i, c) -= l * xk[c];
                    }
                }
                const double d = f_(k, k);
                for (int c = 0; c < K; ++c) {
                    x(k, c) = xk[c] / d;
                }
            } else {
                double xk0[K];
                double xk1[K];
                for (int c = 0; c < K; ++c) {
                    xk0[c] = x(k, c);
                    xk1[c] = x(k + 1, c);
                }
                for (int i = k + 2; i < n; ++i) {
                    const double l0 = f_(i, k);
                    const double l1 = f_(i, k + 1);
                    for (int c = 0; c < K; ++c) {
                        x(i, c) -= l0 * xk0[c] + l1 * xk1[c];
                    }
                }
                const double d11 = f_(k, k);
                const double d21 = f_(k + 1, k);
                const double d22 = f_(k + 1, k + 1);
                const double det = d11 * d22 - d21 * d21;
                for (int c = 0; c < K; ++c) {
                    const double x0 = x(k, c);
                    const double x1 = x(k + 1, c);
                    x(k, c) = (d22 * x0 - d21 * x1) / det;
                    x(k + 1, c) = (d11 * x1 - d21 * x0) / det;
                }
            }
            k += size;
        }
        for (int k = n - 1; k >= 0;) {
            const int size = block_(k) == 0 ? 2 : 1;
            const int first = k - size + 1; // the block's first column
            for (int col = first; col <= k; ++col) {
                double s[K];
                for (int c = 0; c < K; ++c) {
                    s[c] = 0.0;
                }
                for (int i = k + 1; i < n; ++i) {
                    const double l = f_(i, col);
                    for (int c = 0; c < K; ++c) {
                        s[c] += l * x(i, c);
                    }
                }
                for (int c = 0; c < K; ++c) {
                    x(col, c) -= s[c];
                }
            }
            const int kp = pivot_(first);
            if (kp != k) {
                for (int c = 0; c < K; ++c) {
                    std::swap(x(k, c), x(kp, c));
                }
            }
            k -= size;
        }
    }

    using Indices = Eigen::Matrix<int, Eigen::Dynamic, 1, 0, MaxSize, 1>;

    int n_ = 0;
    int negative_ = 0;
    double l1Norm_ = 0.0;
    Matrix f_;
    mutable Vector work0_;
    Vector work1_;
    Indices pivot_;
    Indices block_; ///< 1 or 2 at a block's first column, 0 at a 2 x 2's second
};

} // namespace prehensile::detail
