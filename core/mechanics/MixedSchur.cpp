// The compliance (mixed) form of a finger: the surface forces as unknowns beside w, rigid axes as
// constraints, their rank decisions, and the inertia of the saddle-point matrix.

#include "mechanics/detail/BunchKaufman.h"
#include "mechanics/detail/FingerSolve.h"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>

namespace prehensile::detail {

namespace {

/// Fingers up to this many variables z = (eps, w), and this many contact rows (three a contact),
/// are solved in the compliance form without the heap.
constexpr int mixedSmallZ = 24;
constexpr int mixedSmallRows = 24;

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

/// The matrices of one finger's compliance form, at most MaxZ variables z = (eps, w), MaxC
/// contact rows (3 per contact) and MaxR unknowns (w, f) of the saddle-point system: sizes the
/// compiler knows, so that nothing goes to the heap (Eigen::Dynamic: any size, on the heap).
template <int MaxZ, int MaxC, int MaxR> struct MixedSystem {
    template <int Rows, int Cols> using Max = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, Rows, Cols>;
    using Indices = Eigen::Matrix<int, Eigen::Dynamic, 1, 0, MaxC, 1>;

    Max<MaxZ, MaxZ> k0;                                              ///< K_0 over (eps, w_free)
    Max<MaxC, MaxZ> j;                                               ///< every contact row of J over (eps, w_free)
    Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, MaxC> compliance; ///< C of contact c at columns 3c..3c+2
    Indices freeRows;                                                ///< the deforming axes' rows of j
    Indices rigidRows;                                               ///< the rigid axes' rows of j
    int m = 0;                                                       ///< dim w_free
    // The rank decisions of the rigid rows
    Max<MaxC, MaxZ> jr; ///< the rigid rows, each of unit length
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, MaxC, 1> rowLength;
    Max<MaxC, MaxC> keep;                                  ///< U: the independent combinations kept
    Eigen::Matrix3d allowed = Eigen::Matrix3d::Identity(); ///< B (3 x d): the displacements allowed
    int d = 3;
};

/// K_0, J and the contacts' compliances of the finger, over w_free = T^-1 w where a basis T is given.
template <class System>
void assembleMixed(const Finger& finger, const FingerJacobians& jac, int fullSize, const Eigen::MatrixXd* basis,
                   System& s)
{
    const int nc = static_cast<int>(jac.contacts.size());
    const int nz = 3 + fullSize;
    s.k0.setZero(nz, nz);
    assembleEnergyHessianInto(finger, jac, s.k0, false);
    s.j.setZero(3 * nc, nz);
    for (int c = 0; c < nc; ++c) {
        const ContactJacobian& cj = jac.contacts[static_cast<std::size_t>(c)];
        for (int col = 0; col < cj.count; ++col) {
            s.j.template block<3, 1>(3 * c, cj.index[static_cast<std::size_t>(col)]) += cj.twists.col(col);
        }
    }
    s.m = fullSize;
    if (basis != nullptr) {
        s.m = static_cast<int>(basis->cols());
        decltype(s.k0) tz = decltype(s.k0)::Zero(nz, 3 + s.m);
        tz.template topLeftCorner<3, 3>().setIdentity();
        tz.bottomRightCorner(fullSize, s.m) = *basis;
        // Coefficient by coefficient: T's columns hold at most two entries, each +-1, so every sum
        // has at most two nonzero terms and is the same in any order; the blocked product Eigen
        // would take at these sizes costs more than the sums.
        const decltype(s.k0) tk = tz.transpose().lazyProduct(s.k0);
        s.k0 = tk.lazyProduct(tz);
        s.j = s.j.lazyProduct(tz).eval();
    }
    s.compliance.resize(3, 3 * nc);
    s.freeRows.resize(3 * nc);
    s.rigidRows.resize(3 * nc);
    int nf = 0;
    int nr = 0;
    for (int c = 0; c < nc; ++c) {
        const ContactJacobian& cj = jac.contacts[static_cast<std::size_t>(c)];
        s.compliance.template middleCols<3>(3 * c) = surfaceCompliance(cj);
        for (int a = 0; a < 3; ++a) {
            if (cj.rigid[static_cast<std::size_t>(a)]) {
                s.rigidRows(nr++) = 3 * c + a;
            } else {
                s.freeRows(nf++) = 3 * c + a;
            }
        }
    }
    s.freeRows.conservativeResize(nf);
    s.rigidRows.conservativeResize(nr);
}

/// The rigid rows, each scaled to unit length (D^-1 J_R), their rank over w and what it forbids:
/// out.immobilised, B and U (docs/analysis.md, "Rigid surfaces").
template <class System> void decideRigidRank(System& s, FingerAnalysis& out)
{
    const int nr = static_cast<int>(s.rigidRows.size());
    const int m = s.m;
    s.jr.resize(nr, 3 + m);
    s.rowLength.setOnes(nr);
    for (int k = 0; k < nr; ++k) {
        s.jr.row(k) = s.j.row(s.rigidRows(k));
        const double length = s.jr.row(k).norm();
        if (length > 0.0) {
            s.rowLength(k) = length;
            s.jr.row(k) /= length;
        }
    }
    s.keep.setIdentity(nr, nr);
    s.allowed.setIdentity();
    s.d = 3;
    resizeTo(out.immobilised, 3, 0);
    if (nr == 0) {
        return;
    }
    using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, decltype(s.jr)::MaxRowsAtCompileTime,
                               decltype(s.jr)::MaxColsAtCompileTime>;
    Rows jrw = s.jr.rightCols(m);
    for (int k = 0; k < m; ++k) {
        const double length = jrw.col(k).norm();
        if (length > 0.0) {
            jrw.col(k) /= length;
        }
    }
    int p = 0;
    decltype(s.keep) u = decltype(s.keep)::Identity(nr, nr);
    if (m > 0) {
        const Eigen::JacobiSVD<Rows> svd(jrw, Eigen::ComputeFullU);
        const auto& sigma = svd.singularValues();
        for (Eigen::Index k = 0; k < sigma.size(); ++k) {
            p += sigma(k) > rigidRankTolerance * sigma(0) && sigma(0) > 0.0 ? 1 : 0;
        }
        u = svd.matrixU();
    }
    if (p < nr) {
        using Forbidding = Eigen::Matrix<double, Eigen::Dynamic, 3, 0, decltype(s.jr)::MaxRowsAtCompileTime, 3>;
        const Forbidding forbidding = u.rightCols(nr - p).transpose() * s.jr.leftCols(3); // N^T J_R,eps
        const Eigen::JacobiSVD<Forbidding> svd(forbidding, Eigen::ComputeFullV);
        const auto& sigma = svd.singularValues();
        int forbidden = 0;
        for (Eigen::Index k = 0; k < sigma.size(); ++k) {
            forbidden += sigma(k) > rigidRankTolerance ? 1 : 0;
        }
        const Eigen::Matrix3d v = svd.matrixV();
        out.immobilised = v.leftCols(forbidden);
        s.d = 3 - forbidden;
        s.allowed.leftCols(s.d) = v.rightCols(s.d);
        s.keep = u.leftCols(p);
    }
}

/// Ruiz equilibration of the symmetric m: scaled = D m D with D = diag(scale), each row of scaled
/// of largest entry near 1 (N/m beside m/N, rad beside m). Ten sweeps, row after row, as Ruiz's
/// method takes them; the largest entry of row k of D |m| D is read from column k of |m| (m is
/// symmetric), a product per entry instead of rescaling the whole row and column at every step.
/// Only the nonzero entries are read: the largest of the others' products is the same (all are
/// >= 0), and a step then waits only on the steps of the rows its column meets, so that rows
/// which meet no other (the forces of different contacts, the alphas of different contacts)
/// have their square roots and divisions overlap instead of waiting on each other's.
template <class Matrix, class Vector> void equilibrate(const Matrix& m, Vector& scale, Matrix& scaled)
{
    const int r = static_cast<int>(m.rows());
    constexpr int maxEntries = Matrix::MaxSizeAtCompileTime;
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, maxEntries, 1> value(r * r);
    Eigen::Matrix<int, Eigen::Dynamic, 1, 0, maxEntries, 1> row(r * r);
    Eigen::Matrix<int, Eigen::Dynamic, 1, 0, Matrix::MaxColsAtCompileTime, 1> end(r);
    int entries = 0;
    for (int k = 0; k < r; ++k) {
        for (int i = 0; i < r; ++i) {
            const double v = std::abs(m(i, k));
            if (v != 0.0) {
                value(entries) = v;
                row(entries++) = i;
            }
        }
        end(k) = entries;
    }
    scale.setOnes(r);
    for (int it = 0; it < 10; ++it) {
        int at = 0;
        for (int k = 0; k < r; ++k) {
            double big = 0.0;
            for (; at < end(k); ++at) {
                big = std::max(big, value(at) * scale(row(at)));
            }
            big *= scale(k);
            if (big > 0.0) {
                scale(k) *= 1.0 / std::sqrt(big);
            }
        }
    }
    scaled = scale.asDiagonal() * m * scale.asDiagonal();
}

/// mixedSchurComplement at sizes up to MaxZ, MaxC, MaxR (see MixedSystem).
template <int MaxZ, int MaxC, int MaxR>
bool mixedSchurComplementUpTo(const Finger& finger, const FingerJacobians& jac, int fullSize,
                              const Eigen::MatrixXd* basis, FingerAnalysis& out, double& rcond, FingerResult& result)
{
    using RMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, MaxR, MaxR>;
    using RBlock = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, MaxR, 3>;
    using RVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, MaxR, 1>;
    using CMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, MaxC, MaxZ>;
    const int nc = static_cast<int>(jac.contacts.size());
    MixedSystem<MaxZ, MaxC, MaxR> s;
    assembleMixed(finger, jac, fullSize, basis, s);
    decideRigidRank(s, out);
    const int m = s.m;
    const int d = s.d;
    const int nf = static_cast<int>(s.freeRows.size());
    const int nr = static_cast<int>(s.rigidRows.size());
    const auto b = s.allowed.leftCols(d);
    const int np = static_cast<int>(s.keep.cols());
    const int r = m + nf + np;
    // The constraint rows of the saddle-point system: the deforming axes, then U^T D^-1 J_R.
    CMatrix jc(nf + np, 3 + m);
    for (int k = 0; k < nf; ++k) {
        jc.row(k) = s.j.row(s.freeRows(k));
    }
    if (np > 0) {
        jc.bottomRows(np) = s.keep.transpose() * s.jr;
    }
    RMatrix mrr = RMatrix::Zero(r, r);
    mrr.topLeftCorner(m, m) = s.k0.bottomRightCorner(m, m);
    mrr.topRightCorner(m, nf + np) = jc.rightCols(m).transpose();
    mrr.bottomLeftCorner(nf + np, m) = jc.rightCols(m);
    for (int k = 0; k < nf; ++k) {
        const int rowK = s.freeRows(k);
        for (int l = 0; l < nf; ++l) {
            const int rowL = s.freeRows(l);
            if (rowK / 3 == rowL / 3) {
                mrr(m + k, m + l) = -s.compliance(rowK % 3, rowL);
            }
        }
    }
    RBlock mre(r, d);
    mre.topRows(m) = s.k0.bottomLeftCorner(m, 3) * b;
    mre.bottomRows(nf + np) = jc.leftCols(3) * b;
    using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3, 3>;
    const Small kee = b.transpose() * s.k0.template topLeftCorner<3, 3>() * b;
    RVector scale;
    RMatrix scaled;
    equilibrate(mrr, scale, scaled);
    // One symmetric indefinite factorisation decides the singularity (its rcond is FullPivLU's
    // estimate, of the same matrix), solves, and counts the negative eigenvalues (Sylvester).
    RBlock x = RBlock::Zero(r, d); // M_rr^-1 M_re
    int negative = 0;
    if (r > 0) {
        BunchKaufman<MaxR> ldlt;
        const bool factored = ldlt.compute(scaled);
        rcond = factored ? ldlt.rcond() : 0.0;
        if (!factored || !(rcond > mixedSingularRcond)) {
            return false;
        }
        if (d > 0) { // immobilised in every direction: nothing to solve for
            x = scale.asDiagonal() * mre;
            ldlt.solveInPlace(x);
            x = scale.asDiagonal() * x;
        }
        negative = ldlt.negativeEigenvalues();
    } else {
        rcond = 1.0;
    }
    const Small hAllowed = kee - mre.transpose() * x;
    const Eigen::Matrix3d h = b * hAllowed * b.transpose();
    out.stiffness = 0.5 * (h + h.transpose());
    // w = -X_w s with s = B^T eps: Q_i = -(T X_w B^T)^T.
    const Eigen::Matrix<double, Eigen::Dynamic, 3, 0, MaxZ, 3> xw = x.topRows(m) * b.transpose();
    if (basis != nullptr) {
        out.q = -(*basis * xw).transpose();
    } else {
        out.q = -xw.transpose();
    }
    // [w; f] = -M_rr^-1 M_re s: d f / d eps = -X_f B^T on the deforming rows; the rigid rows' forces
    // are D^-1 U lambda (their Lagrangian term lambda^T U^T D^-1 J_R z); and q = C f.
    result.forceRates.setZero(3 * nc, 3);
    for (int k = 0; k < nf; ++k) {
        result.forceRates.row(s.freeRows(k)) = -x.row(m + k) * b.transpose();
    }
    if (np > 0) {
        const Eigen::Matrix<double, Eigen::Dynamic, 3, 0, MaxC, 3> rigidRates =
            -(s.keep * x.bottomRows(np)) * b.transpose();
        for (int k = 0; k < nr; ++k) {
            result.forceRates.row(s.rigidRows(k)) = rigidRates.row(k) / s.rowLength(k);
        }
    }
    resizeTo(result.deformationRates, 3 * nc, 3);
    for (int c = 0; c < nc; ++c) {
        result.deformationRates.template middleRows<3>(3 * c) =
            s.compliance.template middleCols<3>(3 * c) * result.forceRates.template middleRows<3>(3 * c);
    }
    // Inertia: eliminating the deforming axes' forces (-C_FF) leaves U_ww over them, bordered by
    // the p kept rigid rows; by Haynsworth and the inertia of a bordered matrix, U_ww on the
    // constraints' null space has the negative eigenvalues of M_rr less nf + p.
    out.internalNegativeModes = r > 0 ? std::max(0, negative - (nf + np)) : 0;
    const double keeNorm = scaledNorm(kee);
    const double xb = scaledNorm(x) * scaledNorm(mre);
    result.termSize = keeNorm + xb;
    result.solveRoundoff = static_cast<double>(3 + r) * (keeNorm + xb / rcond);
    result.mixed = true;
    out.complianceForm = true;
    return true;
}

} // namespace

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
/// rates are those of eps = B s on E_i. Solved by the symmetric indefinite L D L^T (Bunch-Kaufman)
/// after Ruiz equilibration. False when M_rr is singular.
bool mixedSchurComplement(const Finger& finger, const FingerJacobians& jac, int fullSize, const Eigen::MatrixXd* basis,
                          FingerAnalysis& out, double& rcond, FingerResult& result)
{
    const int rows = 3 * static_cast<int>(jac.contacts.size());
    if (3 + fullSize <= mixedSmallZ && rows <= mixedSmallRows) {
        return mixedSchurComplementUpTo<mixedSmallZ, mixedSmallRows, mixedSmallZ + mixedSmallRows>(
            finger, jac, fullSize, basis, out, rcond, result);
    }
    return mixedSchurComplementUpTo<Eigen::Dynamic, Eigen::Dynamic, Eigen::Dynamic>(finger, jac, fullSize, basis, out,
                                                                                    rcond, result);
}

} // namespace prehensile::detail
