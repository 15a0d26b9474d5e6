#include "mechanics/Analysis.h"

#include "geometry/Kinematics.h"
#include "mechanics/ContactJacobian.h"
#include "mechanics/FirstOrderMotion.h"
#include "mechanics/Load.h"
#include "mechanics/SymmetricEigen3.h"
#include "model/Finite.h"
#include "model/PartPath.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace prehensile {

const char* verdictName(Verdict v)
{
    switch (v) {
    case Verdict::Stable:
        return "stable";
    case Verdict::Marginal:
        return "marginal";
    case Verdict::Unstable:
        return "unstable";
    case Verdict::NotInEquilibrium:
        return "not in equilibrium";
    case Verdict::Unresolved:
        return "unresolved";
    case Verdict::Degenerate:
        return "degenerate";
    }
    return "degenerate";
}

std::string parameterPath(const Sensitivity& s)
{
    if (s.kind == ParameterKind::JointStiffness) {
        return jointPath(s.finger, s.joint) + ".stiffness";
    }
    const std::string base = contactPath(s.finger, s.joint, s.contact);
    switch (s.kind) {
    case ParameterKind::KappaObject:
        return base + ".kappa_o";
    case ParameterKind::KappaFinger:
        return base + ".kappa_f";
    case ParameterKind::SurfaceStiffnessX:
        return base + ".surface_stiffness.x";
    case ParameterKind::SurfaceStiffnessY:
        return base + ".surface_stiffness.y";
    case ParameterKind::SurfaceStiffnessZeta:
        return base + ".surface_stiffness.zeta";
    case ParameterKind::JointStiffness:
        break;
    }
    return base;
}

const char* parameterUnit(const Sensitivity& s, const Grasp& grasp)
{
    switch (s.kind) {
    case ParameterKind::KappaObject:
    case ParameterKind::KappaFinger:
        return "1/m";
    case ParameterKind::JointStiffness:
        return grasp.fingers.at(s.finger).joints.at(s.joint).type == JointType::Revolute ? "Nm/rad" : "N/m";
    case ParameterKind::SurfaceStiffnessX:
    case ParameterKind::SurfaceStiffnessY:
        return "N/m";
    case ParameterKind::SurfaceStiffnessZeta:
        return "Nm/rad";
    }
    return "";
}

std::string describeDisplacement(const Eigen::Vector3d& eps, double size)
{
    const Eigen::Vector2d v = eps.head<2>();
    const double turn = eps.z();
    char text[160];
    if (std::abs(turn) * 1000.0 * size < v.norm() || turn == 0.0) {
        const Eigen::Vector2d u = v.norm() > 0.0 ? Eigen::Vector2d(v / v.norm()) : Eigen::Vector2d::Zero();
        std::snprintf(text, sizeof text, "sliding along (%.3g, %.3g)", u.x() == 0.0 ? 0.0 : u.x(),
                      u.y() == 0.0 ? 0.0 : u.y());
        return text;
    }
    // v + zeta x c = 0: the centre c = (-v_y, v_x) / zeta
    const Eigen::Vector2d c(-v.y() / turn, v.x() / turn);
    if (c.norm() <= 1e-6 * size) {
        return "turning about the object origin";
    }
    return "turning about (" + formatNumber(c.x()) + ", " + formatNumber(c.y()) + ") m of the object frame";
}

Immobility immobility(const Analysis& a, const Grasp& grasp)
{
    Immobility out;
    for (const Finger& f : grasp.fingers) {
        for (const Contact& c : f.baseContacts) {
            out.rigid = out.rigid || c.anyRigid();
        }
        for (const Joint& j : f.joints) {
            for (const Contact& c : j.link.contacts) {
                out.rigid = out.rigid || c.anyRigid();
            }
        }
    }
    if (!out.rigid || !a.valid()) {
        out.summary = std::string("not classified (the grasp is ") + verdictName(a.verdict) + ")";
        return out;
    }
    const double size = objectSize(grasp);
    const int allowed = 3 - a.immobilised;
    // The verdict's zero band (VerdictTolerances' default) on the finite eigenvalues.
    const double zero = VerdictTolerances{}.relativeEigenvalue *
                        (allowed > 0 ? a.eigenvalues.head(allowed).cwiseAbs().maxCoeff() : 0.0);
    for (int p = 0; p < 3; ++p) {
        ImmobilityMotion m;
        m.direction = a.eigenvectors.col(p);
        m.eigenvalue = a.eigenvalues(p);
        m.words = describeDisplacement(m.direction, size);
        m.behaviour = p >= allowed           ? "immobilised"
                      : m.eigenvalue > zero  ? "held"
                      : m.eigenvalue < -zero ? "escapes"
                                             : "undecided";
        (p < allowed ? out.secondOrder : out.firstOrder).push_back(std::move(m));
    }
    switch (a.verdict) {
    case Verdict::Stable:
        out.summary = a.immobilised == 3 ? "immobilised at first order" : "immobilised at second order";
        break;
    case Verdict::Unstable:
        out.summary = "escapes at second order";
        for (const FingerAnalysis& f : a.fingers) {
            if (f.internalNegativeModes > 0) {
                out.summary = "not classified (a finger is unstable by itself)";
            }
        }
        break;
    case Verdict::Marginal:
        out.summary = "undecided at second order";
        break;
    default:
        out.summary = std::string("not classified (the grasp is ") + verdictName(a.verdict) + ")";
        break;
    }
    return out;
}

