// The stiffness form's general solve of a finger, eqs. (30)-(31): the Cholesky factor and its
// triangular solves written out at small sizes (bit for bit Eigen's steps), the products with the
// free-coordinate basis T, and the Schur complement with its LDLT fallback.

#include "mechanics/detail/FingerSolve.h"

#include <Eigen/Cholesky>
#include <algorithm>

namespace prehensile::detail {

namespace {

/// The lower Cholesky factor L L^T = A of the leading n x n of a, in place (the lower triangle;
/// the upper is left as it was), by the same column steps as Eigen's unblocked LLT: false at a
/// pivot <= 0 (not positive definite).
template <class Matrix> bool choleskyInPlace(Matrix& a, int n)
{
    for (int k = 0; k < n; ++k) {
        double sum = 0.0;
        for (int j = 0; j < k; ++j) {
            sum += a(k, j) * a(k, j);
        }
        double x = a(k, k);
        if (k > 0) {
            x -= sum;
        }
        if (x <= 0.0) {
            return false;
        }
        x = std::sqrt(x);
        a(k, k) = x;
        for (int i = k + 1; i < n; ++i) {
            double dot = 0.0;
            for (int j = 0; j < k; ++j) {
                dot += a(i, j) * a(k, j);
            }
            a(i, k) = (a(i, k) - dot) / x;
        }
    }
    return true;
}

/// The sum of term(0) ... term(k - 1), k >= 1, in the order of Eigen's vectorised reduction of a
/// dynamic-size expression (SSE2: packets of two, two accumulators, the odd one last), so that the
/// written-out solve below adds in the same order as Eigen's triangular solve did.
template <class Term> double packetOrderSum(const Term& term, int k)
{
    if (k < 2) {
        return term(0);
    }
    const int pairs = k / 2 * 2;
    const int quads = k / 4 * 4;
    double a0 = term(0);
    double a1 = term(1);
    if (pairs > 2) {
        double b0 = term(2);
        double b1 = term(3);
        for (int i = 4; i < quads; i += 4) {
            a0 += term(i);
            a1 += term(i + 1);
            b0 += term(i + 2);
            b1 += term(i + 3);
        }
        a0 += b0;
        a1 += b1;
        if (pairs > quads) {
            a0 += term(quads);
            a1 += term(quads + 1);
        }
    }
    double sum = a0 + a1;
    if (pairs < k) {
        sum += term(pairs);
    }
    return sum;
}

/// Solves L L^T Y = B in place for the three columns of b (b holds Y on return), L from
/// choleskyInPlace, by the steps of Eigen's triangular vector solves (the same to the last bit up
/// to their panel width of 8). The columns go through each step together: their divisions are
/// independent and overlap, where one column after another would wait on every division in turn.
template <class Matrix, class Block> void choleskySolveInPlace(const Matrix& l, int n, Block& b)
{
    for (int i = 0; i < n; ++i) { // L Z = B, column by column of L
        const double d = l(i, i);
        const double b0 = b(i, 0) /= d;
        const double b1 = b(i, 1) /= d;
        const double b2 = b(i, 2) /= d;
        for (int k = i + 1; k < n; ++k) {
            const double lki = l(k, i);
            b(k, 0) -= b0 * lki;
            b(k, 1) -= b1 * lki;
            b(k, 2) -= b2 * lki;
        }
    }
    for (int i = n - 1; i >= 0; --i) { // L^T Y = Z, row by row of L^T
        const int k = n - 1 - i;
        if (k > 0) {
            b(i, 0) -= packetOrderSum([&](int j) { return l(i + 1 + j, i) * b(i + 1 + j, 0); }, k);
            b(i, 1) -= packetOrderSum([&](int j) { return l(i + 1 + j, i) * b(i + 1 + j, 1); }, k);
            b(i, 2) -= packetOrderSum([&](int j) { return l(i + 1 + j, i) * b(i + 1 + j, 2); }, k);
        }
        const double d = l(i, i);
        b(i, 0) /= d;
        b(i, 1) /= d;
        b(i, 2) /= d;
    }
}

/// dst = a b where every sum has at most two nonzero terms: the products with the free-coordinate
/// basis T, whose entries are 0 and +-1, at most two in a column and one in a row. Such a sum is the
/// same in any order, so plain loops give Eigen's product to the last bit, and the sign of a zero
/// too when they start where Eigen does: its blocked product (sizes summing to 20 or more) from +0,
/// its lazy one from the first term, but for the rows it takes in packets of two (column-major a:
/// packedRows) from +0. The loops spare the dispatch of a dynamic-size product per analysis.
template <class Lhs, class Rhs, class Dst> void basisProduct(const Lhs& a, const Rhs& b, Dst&& dst, bool packedRows)
{
    const Eigen::Index rows = a.rows();
    const Eigen::Index cols = b.cols();
    const Eigen::Index depth = a.cols();
    const bool lazy = depth + rows + cols < 20 && depth > 0;
    Eigen::Index packetStart = 0; // the first row of a packet in column j, as Eigen aligns them
    for (Eigen::Index j = 0; j < cols; ++j) {
        const Eigen::Index packetEnd = packetStart + (rows - packetStart) / 2 * 2;
        for (Eigen::Index i = 0; i < rows; ++i) {
            const bool fromFirst = lazy && !(packedRows && i >= packetStart && i < packetEnd);
            double sum = fromFirst ? a(i, 0) * b(0, j) : 0.0;
            for (Eigen::Index k = fromFirst ? 1 : 0; k < depth; ++k) {
                sum += a(i, k) * b(k, j);
            }
            dst(i, j) = sum;
        }
        packetStart = std::min<Eigen::Index>((packetStart + rows % 2) % 2, rows);
    }
}

/// Q_i and H_i from U_zz, eqs. (30)-(31). False when U_ww is singular (a free motion). With a
/// basis T of the free coordinates (rolling and sticking contacts, freeCoordinateBasis) the
/// minimisation runs over w = T w_free: U_ww becomes T^T U_ww T, U_we T^T U_we, and Q_i = -(T X)^T
/// keeps one column per coordinate of w, the constrained ones following theirs.
template <int MaxSize>
bool schurComplement(const Finger& finger, const FingerJacobians& jac, int fullSize, const Eigen::MatrixXd* basis,
                     FingerAnalysis& out, double& rcond, FingerResult& result)
{
    using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, MaxSize, MaxSize>;
    using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, MaxSize, 1>;
    using Block = Eigen::Matrix<double, Eigen::Dynamic, 3, 0, MaxSize, 3>;
    Matrix u = Matrix::Zero(3 + fullSize, 3 + fullSize);
    assembleEnergyHessianInto(finger, jac, u);
    int m = fullSize;
    if (basis != nullptr) {
        const Eigen::MatrixXd& t = *basis;
        m = static_cast<int>(t.cols());
        Matrix reduced(3 + m, 3 + m);
        reduced.template topLeftCorner<3, 3>() = u.template topLeftCorner<3, 3>();
        basisProduct(t.transpose(), u.bottomLeftCorner(fullSize, 3), reduced.bottomLeftCorner(m, 3), false);
        reduced.topRightCorner(3, m) = reduced.bottomLeftCorner(m, 3).transpose();
        Matrix tu(m, fullSize); // T^T U_ww, then times T (Eigen's order of the two products)
        basisProduct(t.transpose(), u.bottomRightCorner(fullSize, fullSize), tu, false);
        basisProduct(tu, t, reduced.bottomRightCorner(m, m), true);
        u = reduced;
        if (m == 0) { // every contact sticks and there is no joint: nothing follows eps
            out.q = Eigen::MatrixXd::Zero(3, fullSize);
            out.stiffness = u.template topLeftCorner<3, 3>();
            out.internalNegativeModes = 0;
            result.termSize = scaledNorm(out.stiffness);
            result.solveRoundoff = 3.0 * result.termSize;
            rcond = 1.0;
            return true;
        }
    }
    // Jacobi scaling so that the conditioning test sees the geometry, not the units.
    Vector scale(m);
    for (int k = 0; k < m; ++k) {
        const double d = std::abs(u(3 + k, 3 + k));
        scale(k) = d > 0.0 ? 1.0 / std::sqrt(d) : 1.0;
    }
    Matrix cs(m, m);
    for (int c = 0; c < m; ++c) {
        for (int r = 0; r < m; ++r) {
            cs(r, c) = scale(r) * u(3 + r, 3 + c) * scale(c);
        }
    }
    const Block bt = u.bottomLeftCorner(m, 3); // U_w eps
    Block x;
    // Cholesky first: U_ww is positive definite whenever the finger is stable by itself, the
    // common case, and LLT is much cheaper than the pivoted LDLT needed for an indefinite U_ww.
    // The singularity test is the ratio of the smallest to the largest pivot of the scaled
    // matrix (an exact singularity shows up as a zero pivot). Below 32 Eigen's LLT runs its
    // unblocked steps, which choleskyInPlace repeats without the dispatch that costs more than
    // the work at these sizes; above, Eigen's own.
    Matrix l;
    bool positive = false;
    if (m < 32) {
        l = cs;
        positive = choleskyInPlace(l, m);
    } else {
        const Eigen::LLT<Matrix> llt(cs);
        positive = llt.info() == Eigen::Success;
        l = llt.matrixLLT();
    }
    bool factored = false;
    if (positive) {
        const Vector d = l.diagonal();
        const double ratio = d.minCoeff() / d.maxCoeff();
        rcond = ratio * ratio;
        if (rcond > singularRcond) {
            out.internalNegativeModes = 0;
            // X = C^-1 U_w eps; for small fingers a column at a time, as vector solves (written
            // out), and for larger ones as a matrix solve, the steps LLT::solve takes.
            x = scale.asDiagonal() * bt;
            if (m <= 8) {
                choleskySolveInPlace(l, m, x);
            } else {
                l.template triangularView<Eigen::Lower>().solveInPlace(x);
                l.adjoint().template triangularView<Eigen::Upper>().solveInPlace(x);
            }
            x = scale.asDiagonal() * x;
            factored = true;
        }
    }
    if (!factored) {
        const Eigen::LDLT<Matrix> ldlt(cs);
        rcond = 0.0;
        if (ldlt.info() == Eigen::Success) {
            const Vector d = ldlt.vectorD().cwiseAbs();
            rcond = d.maxCoeff() > 0.0 ? d.minCoeff() / d.maxCoeff() : 0.0;
        }
        if (!(rcond > singularRcond)) {
            return false;
        }
        out.internalNegativeModes = static_cast<int>((ldlt.vectorD().array() < 0.0).count());
        x = scale.asDiagonal() * ldlt.solve(scale.asDiagonal() * bt);
    }
    if (basis != nullptr) {
        Matrix tx(fullSize, 3);
        basisProduct(*basis, x, tx, true);
        out.q = -tx.transpose(); // eq. (30) over the free coordinates
    } else {
        out.q = -x.transpose(); // eq. (30): Q = -X^T
    }
    // eq. (31): H_i = U_ee + Q_i U_w e
    const Eigen::Matrix3d h = u.template topLeftCorner<3, 3>() - x.transpose().lazyProduct(bt);
    out.stiffness = 0.5 * (h + h.transpose());
    // Accuracy (docs/analysis.md): the solve for X loses log10 kappa digits of X, and the
    // difference U_ee - X^T U_we loses those of its terms' size over its own.
    const double uee = scaledNorm(u.template topLeftCorner<3, 3>());
    const double xb = scaledNorm(x) * scaledNorm(bt);
    result.termSize = uee + xb;
    result.solveRoundoff = static_cast<double>(3 + m) * (uee + xb / rcond);
    return true;
}

} // namespace

bool schurComplement(const Finger& finger, const FingerJacobians& jac, int fullSize, const Eigen::MatrixXd* basis,
                     FingerAnalysis& out, double& rcond, FingerResult& result)
{
    return 3 + fullSize <= smallFinger
               ? schurComplement<smallFinger>(finger, jac, fullSize, basis, out, rcond, result)
               : schurComplement<Eigen::Dynamic>(finger, jac, fullSize, basis, out, rcond, result);
}

} // namespace prehensile::detail
