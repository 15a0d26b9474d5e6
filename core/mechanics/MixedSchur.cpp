// The compliance (mixed) form of a finger: the surface forces as unknowns beside w, rigid axes as
// constraints, their rank decisions, and the inertia of the saddle-point matrix.

#include "mechanics/detail/FingerSolve.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <vector>

namespace prehensile::detail {

namespace {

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

} // namespace prehensile::detail