namespace {

/// A finger's U_ww whose smallest to largest pivot ratio (squared for the Cholesky factor) is at
/// or below this is singular: the finger has a free motion and no stiffness (docs/analysis.md).
constexpr double singularRcond = 1e-11;

/// m.resize(rows, cols) where the size differs: Eigen's resize of a matrix of dynamic size first
/// checks rows * cols for overflow with an integer division (tens of cycles), on every call.
template <class Matrix> void resizeTo(Matrix& m, Eigen::Index rows, Eigen::Index cols)
{
    if (m.rows() != rows || m.cols() != cols) {
        m.resize(rows, cols);
    }
}

/// The Frobenius norm of m for the accuracy estimate, at any scale: Eigen's norm() squares the
/// entries, which overflows past 1e154 (a squeeze of 1e153 N gave "rounding error up to inf") and
/// loses digits below 1e-154, so there the norm is taken of m divided by its largest entry. The
/// estimate then scales with the forces and stiffnesses, as the eigenvalues do. (Not Eigen's
/// stableNorm(): on a fixed-size matrix it fails an assertion of Eigen's own in a build that keeps
/// them, and a zero matrix, the common case, would take it.)
template <class Matrix> double scaledNorm(const Matrix& m)
{
    const double n = m.norm();
    if ((n >= 1e-140 && n <= 1e140) || m.size() == 0) {
        return n;
    }
    const double largest = m.cwiseAbs().maxCoeff();
    if (!(largest > 0.0) || !std::isfinite(largest)) {
        return largest == 0.0 ? 0.0 : n; // all zero; or an infinity or NaN, which the norm keeps
    }
    return largest * (m / largest).norm();
}

/// Whether a sum of squares lies where it is exact to rounding (no overflow, no underflow):
/// otherwise the fixed-size solve's accuracy estimate leaves the finger to the general path,
/// whose norms are scaled.
bool squareSumInRange(double squares)
{
    return squares <= 1e280 && (squares == 0.0 || squares >= 1e-280);
}

/// Makes the largest-magnitude component of each column positive, for reproducible output.
void normaliseSigns(Eigen::Matrix3d& vectors)
{
    for (int p = 0; p < 3; ++p) {
        Eigen::Index at = 0;
        vectors.col(p).cwiseAbs().maxCoeff(&at);
        if (vectors(at, p) < 0.0) {
            vectors.col(p) = -vectors.col(p);
        }
    }
}

struct FingerResult {
    bool singular = false;
    std::string singularWhy;
    double forceSum = 0.0; ///< sum of the normal forces, N
    double leverArm = 0.0; ///< largest distance of a contact from the object origin, m
    /// Rounding of H_i: (3 + m) (||U_ee|| + kappa(U_ww) ||X|| ||U_we||), Frobenius norms, X = U_ww^-1 U_we
    /// and kappa of the Jacobi-scaled U_ww; times the unit round-off it bounds ||delta H_i||.
    double solveRoundoff = 0.0;
    /// ||U_ee|| + ||X|| ||U_we||: the size of the terms whose difference is H_i.
    double termSize = 0.0;
    /// Computed in the compliance form (mixedSchurComplement): the rates below replace the ones
    /// the stiffness form would compute from Q_i through S_p.
    bool mixed = false;
    /// Rows 3c..3c+2: d f_c / d eps and d q_c / d eps of contact c (f = tau_p + S_p q_dp), mixed only.
    Eigen::MatrixXd forceRates;
    Eigen::MatrixXd deformationRates;
};

/// Fingers up to this many variables (3 + 2 contacts + joints) are solved without the heap.
constexpr int smallFinger = 32;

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

/// What condensedSlidingSolve found: H_i, or a U_ww that is not clearly positive definite, which
/// the general schurComplement then decides (LDLT: indefinite or singular).
enum class FixedSolve { Solved, Undecided };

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

/// The relative pivot below which the compliance form's scaled saddle-point matrix is singular.
constexpr double mixedSingularRcond = 1e-13;

/// Singular values below this fraction of the largest are zero in the rank decisions of the
/// rigid constraints (their rows are scaled to unit length first).
constexpr double rigidRankTolerance = 1e-10;

/// C = S_p^-1 over the axes that deform, zero on the rigid ones (which are coupled to none).
Eigen::Matrix3d surfaceCompliance(const ContactJacobian& cj)
{
    if (!(cj.rigid[0] || cj.rigid[1] || cj.rigid[2])) {
        return cj.surfaceStiffness.ldlt().solve(Eigen::Matrix3d::Identity());
    }
    Eigen::Matrix3d s = cj.surfaceStiffness;
    for (int a = 0; a < 3; ++a) {
        if (cj.rigid[static_cast<std::size_t>(a)]) {
            s.row(a).setZero();
            s.col(a).setZero();
            s(a, a) = 1.0;
        }
    }
    Eigen::Matrix3d c = s.ldlt().solve(Eigen::Matrix3d::Identity());
    for (int a = 0; a < 3; ++a) {
        if (cj.rigid[static_cast<std::size_t>(a)]) {
            c.row(a).setZero();
            c.col(a).setZero();
        }
    }
    return c;
}

/// H_i, Q_i and the contact force rates in the compliance (mixed) form (docs/analysis.md,
/// "Stiff surfaces"): with the surface forces f = S_p q as unknowns beside w, the energy's
/// quadratic part is the saddle function 1/2 z^T K_0 z + f^T J z - 1/2 f^T C f, C = S_p^-1, K_0 the
/// pre-force terms and joint springs. Eliminating (w, f):
///   M_rr = [K_0,ww  J_w^T; J_w  -C],  M_re = [K_0,we; J_eps],  H_i = K_0,ee - M_re^T M_rr^-1 M_re,
/// which is the stiffness form's U_ee - U_ew U_ww^-1 U_we exactly, but stays well conditioned as C
/// goes to 0: a stiff S_p is no longer a huge U_ww whose Schur complement cancels. A rigid axis is
/// C = 0 there exactly: its row of J z = 0 is a constraint and its force the multiplier ("Rigid
/// surfaces"). Rigid rows that w cannot satisfy for every eps (more of them than the finger's
/// joints and sliding can follow) forbid the eps outside the null space E_i of N^T J_R,eps, N the
/// left null space of J_R,w: those directions go to out.immobilised, the redundant rows are
/// replaced by their p = rank J_R,w independent combinations U^T J_R (the forces along N are
/// statically indeterminate: the rates given are the least-squares ones), and H_i, Q_i and the
/// rates are those of eps = B s on E_i. Solved by LU with full pivoting after Ruiz equilibration.
/// False when M_rr is singular.
bool mixedSchurComplement(const Finger& finger, const FingerJacobians& jac, int fullSize, const Eigen::MatrixXd* basis,
                          FingerAnalysis& out, double& rcond, FingerResult& result)
{
    const int nc = static_cast<int>(jac.contacts.size());
    const int nz = 3 + fullSize;
    Eigen::MatrixXd k0 = Eigen::MatrixXd::Zero(nz, nz);
    assembleEnergyHessianInto(finger, jac, k0, false);
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(3 * nc, nz);
    for (int c = 0; c < nc; ++c) {
        const ContactJacobian& cj = jac.contacts[static_cast<std::size_t>(c)];
        for (int col = 0; col < cj.count; ++col) {
            j.block<3, 1>(3 * c, cj.index[static_cast<std::size_t>(col)]) += cj.twists.col(col);
        }
    }
    int m = fullSize;
    if (basis != nullptr) {
        m = static_cast<int>(basis->cols());
        Eigen::MatrixXd tz = Eigen::MatrixXd::Zero(nz, 3 + m);
        tz.topLeftCorner<3, 3>().setIdentity();
        tz.bottomRightCorner(fullSize, m) = *basis;
        k0 = (tz.transpose() * k0 * tz).eval();
        j = (j * tz).eval();
    }
    std::vector<Eigen::Matrix3d> compliance(static_cast<std::size_t>(nc));
    std::vector<int> freeRows;
    std::vector<int> rigidRows;
    for (int c = 0; c < nc; ++c) {
        const ContactJacobian& cj = jac.contacts[static_cast<std::size_t>(c)];
        compliance[static_cast<std::size_t>(c)] = surfaceCompliance(cj);
        for (int a = 0; a < 3; ++a) {
            (cj.rigid[static_cast<std::size_t>(a)] ? rigidRows : freeRows).push_back(3 * c + a);
        }
    }
    const int nf = static_cast<int>(freeRows.size());
    const int nr = static_cast<int>(rigidRows.size());
    // The rigid rows, each scaled to unit length (D^-1 J_R), their rank over w and what it forbids.
    Eigen::MatrixXd jr(nr, 3 + m);
    Eigen::VectorXd rowLength = Eigen::VectorXd::Ones(nr);
    for (int k = 0; k < nr; ++k) {
        jr.row(k) = j.row(rigidRows[static_cast<std::size_t>(k)]);
        const double length = jr.row(k).norm();
        if (length > 0.0) {
            rowLength(k) = length;
            jr.row(k) /= length;
        }
    }
    Eigen::MatrixXd keep = Eigen::MatrixXd::Identity(nr, nr); // U: the independent combinations kept
    Eigen::Matrix3d allowed = Eigen::Matrix3d::Identity();    // B (3 x d)
    int d = 3;
    resizeTo(out.immobilised, 3, 0);
    if (nr > 0) {
        Eigen::MatrixXd jrw = jr.rightCols(m);
        Eigen::VectorXd colLength = Eigen::VectorXd::Ones(m);
        for (int k = 0; k < m; ++k) {
            const double length = jrw.col(k).norm();
            if (length > 0.0) {
                colLength(k) = length;
                jrw.col(k) /= length;
            }
        }
        int p = 0;
        Eigen::MatrixXd u = Eigen::MatrixXd::Identity(nr, nr);
        if (m > 0) {
            const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jrw, Eigen::ComputeFullU);
            const Eigen::VectorXd& sigma = svd.singularValues();
            for (Eigen::Index k = 0; k < sigma.size(); ++k) {
                p += sigma(k) > rigidRankTolerance * sigma(0) && sigma(0) > 0.0 ? 1 : 0;
            }
            u = svd.matrixU();
        }
        if (p < nr) {
            const Eigen::MatrixXd forbidding = u.rightCols(nr - p).transpose() * jr.leftCols(3); // N^T J_R,eps
            const Eigen::JacobiSVD<Eigen::MatrixXd> svd(forbidding, Eigen::ComputeFullV);
            const Eigen::VectorXd& sigma = svd.singularValues();
            int forbidden = 0;
            for (Eigen::Index k = 0; k < sigma.size(); ++k) {
                forbidden += sigma(k) > rigidRankTolerance ? 1 : 0;
            }
            const Eigen::Matrix3d v = svd.matrixV();
            out.immobilised = v.leftCols(forbidden);
            d = 3 - forbidden;
            allowed.leftCols(d) = v.rightCols(d);
            keep = u.leftCols(p);
        }
    }
    const Eigen::MatrixXd b = allowed.leftCols(d);
    const int np = static_cast<int>(keep.cols());
    const int r = m + nf + np;
    // The constraint rows of the saddle-point system: the deforming axes, then U^T D^-1 J_R.
    Eigen::MatrixXd jc(nf + np, 3 + m);
    for (int k = 0; k < nf; ++k) {
        jc.row(k) = j.row(freeRows[static_cast<std::size_t>(k)]);
    }
    if (np > 0) {
        jc.bottomRows(np) = keep.transpose() * jr;
    }
    Eigen::MatrixXd mrr = Eigen::MatrixXd::Zero(r, r);
    mrr.topLeftCorner(m, m) = k0.bottomRightCorner(m, m);
    mrr.topRightCorner(m, nf + np) = jc.rightCols(m).transpose();
    mrr.bottomLeftCorner(nf + np, m) = jc.rightCols(m);
    for (int k = 0; k < nf; ++k) {
        const int rowK = freeRows[static_cast<std::size_t>(k)];
        for (int l = 0; l < nf; ++l) {
            const int rowL = freeRows[static_cast<std::size_t>(l)];
            if (rowK / 3 == rowL / 3) {
                mrr(m + k, m + l) = -compliance[static_cast<std::size_t>(rowK / 3)](rowK % 3, rowL % 3);
            }
        }
    }
    Eigen::MatrixXd mre(r, d);
    mre.topRows(m) = k0.bottomLeftCorner(m, 3) * b;
    mre.bottomRows(nf + np) = jc.leftCols(3) * b;
    const Eigen::MatrixXd kee = b.transpose() * k0.topLeftCorner<3, 3>() * b;
    // Ruiz equilibration: symmetric scaling to unit row maxima (N/m beside m/N, rad beside m).
    Eigen::VectorXd scale = Eigen::VectorXd::Ones(r);
    Eigen::MatrixXd scaled = mrr;
    for (int it = 0; it < 10; ++it) {
        for (int k = 0; k < r; ++k) {
            const double big = scaled.row(k).cwiseAbs().maxCoeff();
            if (big > 0.0) {
                const double f = 1.0 / std::sqrt(big);
                scale(k) *= f;
                scaled.row(k) *= f;
                scaled.col(k) *= f;
            }
        }
    }
    Eigen::MatrixXd x = Eigen::MatrixXd::Zero(r, d); // M_rr^-1 M_re
    if (r > 0) {
        const Eigen::FullPivLU<Eigen::MatrixXd> lu(scaled);
        rcond = lu.rcond();
        if (!lu.isInvertible() || !(rcond > mixedSingularRcond)) {
            return false;
        }
        if (d > 0) { // immobilised in every direction: nothing to solve for (and no empty solve)
            x = scale.asDiagonal() * lu.solve(scale.asDiagonal() * mre);
        }
    } else {
        rcond = 1.0;
    }
    const Eigen::MatrixXd hAllowed = kee - mre.transpose() * x;
    const Eigen::Matrix3d h = b * hAllowed * b.transpose();
    out.stiffness = 0.5 * (h + h.transpose());
    // w = -X_w s with s = B^T eps: Q_i = -(T X_w B^T)^T.
    const Eigen::MatrixXd xw = x.topRows(m) * b.transpose();
    out.q = basis != nullptr ? Eigen::MatrixXd(-(*basis * xw).transpose()) : Eigen::MatrixXd(-xw.transpose());
    // [w; f] = -M_rr^-1 M_re s: d f / d eps = -X_f B^T on the deforming rows; the rigid rows' forces
    // are D^-1 U lambda (their Lagrangian term lambda^T U^T D^-1 J_R z); and q = C f.
    result.forceRates = Eigen::MatrixXd::Zero(3 * nc, 3);
    for (int k = 0; k < nf; ++k) {
        result.forceRates.row(freeRows[static_cast<std::size_t>(k)]) = -x.row(m + k) * b.transpose();
    }
    if (np > 0) {
        const Eigen::MatrixXd rigidRates = -(keep * x.bottomRows(np)) * b.transpose();
        for (int k = 0; k < nr; ++k) {
            result.forceRates.row(rigidRows[static_cast<std::size_t>(k)]) = rigidRates.row(k) / rowLength(k);
        }
    }
    result.deformationRates.resize(3 * nc, 3);
    for (int c = 0; c < nc; ++c) {
        result.deformationRates.middleRows<3>(3 * c) =
            compliance[static_cast<std::size_t>(c)] * result.forceRates.middleRows<3>(3 * c);
    }
    // Inertia: eliminating the deforming axes' forces (-C_FF) leaves U_ww over them, bordered by
    // the p kept rigid rows; by Haynsworth and the inertia of a bordered matrix, U_ww on the
    // constraints' null space has the negative eigenvalues of M_rr less nf + p.
    if (r > 0) {
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(scaled, Eigen::EigenvaluesOnly);
        out.internalNegativeModes =
            std::max(0, static_cast<int>((eig.eigenvalues().array() < 0.0).count()) - (nf + np));
    } else {
        out.internalNegativeModes = 0;
    }
    const double keeNorm = scaledNorm(kee);
    const double xb = scaledNorm(x) * scaledNorm(mre);
    result.termSize = keeNorm + xb;
    result.solveRoundoff = static_cast<double>(3 + r) * (keeNorm + xb / rcond);
    result.mixed = true;
    out.complianceForm = true;
    return true;
}

