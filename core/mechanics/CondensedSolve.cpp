// The stiffness form of a finger whose contacts all slide, by static condensation: each contact's
// alphas eliminated on their own at sizes the compiler knows, then the joints' block.

#include "mechanics/detail/FingerSolve.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

namespace prehensile::detail {

namespace {

/// The rest of a finger's z once its alphas are eliminated: (beta_{n-1}, ..., beta_0, eps_x,
/// eps_y, eps_zeta). In this order a contact on link j (moved by beta_j .. beta_0) meets a
/// contiguous run of it, in the order of its own Jacobian's columns: beta_j is at n - 1 - j.
constexpr int maxRest = GraspLimits::maxJoints + 3;

/// Two doubles in one SSE2 register (GCC's vector extension; element by element IEEE arithmetic,
/// so each lane rounds as the scalar code would).
using Pair = double __attribute__((vector_size(16)));

Pair loadPair(const double* p)
{
    Pair v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

void storePair(double* p, Pair v)
{
    std::memcpy(p, &v, sizeof v);
}

/// One sliding contact with its alpha_o, alpha_f eliminated: the 2 x 2 block A of U_ww in its
/// alphas, A = L D L^T with L = [1 0; l 1], and Y = L^-1 B with B the block coupling the alphas
/// to the rest (its local columns beta_j .. beta_0, eps).
struct CondensedContact {
    double l = 0.0;
    double inv0 = 0.0; ///< 1 / D_0
    double inv1 = 0.0; ///< 1 / D_1
    double y0[maxRest];
    double y1[maxRest];
};

/// The rest block of U_zz (upper triangle, rest order), and the same with every contact's alphas
/// eliminated.
struct RestBlocks {
    double raw[maxRest][maxRest];
    double condensed[maxRest][maxRest];
};

/// Eliminates the alphas of one sliding contact moved by joints 0..J (J = -1: a base contact)
/// and adds what is left to the rest blocks at `offset` (n - 1 - J). The contact's part of U_zz is
/// J^T S_p J plus the pre-force term, each pair (a before b in its product) once, as
/// assembleEnergyHessianInto takes them. lowest / highest: the smallest and largest U_kk / D_k so
/// far (the reciprocals of the relative pivots, a product each instead of a division).
template <int J>
bool condenseContact(const ContactJacobian& cj, int offset, RestBlocks& blocks, CondensedContact& out, double& lowest,
                     double& highest)
{
    constexpr int C = J + 6; // columns: beta_J .. beta_0, eps (3), alpha_o, alpha_f
    constexpr int L = J + 4; // of the rest
    const Eigen::Matrix3d& s = cj.surfaceStiffness;
    const double force = cj.normalForce;      // -f_x
    const double shear = -cj.tangentialForce; // f_y
    // fillContact's columns: beta_J .. beta_0, then eps_x (c, s, 0), eps_y (-s, c, 0), eps_zeta
    // (y, -x, 1), alpha_o (0, -1, kappa_o), alpha_f (0, -1, -kappa_f). The products with its zeros
    // and ones are left out (the same sums, to the sign of a zero), and a diagonal S_p (the usual
    // surface) takes one product per axis.
    const bool diagonal =
        s(0, 1) == 0.0 && s(0, 2) == 0.0 && s(1, 0) == 0.0 && s(1, 2) == 0.0 && s(2, 0) == 0.0 && s(2, 1) == 0.0;
    // Two columns at a time (SSE2, in every x86-64; elsewhere the compiler's own pairs): the same
    // products and sums per column as one at a time.
    constexpr int padded = (C + 1) / 2 * 2;
    alignas(16) double t0[padded], t1[padded], t2[padded], s0[padded], s1[padded], s2[padded];
    t0[padded - 1] = t1[padded - 1] = t2[padded - 1] = 0.0;
#pragma GCC unroll 16
    for (int b = 0; b < C; ++b) {
        t0[b] = cj.twists(0, b);
        t1[b] = cj.twists(1, b);
        t2[b] = cj.twists(2, b);
    }
#pragma GCC unroll 8
    for (int b = 0; b < padded; b += 2) {
        const Pair x = loadPair(t0 + b);
        const Pair y = loadPair(t1 + b);
        const Pair w = loadPair(t2 + b);
        const Pair pre = force * y + shear * x; // -f_x v_y,b + f_y v_x,b
        if (diagonal) {
            storePair(s0 + b, s(0, 0) * x);
            storePair(s1 + b, s(1, 1) * y);
            storePair(s2 + b, s(2, 2) * w + pre);
        } else {
            storePair(s0 + b, s(0, 0) * x + s(0, 1) * y + s(0, 2) * w);
            storePair(s1 + b, s(1, 0) * x + s(1, 1) * y + s(1, 2) * w);
            storePair(s2 + b, s(2, 0) * x + s(2, 1) * y + s(2, 2) * w + pre);
        }
    }
    // t_a . s_b for b, b + 1, a before b in the product (the pre-force term rides in s2)
    const auto p = [&](int a, int b) -> Pair {
        const Pair v0 = loadPair(s0 + b);
        const Pair v1 = loadPair(s1 + b);
        const Pair v2 = loadPair(s2 + b);
        if (a >= L) { // alpha
            return -v1 + t2[a] * v2;
        }
        if (a == J + 1 || a == J + 2) { // eps_x, eps_y
            return t0[a] * v0 + t1[a] * v1;
        }
        if (a == J + 3) { // eps_zeta
            return t0[a] * v0 + t1[a] * v1 + v2;
        }
        return t0[a] * v0 + t1[a] * v1 + t2[a] * v2;
    };
    const Pair alphaRow = p(L, L); // (A_00, A_01)
    const double a00 = alphaRow[0];
    const double a01 = alphaRow[1];
    const double a11 = -s1[L + 1] + t2[L + 1] * s2[L + 1];
    // A = L D L^T; the relative pivots of the Jacobi-scaled U_ww are D_k / U_kk (U_kk = A_kk: the
    // alphas of one contact meet no other contact): 0 < D_k <= U_kk < infinity, or the general path
    // decides (an entry that overflowed fails these too).
    constexpr double infinity = std::numeric_limits<double>::infinity();
    const double d0 = a00;
    if (!(d0 > 0.0) || !(a00 < infinity)) {
        return false;
    }
    const double inv0 = 1.0 / d0;
    const double inverse0 = a00 * inv0;
    const double l = a01 * inv0;
    const double d1 = a11 - a01 * l;
    if (!(d1 > 0.0) || !(d1 <= a11) || !(a11 < infinity)) {
        return false;
    }
    const double inv1 = 1.0 / d1;
    const double inverse1 = a11 * inv1;
    lowest = std::min(lowest, std::min(inverse0, inverse1));
    highest = std::max(highest, std::max(inverse0, inverse1));
    out.l = l;
    out.inv0 = inv0;
    out.inv1 = inv1;
#pragma GCC unroll 16
    for (int r = 0; r < L; ++r) {
        const Pair b = p(r, L); // (B_0r, B_1r)
        out.y0[r] = b[0];
        out.y1[r] = b[1] - l * b[0];
    }
    // rest - Y^T D^-1 Y, upper triangle, two entries of a row at a time
#pragma GCC unroll 16
    for (int a = 0; a < L; ++a) {
        double* raw = blocks.raw[offset + a] + offset;
        double* condensed = blocks.condensed[offset + a] + offset;
        const double ya0 = out.y0[a] * inv0;
        const double ya1 = out.y1[a] * inv1;
#pragma GCC unroll 16
        for (int b = a; b < L; b += 2) {
            if (b + 1 < L) {
                const Pair u = p(a, b);
                storePair(raw + b, loadPair(raw + b) + u);
                storePair(condensed + b,
                          loadPair(condensed + b) + (u - (ya0 * loadPair(out.y0 + b) + ya1 * loadPair(out.y1 + b))));
            } else {
                const double u = p(a, b)[0];
                raw[b] += u;
                condensed[b] += u - (ya0 * out.y0[b] + ya1 * out.y1[b]);
            }
        }
    }
    return true;
}

/// The alphas' rows of X = U_ww^-1 U_w eps for one condensed contact, from the rest's (x: rest
/// order, 3 columns; only its betas are read): A X_alpha = B_eps - B_beta X_beta, by
/// L D L^T. The alphas' part of ||U_w eps||^2 is added to bb.
template <int J>
void contactAlphaRows(const CondensedContact& cc, int offset, const double (*x)[3], double alpha[2][3], double& bb)
{
    constexpr int L = J + 4;
#pragma GCC unroll 4
    for (int e = 0; e < 3; ++e) {
        // Z = L^-1 (B_eps - B_beta X_beta) = Y_eps - Y_beta X_beta
        double z0 = cc.y0[J + 1 + e];
        double z1 = cc.y1[J + 1 + e];
        const double b0 = z0;
        const double b1 = z1 + cc.l * z0; // B's row of alpha_f, for the norm
        bb += b0 * b0 + b1 * b1;
#pragma GCC unroll 16
        for (int r = 0; r < L - 3; ++r) {
            z0 -= cc.y0[r] * x[offset + r][e];
            z1 -= cc.y1[r] * x[offset + r][e];
        }
        const double x1 = z1 * cc.inv1;
        alpha[1][e] = x1;
        alpha[0][e] = z0 * cc.inv0 - cc.l * x1;
    }
}

/// condenseContact<J> for the contact's J (-1 .. maxJoints - 1), by a chain of comparisons the
/// compiler inlines.
template <int... I>
bool condenseContactOf(std::integer_sequence<int, I...>, int j, const ContactJacobian& cj, int offset,
                       RestBlocks& blocks, CondensedContact& out, double& lowest, double& highest)
{
    bool done = false;
    ((j == I - 1 && (done = condenseContact<I - 1>(cj, offset, blocks, out, lowest, highest), true)) || ...);
    return done;
}

bool condenseContactAt(int j, const ContactJacobian& cj, int offset, RestBlocks& blocks, CondensedContact& out,
                       double& lowest, double& highest)
{
    return condenseContactOf(std::make_integer_sequence<int, GraspLimits::maxJoints + 1>(), j, cj, offset, blocks, out,
                             lowest, highest);
}

/// contactAlphaRows<J> for the contact's J, likewise.
template <int... I>
void contactAlphaRowsOf(std::integer_sequence<int, I...>, int j, const CondensedContact& cc, int offset,
                        const double (*x)[3], double alpha[2][3], double& bb)
{
    ((j == I - 1 && (contactAlphaRows<I - 1>(cc, offset, x, alpha, bb), true)) || ...);
}

void contactAlphaRowsAt(int j, const CondensedContact& cc, int offset, const double (*x)[3], double alpha[2][3],
                        double& bb)
{
    contactAlphaRowsOf(std::make_integer_sequence<int, GraspLimits::maxJoints + 1>(), j, cc, offset, x, alpha, bb);
}

/// The beta block of the condensed rest: K_bb = L D L^T (root-free, one division per pivot),
/// Y = L^-1 K_be, X_beta = K_bb^-1 K_be and H_i = K_ee - Y^T D^-1 Y; x gets X_beta in its beta
/// rows (rest order). The pivots are taken beta_0 first, in the order of w (so that the relative
/// pivots, and with them the accuracy estimate, are those of the L D L^T of the whole U_ww).
/// false where a pivot is not clearly positive.
template <int N>
bool solveBetaBlock(const RestBlocks& blocks, double (*x)[3], Eigen::Matrix3d& h, double& lowest, double& highest)
{
    // beta_i (i < N) sits at N - 1 - i of the rest, eps_e (i = N + e) at N + e; the upper
    // triangle is stored: (i, j) with i > j is read at (j, i)
    const auto at = [](int i) { return i < N ? N - 1 - i : i; };
    const auto k = [&blocks, &at](int i, int j) {
        const int r = at(i);
        const int c = at(j);
        return r <= c ? blocks.condensed[r][c] : blocks.condensed[c][r];
    };
    double l[N > 0 ? N : 1][N > 0 ? N : 1];
    double c[N > 0 ? N : 1][N > 0 ? N : 1];
    double inv[N > 0 ? N : 1];
#pragma GCC unroll 16
    for (int q = 0; q < N; ++q) {
        double d = k(q, q);
#pragma GCC unroll 16
        for (int j = 0; j < q; ++j) {
            d -= c[q][j] * l[q][j];
        }
        const double raw = blocks.raw[at(q)][at(q)];
        if (!(d > 0.0) || !(d <= raw) || !(raw < std::numeric_limits<double>::infinity())) {
            return false;
        }
        const double r = 1.0 / d;
        const double inverse = raw * r; // U_kk / D_k
        lowest = std::min(lowest, inverse);
        highest = std::max(highest, inverse);
        inv[q] = r;
#pragma GCC unroll 16
        for (int i = q + 1; i < N; ++i) {
            double s = k(i, q);
#pragma GCC unroll 16
            for (int j = 0; j < q; ++j) {
                s -= c[i][j] * l[q][j];
            }
            c[i][q] = s;
            l[i][q] = s * r;
        }
    }
    double y[N > 0 ? N : 1][3]; // L Y = K_be
#pragma GCC unroll 16
    for (int i = 0; i < N; ++i) {
        for (int e = 0; e < 3; ++e) {
            double s = k(i, N + e);
#pragma GCC unroll 16
            for (int j = 0; j < i; ++j) {
                s -= l[i][j] * y[j][e];
            }
            y[i][e] = s;
        }
    }
#pragma GCC unroll 16
    for (int i = N - 1; i >= 0; --i) { // D L^T X = Y
        for (int e = 0; e < 3; ++e) {
            double s = y[i][e] * inv[i];
#pragma GCC unroll 16
            for (int j = i + 1; j < N; ++j) {
                s -= l[j][i] * x[at(j)][e];
            }
            x[at(i)][e] = s;
        }
    }
    for (int a = 0; a < 3; ++a) { // eq. (31)
        for (int b = a; b < 3; ++b) {
            double s = 0.0;
#pragma GCC unroll 16
            for (int i = 0; i < N; ++i) {
                s += y[i][a] * (y[i][b] * inv[i]);
            }
            h(a, b) = k(N + a, N + b) - s;
            h(b, a) = h(a, b);
        }
    }
    return true;
}

/// K_c + sum k_t r r^T into the upper triangle of the betas' block (beta_a at n - 1 - a: the upper
/// triangle holds a >= b). Out of line: the fixed-size solve that calls it for coupled fingers only
/// keeps the code the compiler gave it before (its speed on every drag event).
[[gnu::noinline]] void addJointCoupling(const Finger& finger, int n, RestBlocks& blocks)
{
    forEachJointCoupling(finger, [&blocks, n](int a, int b, double v) {
        if (a >= b) {
            blocks.raw[n - 1 - a][n - 1 - b] += v;
            blocks.condensed[n - 1 - a][n - 1 - b] += v;
        }
    });
}

/// schurComplement for a finger whose contacts all slide, by static condensation: U_ww's alpha
/// block is block diagonal (the alphas of a contact meet no other contact), so each contact's
/// alpha_o, alpha_f are eliminated on their own, from its own Jacobian, at sizes the compiler
/// knows (the contacts' eliminations are independent and overlap), then the joints' block of what
/// is left. This is the L D L^T of U_ww in the order (alphas of each contact, betas), without the
/// products of the structural zeros between contacts; root-free, one division per pivot. The
/// Jacobi-scaled singularity test needs no scaled copy: D_k / U_kk are the squared relative pivots
/// the general path compares to 1e-11. Anything else (an indefinite or near-singular U_ww, a
/// non-finite entry) is Undecided, for the general path. Against it the results differ by
/// rounding only (both are backward stable; the oracle tests hold both to 1e-13).
template <int N>
FixedSolve condensedSlidingSolve(const Finger& finger, const FingerJacobians& jac, FingerAnalysis& out, double& rcond,
                                 FingerResult& result)
{
    constexpr int n = N; // joints
    const int nc = static_cast<int>(jac.contacts.size());
    constexpr int rest = n + 3;
    RestBlocks blocks;
#pragma GCC unroll 16
    for (int i = 0; i < rest; ++i) {
#pragma GCC unroll 16
        for (int j = i; j < rest; ++j) {
            blocks.raw[i][j] = 0.0;
            blocks.condensed[i][j] = 0.0;
        }
    }
    thread_local std::vector<CondensedContact> condensed;
    condensed.resize(static_cast<std::size_t>(nc));
    // the smallest and largest U_kk / D_k: rcond, the smallest relative pivot over the largest, is
    // their ratio
    double lowest = std::numeric_limits<double>::infinity();
    double highest = 1.0;
    for (int c = 0; c < nc; ++c) {
        const ContactJacobian& cj = jac.contacts[static_cast<std::size_t>(c)];
        const int j = cj.ref.joint;
        if (!condenseContactAt(j, cj, n - 1 - j, blocks, condensed[static_cast<std::size_t>(c)], lowest, highest)) {
            return FixedSolve::Undecided;
        }
    }
    for (int k = 0; k < n; ++k) { // diag(s_a): beta_k sits at n - 1 - k
        const double stiffness = finger.joints[static_cast<std::size_t>(k)].stiffness;
        blocks.raw[n - 1 - k][n - 1 - k] += stiffness;
        blocks.condensed[n - 1 - k][n - 1 - k] += stiffness;
    }
    if (hasJointCoupling(finger)) {
        addJointCoupling(finger, n, blocks);
    }
    double x[maxRest][3]; // X = U_ww^-1 U_w eps over the betas, rest order
    Eigen::Matrix3d h;
    if (!solveBetaBlock<n>(blocks, x, h, lowest, highest)) {
        return FixedSolve::Undecided;
    }
    rcond = lowest / highest;
    if (!(rcond > singularRcond)) {
        return FixedSolve::Undecided; // near-singular: the LDLT of the general path decides
    }
    out.stiffness = h;
    out.internalNegativeModes = 0;
    const int m = 2 * nc + n;
    resizeTo(out.q, 3, m); // eq. (30): Q = -X^T
    double xx = 0.0;
    double bb = 0.0;
    for (int k = 0; k < n; ++k) {
        for (int e = 0; e < 3; ++e) {
            const double v = x[n - 1 - k][e];
            out.q(e, 2 * nc + k) = -v;
            xx += v * v;
            const double b = blocks.raw[n - 1 - k][n + e];
            bb += b * b;
        }
    }
    for (int c = 0; c < nc; ++c) {
        const int j = jac.contacts[static_cast<std::size_t>(c)].ref.joint;
        double alpha[2][3];
        contactAlphaRowsAt(j, condensed[static_cast<std::size_t>(c)], n - 1 - j, x, alpha, bb);
        for (int e = 0; e < 3; ++e) {
            out.q(e, 2 * c) = -alpha[0][e];
            out.q(e, 2 * c + 1) = -alpha[1][e];
            xx += alpha[0][e] * alpha[0][e] + alpha[1][e] * alpha[1][e];
        }
    }
    // Accuracy, as in schurComplement (Frobenius norms).
    double ueeSquared = 0.0;
    for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) {
            const double u = a <= b ? blocks.raw[n + a][n + b] : blocks.raw[n + b][n + a];
            ueeSquared += u * u;
        }
    }
    if (!squareSumInRange(ueeSquared) || !squareSumInRange(xx) || !squareSumInRange(bb)) {
        return FixedSolve::Undecided;
    }
    const double uee = std::sqrt(ueeSquared);
    const double xb = std::sqrt(xx) * std::sqrt(bb);
    result.termSize = uee + xb;
    result.solveRoundoff = static_cast<double>(3 + m) * (uee + xb / rcond);
    return FixedSolve::Solved;
}

/// condensedSlidingSolve for the finger's joint count (0 .. maxJoints).
template <int N = 0>
FixedSolve condensedSlidingSolveOf(const Finger& finger, const FingerJacobians& jac, FingerAnalysis& out, double& rcond,
                                   FingerResult& result)
{
    if (static_cast<int>(finger.joints.size()) == N) {
        return condensedSlidingSolve<N>(finger, jac, out, rcond, result);
    }
    if constexpr (N < GraspLimits::maxJoints) {
        return condensedSlidingSolveOf<N + 1>(finger, jac, out, rcond, result);
    } else {
        return FixedSolve::Undecided;
    }
}

} // namespace

FixedSolve condensedSlidingSolve(const Finger& finger, const FingerJacobians& jac, FingerAnalysis& out, double& rcond,
                                 FingerResult& result)
{
    return condensedSlidingSolveOf(finger, jac, out, rcond, result);
}

} // namespace prehensile::detail