/// Assembles U_zz of one finger (z = eps, w) from its contacts and joints, then the Schur
/// complement, eqs. (30)-(31); in the compliance form where the stiffness form would lose digits.
FingerResult analyzeFinger(const Grasp& grasp, int fingerIndex, const Transform2& objectPose, bool withSensitivities,
                           SolveForm form, FingerAnalysis& out, std::vector<Sensitivity>& sens)
{
    const Finger& finger = grasp.fingers[static_cast<std::size_t>(fingerIndex)];
    // out may hold an earlier design's finger (analyzeInto): what some paths leave unset is reset.
    out.internalNegativeModes = 0;
    out.complianceForm = false;
    resizeTo(out.immobilised, 3, 0);
    // One set of Jacobians per thread, its contact list reused: analyze() runs on every drag event.
    thread_local FingerJacobians jac;
    fingerJacobiansInto(finger, objectPose, jac);
    const int nc = static_cast<int>(jac.contacts.size());
    const int n = static_cast<int>(finger.joints.size());
    const int m = 2 * nc + n;
    out.contacts.clear();
    out.contacts.reserve(static_cast<std::size_t>(nc));
    for (const ContactJacobian& cj : jac.contacts) {
        out.contacts.push_back(cj.ref);
    }
    out.jointTorques = jac.jointTorques;
    out.wrench = jac.wrench;
    FingerResult result;
    double leverArmSquared = 0.0; // one square root for the finger, not one per contact
    for (const ContactJacobian& cj : jac.contacts) {
        result.forceSum += cj.normalForce + std::abs(cj.tangentialForce);
        // The eps_zeta column is (-Omega p, 1) with p the object origin seen from Lf.
        const int zetaColumn = cj.ref.joint + 1 + 2;
        leverArmSquared = std::max(leverArmSquared, cj.twists.col(zetaColumn).head<2>().squaredNorm());
    }
    result.leverArm = std::sqrt(leverArmSquared);

    if (m == 0) {
        Eigen::Matrix3d u = Eigen::Matrix3d::Zero();
        assembleEnergyHessianInto(finger, jac, u);
        out.q.resize(3, 0);
        out.normalForceRates.resize(3, 0);
        out.tangentialForceRates.resize(3, 0);
        out.frictionNeeded.resize(0);
        out.stiffness = u;
        result.termSize = scaledNorm(u);
        result.solveRoundoff = 3.0 * result.termSize;
        return result;
    }
    double rcond = 0.0;
    const bool constrained = hasConstrainedContacts(jac);
    bool rigid = false; // only the compliance form has rigid axes
    for (const ContactJacobian& cj : jac.contacts) {
        rigid = rigid || cj.rigid[0] || cj.rigid[1] || cj.rigid[2];
    }
    const Eigen::MatrixXd basis = constrained ? freeCoordinateBasis(jac, m) : Eigen::MatrixXd();
    const Eigen::MatrixXd* free = constrained ? &basis : nullptr;
    bool solved = false;
    resizeTo(out.immobilised, 3, 0);
    if (form != SolveForm::Compliance && !rigid) {
        // The common case, a finger whose contacts all slide and whose U_ww is positive definite:
        // condensed contact by contact. Anything else (rolling or sticking, indefinite, singular):
        // the general path.
        solved = free == nullptr && condensedSlidingSolveOf(finger, jac, out, rcond, result) == FixedSolve::Solved;
        if (!solved) {
            solved = 3 + m <= smallFinger ? schurComplement<smallFinger>(finger, jac, m, free, out, rcond, result)
                                          : schurComplement<Eigen::Dynamic>(finger, jac, m, free, out, rcond, result);
        }
    }
    // The stiffness form loses the digits of U_ww's spread (a stiff S_p on soft joints): where it
    // keeps fewer than 10 of H_i's, or calls U_ww singular, the compliance form decides.
    constexpr double unitRoundoff = std::numeric_limits<double>::epsilon();
    if (form == SolveForm::Compliance || rigid ||
        (form == SolveForm::Automatic &&
         (!solved || unitRoundoff * result.solveRoundoff > 1e-10 * scaledNorm(out.stiffness)))) {
        FingerAnalysis mixedOut = out;
        FingerResult mixedResult = result;
        double mixedRcond = 0.0;
        if (mixedSchurComplement(finger, jac, m, free, mixedOut, mixedRcond, mixedResult) &&
            (!solved || form == SolveForm::Compliance || rigid || mixedResult.solveRoundoff < result.solveRoundoff)) {
            out = std::move(mixedOut);
            result = std::move(mixedResult);
            rcond = mixedRcond;
            solved = true;
        }
    }
    if (!solved) {
        result.singular = true;
        result.singularWhy = fingerPath(fingerIndex) +
                             ": the finger has a free motion (U_ww is singular, smallest relative pivot " +
                             formatNumber(rcond) + "); check kappa_o + kappa_f and the contacts";
        return result;
    }

    resizeTo(out.normalForceRates, 3, nc);
    // Friction matters only where a contact rolls or sticks: a finger whose contacts all slide
    // leaves these empty (and costs nothing on every drag event).
    resizeTo(out.tangentialForceRates, 3, constrained ? nc : 0);
    out.frictionNeeded.resize(constrained ? nc : 0);
    // J_c [I; Q^T], the deformation per eps; the compliance form has it (and the force rates) from
    // its own unknowns, without multiplying a tiny deformation by a huge S_p.
    const auto deformation = [&](int c) -> Eigen::Matrix3d {
        if (result.mixed) {
            return result.deformationRates.middleRows<3>(3 * c);
        }
        return contactDeformationJacobian(jac.contacts[static_cast<std::size_t>(c)], out.q, nc);
    };
    // The sensitivities need each contact's deformation again: kept from the force rates' loop.
    thread_local std::vector<Eigen::Matrix3d> deformations;
    deformations.resize(withSensitivities ? static_cast<std::size_t>(nc) : 0);
    for (int c = 0; c < nc; ++c) {
        const ContactJacobian& cj = jac.contacts[static_cast<std::size_t>(c)];
        if (withSensitivities) {
            deformations[static_cast<std::size_t>(c)] = deformation(c);
        }
        // f = tau_p + S_p q_dp and the normal force is -f_x: its rate is -(S_p J_c [I; Q^T]) row 0,
        // taken as (row 0 of S_p J_c) [I; Q^T] (the rows needed, not all of S_p times J_c [I; Q^T]).
        if (result.mixed) {
            out.normalForceRates.col(c) = -result.forceRates.row(3 * c).transpose();
        } else {
            out.normalForceRates.col(c) = -contactForceRate(cj, out.q, 0);
        }
        if (constrained) {
            // f_t = -f_y, the force the link applies to the object along y (as the normal force along x)
            out.tangentialForceRates.col(c) = result.mixed
                                                  ? Eigen::Vector3d(-result.forceRates.row(3 * c + 1).transpose())
                                                  : Eigen::Vector3d(-contactForceRate(cj, out.q, 1));
            out.frictionNeeded(c) = std::abs(cj.tangentialForce) / cj.normalForce;
        }
    }
    if (!withSensitivities) {
        return result;
    }
    for (int c = 0; c < nc; ++c) {
        const ContactJacobian& cj = jac.contacts[static_cast<std::size_t>(c)];
        const double fx = -cj.normalForce;
        Sensitivity s;
        s.finger = fingerIndex;
        s.joint = cj.ref.joint;
        s.contact = cj.ref.contact;
        // eqs. (34)-(36): dH/dkappa_o = f_x b_o b_o^T, dH/dkappa_f = f_x b_f b_f^T
        // Rolling and sticking contacts too: the cross term b u^T + u b^T of the general
        // dH/dkappa vanishes by the stationarity in the free alphas (rolling) or with b (sticking),
        // docs/analysis.md, "Contact models".
        s.kind = ParameterKind::KappaObject;
        s.coefficient = fx;
        s.direction = out.q.col(2 * c);
        sens.push_back(s);
        s.kind = ParameterKind::KappaFinger;
        s.direction = out.q.col(2 * c + 1);
        sens.push_back(s);
        const Eigen::Matrix3d& jm = deformations[static_cast<std::size_t>(c)];
        // dH/ds_p,rr = b b^T with b = (J_c [I; Q^T])^T e_r: the first-order surface deformation
        // per object displacement, with alpha and beta following (eq. (38), corrected).
        static constexpr ParameterKind kinds[3] = {ParameterKind::SurfaceStiffnessX, ParameterKind::SurfaceStiffnessY,
                                                   ParameterKind::SurfaceStiffnessZeta};
        s.coefficient = 1.0;
        for (int r = 0; r < 3; ++r) {
            if (cj.rigid[static_cast<std::size_t>(r)]) {
                continue; // no stiffness to change
            }
            s.kind = kinds[r];
            s.direction = jm.row(r).transpose();
            sens.push_back(s);
        }
    }
    for (int k = 0; k < n; ++k) {
        Sensitivity s;
        s.kind = ParameterKind::JointStiffness;
        s.finger = fingerIndex;
        s.joint = k;
        s.contact = -1;
        s.coefficient = 1.0;
        s.direction = out.q.col(2 * nc + k); // eq. (37): b_sa
        sens.push_back(s);
    }
    return result;
}

/// A bound on the distance from the base origin of every point the analysis places (bases, joint
/// origins, contacts, the object frame), m: lever arms are differences of such coordinates. A
/// link's length moves the joints after it only; the far end of the last link is no coordinate.
double coordinateReach(const Grasp& grasp)
{
    auto contactReach = [](const std::vector<Contact>& contacts) {
        double along = 0.0;
        for (const Contact& c : contacts) {
            along = std::max(along, std::abs(c.position) + std::abs(c.surfaceOffset));
        }
        return along;
    };
    // sqrt(x^2 + y^2), within an ulp of hypot's at a fraction of its cost, but where it overflows
    const auto distance = [](double x, double y) {
        const double d = std::sqrt(x * x + y * y);
        return d < std::numeric_limits<double>::infinity() ? d : std::hypot(x, y);
    };
    double reach = distance(grasp.objectPose.x, grasp.objectPose.y);
    for (const Finger& f : grasp.fingers) {
        double origin = distance(f.base.x, f.base.y); // of the joint being placed
        reach = std::max(reach, origin + contactReach(f.baseContacts));
        for (const Joint& j : f.joints) {
            if (j.type == JointType::Prismatic) {
                origin += std::abs(j.initialValue);
            }
            // The thickness is the layout's only: the mechanics place contacts by surface_offset.
            reach = std::max(reach, origin + contactReach(j.link.contacts));
            origin += std::abs(j.link.length);
        }
    }
    return reach;
}

/// Fills a.accuracy and says, in a.accuracy.warning, what costs the digits.
void estimateAccuracy(const Grasp& grasp, double solveRoundoff, double termSize, double size, double zeroBand,
                      double lambdaScale, Analysis& a)
{
    constexpr double eps = std::numeric_limits<double>::epsilon();
    const double reach = coordinateReach(grasp);
    const double geometry = reach / size; // lever arms keep log10(size / (eps reach)) digits
    const double fromSolve = eps * solveRoundoff;
    const double fromGeometry = eps * geometry * termSize;
    AnalysisAccuracy& acc = a.accuracy;
    acc.stiffnessError = fromSolve + fromGeometry;
    auto digitsOf = [&](double value) {
        if (!(acc.stiffnessError > 0.0)) {
            return 16.0;
        }
        return std::clamp(std::log10(std::abs(value) / acc.stiffnessError), 0.0, 16.0);
    };
    acc.digits = digitsOf(lambdaScale);
    acc.lambdaMinDigits = digitsOf(a.eigenvalues(0));
    // A lambda_1 that is zero within the verdict's tolerance (a marginal grasp) has no digits of
    // its own to lose; one outside it should keep a few.
    const bool lambdaMinShort = std::abs(a.eigenvalues(0)) > zeroBand && acc.lambdaMinDigits < 3.0;
    if (acc.digits >= accuracyWarningDigits && !lambdaMinShort) {
        return;
    }
    char head[160];
    std::snprintf(head, sizeof head,
                  "H^fs keeps about %.0f significant digits and lambda_1 about %.0f (rounding error up to %s)",
                  std::floor(acc.digits), std::floor(acc.lambdaMinDigits), formatNumber(acc.stiffnessError).c_str());
    std::string why;
    if (!std::isfinite(acc.stiffnessError)) {
        why = "a stiffness or force is too large for its rounding to be bounded in a double (a surface stiffness "
              "near 1e300?): use a smaller one, or make the axis rigid";
    } else if (fromGeometry >= fromSolve) {
        why = "the grasp lies up to " + formatNumber(reach) + " m from the base origin, " + formatNumber(geometry) +
              " times its own size of " + formatNumber(size) +
              " m, and every lever arm is a difference of such coordinates: put the base origin near the grasp";
    } else {
        why = "a finger's U_ww spans too many orders of magnitude (stiffnesses or curvatures far apart, such as a "
              "very stiff surface on a soft joint), and the Schur complement U_ee - U_ew U_ww^-1 U_we cancels";
    }
    acc.warning = std::string(head) + ": " + why;
}

/// The first rolling or sticking contact whose forces need more friction than it has, in words;
/// nullopt if none. Such a contact slips: its model, and the equilibrium, do not hold.
std::optional<std::string> firstSlippingContact(const Grasp& grasp, const Analysis& a)
{
    for (std::size_t i = 0; i < a.fingers.size(); ++i) {
        const FingerAnalysis& f = a.fingers[i];
        for (std::size_t c = 0; c < f.contacts.size(); ++c) {
            const ContactRef& ref = f.contacts[c];
            const Finger& finger = grasp.fingers[i];
            const Contact& contact = ref.joint < 0 ? finger.baseContacts[static_cast<std::size_t>(ref.contact)]
                                                   : finger.joints[static_cast<std::size_t>(ref.joint)]
                                                         .link.contacts[static_cast<std::size_t>(ref.contact)];
            if (contact.model == ContactModel::Sliding) {
                continue;
            }
            const double need = f.frictionNeeded(static_cast<Eigen::Index>(c));
            // The ratio of two stored numbers: a need equal to the coefficient holds.
            if (need > contact.friction * (1.0 + 1e-12)) {
                return contactPath(static_cast<int>(i), ref.joint, ref.contact) + ": its tangential force " +
                       formatNumber(contact.tangentialForce) + " N needs friction " + formatNumber(need) +
                       " (|f_t| / f_n), more than its coefficient " + formatNumber(contact.friction) +
                       ": the contact slips and the " + contactModelName(contact.model) + " equilibrium does not hold";
            }
        }
    }
    return std::nullopt;
}

/// The first finger result or sensitivity that is not finite, as a problem; nullopt if none.
std::optional<GraspProblem> firstNonFinite(const Analysis& a)
{
    // Built only when something overflows: a finite analysis (every drag event) allocates nothing here.
    const auto why = [] {
        return std::string(" is not finite: the parameters span more orders of magnitude than a double holds");
    };
    for (std::size_t i = 0; i < a.fingers.size(); ++i) {
        const FingerAnalysis& f = a.fingers[i];
        if (!allFiniteEntries(f.q) || !allFiniteEntries(f.jointTorques)) {
            const std::string path = fingerPath(static_cast<int>(i));
            return GraspProblem{ProblemKind::Degenerate, path, path + ": Q_i or a joint torque" + why()};
        }
    }
    for (const Sensitivity& s : a.sensitivities) {
        if (!std::isfinite(s.coefficient) || !s.direction.allFinite() || !s.eigenvalueDerivatives.allFinite()) {
            const std::string path = parameterPath(s);
            return GraspProblem{ProblemKind::Degenerate, path, path + ": the sensitivity of H^fs to it" + why()};
        }
    }
    return std::nullopt;
}

} // namespace

Analysis analyze(const Grasp& grasp, const AnalysisOptions& options)
{
    Analysis a;
    analyzeInto(grasp, options, a);
    return a;
}

void analyzeInto(const Grasp& grasp, const AnalysisOptions& options, Analysis& a)
{
    // Everything analyze() leaves at its default, with the storage of a's vectors, matrices and
    // strings kept for the next design.
    a.verdict = Verdict::Degenerate;
    a.reason.clear();
    a.wrench.setZero();
    a.stiffness.setZero();
    a.loadWrench.setZero();
    a.loadStiffness.setZero();
    a.eigenvalues.setZero();
    a.eigenvectors.setZero();
    a.immobilised = 0;
    a.inEquilibrium = false;
    a.accuracy.stiffnessError = 0.0;
    a.accuracy.digits = 16.0;
    a.accuracy.lambdaMinDigits = 16.0;
    a.accuracy.warning.clear();
    a.sensitivities.clear();
    a.problems = validateGrasp(grasp);
    if (!a.problems.empty()) {
        a.verdict = Verdict::Degenerate;
        a.reason = a.problems.front().message;
        a.fingers.clear();
        return;
    }
    const Transform2 objectPose = fromPose(grasp.objectPose);
    a.fingers.resize(grasp.fingers.size());
    if (options.sensitivities) {
        a.sensitivities.reserve(grasp.fingers.size() * 12);
    }
    int internalUnstableFinger = -1;
    double forceScale = 0.0;
    double lengthScale = 0.0;
    double solveRoundoff = 0.0;
    double termSize = 0.0;
    for (std::size_t i = 0; i < grasp.fingers.size(); ++i) {
        FingerResult r = analyzeFinger(grasp, static_cast<int>(i), objectPose, options.sensitivities, options.form,
                                       a.fingers[i], a.sensitivities);
        if (r.singular) {
            a.verdict = Verdict::Degenerate;
            a.problems.push_back({ProblemKind::Degenerate, fingerPath(static_cast<int>(i)), r.singularWhy});
            a.reason = r.singularWhy;
            a.sensitivities.clear();
            for (std::size_t j = i + 1; j < a.fingers.size(); ++j) {
                a.fingers[j] = FingerAnalysis{}; // as analyze() leaves the fingers it did not reach
            }
            return;
        }
        forceScale += r.forceSum;
        lengthScale = std::max(lengthScale, r.leverArm);
        solveRoundoff += r.solveRoundoff;
        termSize += r.termSize;
        if (a.fingers[i].internalNegativeModes > 0 && internalUnstableFinger < 0) {
            internalUnstableFinger = static_cast<int>(i);
        }
        a.wrench += a.fingers[i].wrench;       // eq. (33)
        a.stiffness += a.fingers[i].stiffness; // eq. (33)
    }
    if (grasp.load.any()) {
        const LoadTerms load = loadTerms(grasp);
        a.loadWrench = load.wrench;
        a.loadStiffness = load.stiffness;
        a.wrench += load.gradient;
        a.stiffness += load.stiffness;
        // The equilibrium tolerance scales with every force that must balance.
        forceScale += load.wrench.head<2>().norm() + std::abs(load.wrench.z()) / std::max(lengthScale, 1e-9);
        termSize += scaledNorm(load.stiffness);
    }
    if (!a.stiffness.allFinite() || !a.wrench.allFinite()) {
        a.verdict = Verdict::Degenerate;
        a.reason = "the stiffness matrix is not finite";
        a.problems.push_back({ProblemKind::Degenerate, "fingers", a.reason});
        a.sensitivities.clear();
        return;
    }
    // Rigid surfaces (docs/analysis.md, "Rigid surfaces"): the object displacements some finger
    // forbids at first order span the sum of the fingers' forbidden spaces; on the rest, the
    // allowed ones, H^fs is finite and decides at second order.
    int forbiddenColumns = 0;
    for (const FingerAnalysis& f : a.fingers) {
        forbiddenColumns += static_cast<int>(f.immobilised.cols());
    }
    Eigen::Matrix3d basis = Eigen::Matrix3d::Identity(); // allowed directions first, then forbidden
    if (forbiddenColumns > 0) {
        Eigen::Matrix<double, 3, Eigen::Dynamic> all(3, forbiddenColumns);
        int at = 0;
        for (const FingerAnalysis& f : a.fingers) {
            all.middleCols(at, f.immobilised.cols()) = f.immobilised;
            at += static_cast<int>(f.immobilised.cols());
        }
        const Eigen::JacobiSVD<Eigen::Matrix<double, 3, Eigen::Dynamic>> svd(all, Eigen::ComputeFullU);
        const Eigen::VectorXd& sigma = svd.singularValues();
        for (Eigen::Index k = 0; k < sigma.size(); ++k) {
            a.immobilised += sigma(k) > rigidRankTolerance * sigma(0) ? 1 : 0;
        }
        const Eigen::Matrix3d u = svd.matrixU();
        basis.leftCols(3 - a.immobilised) = u.rightCols(3 - a.immobilised);
        basis.rightCols(a.immobilised) = u.leftCols(a.immobilised);
    }
    const int allowedCount = 3 - a.immobilised;
    if (a.immobilised == 0) {
        symmetricEigen3(a.stiffness, a.eigenvalues, a.eigenvectors);
    } else {
        a.eigenvalues.setConstant(std::numeric_limits<double>::infinity());
        a.eigenvectors = basis;
        if (allowedCount > 0) {
            const Eigen::MatrixXd b = basis.leftCols(allowedCount);
            const Eigen::MatrixXd reduced = b.transpose() * a.stiffness * b;
            const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(reduced);
            a.eigenvalues.head(allowedCount) = eig.eigenvalues();
            a.eigenvectors.leftCols(allowedCount) = b * eig.eigenvectors();
        }
    }
    normaliseSigns(a.eigenvectors);
    for (Sensitivity& s : a.sensitivities) {
        for (int p = 0; p < 3; ++p) {
            const double proj = a.eigenvectors.col(p).dot(s.direction);
            // d lambda = v^T dH v; a direction immobilised at first order stays so
            s.eigenvalueDerivatives(p) = p < allowedCount ? s.coefficient * proj * proj : 0.0;
        }
    }
    // H^fs can be finite while Q_i or a sensitivity overflows (stiffnesses 1e300 apart):
    // no analysis rather than one with infinities in it.
    if (std::optional<GraspProblem> overflow = firstNonFinite(a)) {
        a.verdict = Verdict::Degenerate;
        a.reason = overflow->message;
        a.problems.push_back(std::move(*overflow));
        a.sensitivities.clear();
        return;
    }

    // Verdict (docs/analysis.md).
    const double tolForce = options.tolerances.relativeWrench * forceScale;
    const double tolMoment = tolForce * std::max(lengthScale, 1e-9);
    a.inEquilibrium =
        std::abs(a.wrench.x()) <= tolForce && std::abs(a.wrench.y()) <= tolForce && std::abs(a.wrench.z()) <= tolMoment;
    // The finite eigenvalues set the scale (a grasp immobilised in every direction has none: H^fs's).
    const double lambdaScale =
        allowedCount > 0 ? a.eigenvalues.head(allowedCount).cwiseAbs().maxCoeff() : scaledNorm(a.stiffness);
    const double tolLambda = options.tolerances.relativeEigenvalue * lambdaScale;
    const double lambdaMin = a.eigenvalues(0);
    estimateAccuracy(grasp, solveRoundoff + 3.0 * scaledNorm(a.stiffness), termSize, std::max(lengthScale, 1e-6),
                     tolLambda, lambdaScale, a);
    // The sign of lambda_1 is known when the rounding bound is below |lambda_1|; a zero within
    // tolerance is known when the bound is below the tolerance.
    const bool resolved = a.accuracy.stiffnessError < std::max(std::abs(lambdaMin), tolLambda);
    const std::optional<std::string> slip = firstSlippingContact(grasp, a);
    // A contact outside its friction cone is told first: with its forces as they are its rolling or
    // sticking cannot hold, balanced or not (a larger normal force may make it hold).
    if (slip) {
        a.verdict = Verdict::NotInEquilibrium;
        a.reason = *slip;
    } else if (!a.inEquilibrium) {
        a.verdict = Verdict::NotInEquilibrium;
        a.reason = "G^fs = (" + formatNumber(a.wrench.x()) + " N, " + formatNumber(a.wrench.y()) + " N, " +
                   formatNumber(a.wrench.z()) + " Nm) is not zero: the contact forces do not balance" +
                   (grasp.load.any() ? " the load" : "");
    } else if (internalUnstableFinger >= 0) {
        a.verdict = Verdict::Unstable;
        a.reason = fingerPath(internalUnstableFinger) + ": the finger is unstable by itself (U_ww has " +
                   std::to_string(a.fingers[static_cast<std::size_t>(internalUnstableFinger)].internalNegativeModes) +
                   " negative eigenvalue(s)): its contacts slide away or its joints give way";
    } else if (!resolved) {
        a.verdict = Verdict::Unresolved;
        a.reason = "the sign of lambda_1 = " + formatNumber(lambdaMin) + " is not known: " + a.accuracy.warning;
    } else if (a.immobilised == 3) {
        a.verdict = Verdict::Stable;
        a.reason = "G^fs = 0 and the rigid surfaces immobilise the object at first order: no displacement of it "
                   "keeps every rigid contact closed";
    } else if (a.immobilised > 0) {
        // Rimon and Burdick: what first order leaves free, second order decides.
        const double size = std::max(lengthScale, 1e-6);
        const std::string first = "the rigid surfaces immobilise the object at first order along " +
                                  std::to_string(a.immobilised) + " direction" + (a.immobilised > 1 ? "s" : "") +
                                  ", and on the " + std::to_string(allowedCount) + " they allow ";
        if (lambdaMin < -tolLambda) {
            a.verdict = Verdict::Unstable;
            a.reason = first + "H^fs has a negative eigenvalue, lambda_1 = " + formatNumber(lambdaMin) +
                       ": the object escapes at second order, " + describeDisplacement(a.eigenvectors.col(0), size);
        } else if (lambdaMin <= tolLambda) {
            a.verdict = Verdict::Marginal;
            a.reason = first + "H^fs is zero within tolerance, lambda_1 = " + formatNumber(lambdaMin) +
                       ": neither first nor second order decides whether it escapes, " +
                       describeDisplacement(a.eigenvectors.col(0), size);
        } else {
            a.verdict = Verdict::Stable;
            a.reason = "G^fs = 0; " + first + "H^fs is positive definite: immobilised at second order";
        }
    } else if (lambdaMin < -tolLambda) {
        a.verdict = Verdict::Unstable;
        a.reason = "H^fs has a negative eigenvalue, lambda_1 = " + formatNumber(lambdaMin);
    } else if (lambdaMin <= tolLambda) {
        a.verdict = Verdict::Marginal;
        a.reason = "the smallest eigenvalue of H^fs is zero within tolerance, lambda_1 = " + formatNumber(lambdaMin);
    } else {
        a.verdict = Verdict::Stable;
        a.reason = "G^fs = 0 and H^fs is positive definite";
    }
    if (a.verdict != Verdict::Unresolved && !a.accuracy.warning.empty()) {
        a.reason += " (" + a.accuracy.warning + ")";
    }
}

} // namespace prehensile
