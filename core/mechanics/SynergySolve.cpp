// The coupled solve of a hand with synergies (SynGrasp's model, docs/analysis.md, "Synergies"):
// the joint references follow q_ref = S z and each z_k sits behind a spring k_zk, so the fingers'
// internal coordinates meet the synergy coordinates dz and H^fs is no longer the sum of the
// fingers' Schur complements. Written beside the per-finger kernels, not inside them: a hand
// without synergies never comes here and keeps its solve bit for bit.

#include "mechanics/detail/SynergySolve.h"

#include "mechanics/ContactJacobian.h"
#include "mechanics/detail/FingerSolve.h"
#include "model/JointCoupling.h"
#include "model/PartPath.h"
#include "model/Synergies.h"

#include <Eigen/Cholesky>
#include <cmath>

namespace prehensile::detail {

namespace {

/// The flexible synergies (k_z finite): the coordinates dz runs over. A rigid one is held.
std::vector<int> flexibleSynergies(const Synergies& s)
{
    std::vector<int> out;
    for (std::size_t k = 0; k < s.stiffness.size(); ++k) {
        if (!isRigidSynergy(s.stiffness[k])) {
            out.push_back(static_cast<int>(k));
        }
    }
    return out;
}

/// One finger condensed onto (eps, dz): A_i, and X = U_ww^-1 [U_we B_z] over the free coordinates
/// with the basis T (identity when every contact slides) to lift it back to w.
struct CondensedFinger {
    Eigen::MatrixXd a; ///< (3 + nz) square
    Eigen::MatrixXd x; ///< m_free x (3 + nz)
    Eigen::MatrixXd t; ///< m x m_free; empty when every coordinate is free (T = I)
    bool constrained = false;
    double termSize = 0.0;
    double solveRoundoff = 0.0;
};

bool condenseFinger(const Finger& finger, const FingerJacobians& jac, const Eigen::MatrixXd& s, CondensedFinger& out,
                    std::string& why, int fingerIndex)
{
    const int nc = static_cast<int>(jac.contacts.size());
    const int n = static_cast<int>(finger.joints.size());
    const int m = 2 * nc + n;
    const int nz = static_cast<int>(s.cols());
    // Storage kept per thread: analyze() runs on every drag event, and at these sizes the
    // allocations, not the arithmetic, would cost the time.
    thread_local Eigen::MatrixXd u, kq, b, bf, uww, scaledB;
    thread_local Eigen::VectorXd scale;
    thread_local Eigen::LDLT<Eigen::MatrixXd> ldlt;
    resizeTo(u, 3 + m, 3 + m);
    assembleEnergyHessianInto(finger, jac, u);
    kq = jointStiffnessMatrix(finger);
    out.constrained = hasConstrainedContacts(jac);
    if (out.constrained) {
        out.t = freeCoordinateBasis(jac, m);
    }
    const int mf = out.constrained ? static_cast<int>(out.t.cols()) : m;
    b.setZero(m, 3 + nz); // [U_we B_z]
    b.leftCols(3) = u.bottomLeftCorner(m, 3);
    b.bottomRightCorner(n, nz).noalias() = -kq * s; // d^2/d beta d dz of 1/2 (beta - S dz)^T K_q (beta - S dz)
    out.a.setZero(3 + nz, 3 + nz);
    out.a.topLeftCorner<3, 3>() = u.topLeftCorner<3, 3>();
    out.a.bottomRightCorner(nz, nz).noalias() = s.transpose() * kq * s;
    if (mf == 0) {
        out.x.resize(0, 3 + nz);
        out.termSize = out.a.norm();
        out.solveRoundoff = 3.0 * out.termSize;
        return true;
    }
    if (out.constrained) {
        bf.noalias() = out.t.transpose() * b;
        uww.noalias() = out.t.transpose() * u.bottomRightCorner(m, m) * out.t;
    } else {
        bf = b;
        uww = u.bottomRightCorner(m, m);
    }
    // Jacobi scaling, so that the singularity test sees the geometry, not the units: the ratio of
    // the smallest to the largest pivot of the scaled matrix, as the per-finger solves take it
    scale.resize(mf);
    for (int k = 0; k < mf; ++k) {
        const double d = std::abs(uww(k, k));
        scale(k) = d > 0.0 ? 1.0 / std::sqrt(d) : 1.0;
    }
    uww = scale.asDiagonal() * uww * scale.asDiagonal();
    ldlt.compute(uww);
    const double pivots = ldlt.info() == Eigen::Success
                              ? ldlt.vectorD().cwiseAbs().minCoeff() / ldlt.vectorD().cwiseAbs().maxCoeff()
                              : 0.0;
    if (!(pivots > singularRcond)) {
        why = fingerPath(fingerIndex) + ": the finger has a free motion (U_ww is singular)";
        return false;
    }
    scaledB = scale.asDiagonal() * bf;
    out.x = ldlt.solve(scaledB);
    out.x = scale.asDiagonal() * out.x;
    out.a.noalias() -= bf.transpose() * out.x;
    const double xb = bf.norm() * out.x.norm();
    out.termSize = out.a.norm() + xb;
    out.solveRoundoff = static_cast<double>(3 + nz + mf) * (out.a.norm() + xb / pivots);
    return true;
}

} // namespace

Eigen::MatrixXd synergyRows(const Grasp& grasp, int finger)
{
    const Synergies& syn = grasp.synergies;
    const int n = static_cast<int>(grasp.fingers[static_cast<std::size_t>(finger)].joints.size());
    const int row = handJointRow(grasp, finger, 0);
    Eigen::MatrixXd s(n, static_cast<Eigen::Index>(syn.count()));
    for (int a = 0; a < n; ++a) {
        for (std::size_t k = 0; k < syn.count(); ++k) {
            s(a, static_cast<Eigen::Index>(k)) = syn.matrix[static_cast<std::size_t>(row + a)][k];
        }
    }
    return s;
}

SynergyCoupling synergyCoupling(const Grasp& grasp, const std::vector<FingerJacobians>& jacobians)
{
    SynergyCoupling out;
    const std::vector<int> flexible = flexibleSynergies(grasp.synergies);
    const int nz = static_cast<int>(flexible.size());
    const std::size_t fingers = grasp.fingers.size();
    out.rates = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(grasp.synergies.count()), 3);
    out.q.resize(fingers);
    out.springDirections.resize(fingers);
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(3 + nz, 3 + nz);
    thread_local std::vector<CondensedFinger> condensed; // storage reused from one analysis to the next
    thread_local std::vector<Eigen::MatrixXd> rows;
    condensed.resize(fingers);
    rows.resize(fingers);
    for (std::size_t i = 0; i < fingers; ++i) {
        const Finger& finger = grasp.fingers[i];
        const FingerJacobians& jac = jacobians[i];
        for (const ContactJacobian& cj : jac.contacts) {
            if (cj.rigid[0] || cj.rigid[1] || cj.rigid[2]) {
                out.why = "synergies: a hand with synergies and rigid surfaces (" +
                          contactPath(static_cast<int>(i), cj.ref.joint, cj.ref.contact) +
                          ") is not analysed yet; give the surface a finite stiffness";
                return out;
            }
        }
        const Eigen::MatrixXd all = synergyRows(grasp, static_cast<int>(i));
        rows[i].resize(all.rows(), nz);
        for (int k = 0; k < nz; ++k) {
            rows[i].col(k) = all.col(flexible[static_cast<std::size_t>(k)]);
        }
        if (!condenseFinger(finger, jac, rows[i], condensed[i], out.why, static_cast<int>(i))) {
            return out;
        }
        a += condensed[i].a;
        out.termSize += condensed[i].termSize;
        out.solveRoundoff += condensed[i].solveRoundoff;
    }
    for (int k = 0; k < nz; ++k) {
        a(3 + k, 3 + k) += grasp.synergies.stiffness[static_cast<std::size_t>(flexible[static_cast<std::size_t>(k)])];
    }
    Eigen::MatrixXd r = Eigen::MatrixXd::Zero(nz, 3); // d dz / d eps over the flexible synergies
    if (nz > 0) {
        // A_zz = P^T L D L^T P (pivoted): D's signs are A_zz's inertia (Sylvester), its smallest
        // pivot against the largest the singularity test
        const Eigen::LDLT<Eigen::MatrixXd> ldlt(a.bottomRightCorner(nz, nz));
        const Eigen::VectorXd d = ldlt.vectorD();
        const double largest = d.cwiseAbs().maxCoeff();
        const double smallest = d.cwiseAbs().minCoeff();
        if (ldlt.info() != Eigen::Success || !(smallest > 1e-11 * largest)) {
            out.why = "synergies: the hand has a free motion along its synergies (the condensed synergy stiffness "
                      "is singular, smallest pivot " +
                      formatNumber(smallest) + " Nm/rad); check synergies.stiffness and the contacts";
            return out;
        }
        out.negativeModes = static_cast<int>((d.array() < 0.0).count());
        // dz = -A_zz^-1 A_ze eps
        r = -ldlt.solve(Eigen::MatrixXd(a.bottomLeftCorner(nz, 3)));
        out.correction = a.topRightCorner(3, nz) * r;
        out.correction = 0.5 * (out.correction + out.correction.transpose()).eval();
        const double azeNorm = a.bottomLeftCorner(nz, 3).norm();
        out.solveRoundoff += static_cast<double>(3 + nz) * (azeNorm * azeNorm / smallest);
        out.termSize += azeNorm * r.norm();
        for (int k = 0; k < nz; ++k) {
            out.rates.row(flexible[static_cast<std::size_t>(k)]) = r.row(k);
        }
    }
    for (std::size_t i = 0; i < fingers; ++i) {
        const CondensedFinger& c = condensed[i];
        const int n = static_cast<int>(grasp.fingers[i].joints.size());
        const Eigen::Index free = c.constrained ? c.t.cols() : c.x.rows();
        Eigen::MatrixXd wFree = Eigen::MatrixXd::Zero(free, 3); // d w_free / d eps
        if (c.x.rows() > 0) {
            wFree = -c.x.leftCols(3) - c.x.rightCols(nz) * r;
        }
        // eq. (30) with the synergies following
        out.q[i] = c.constrained ? Eigen::MatrixXd((c.t * wFree).transpose()) : Eigen::MatrixXd(wFree.transpose());
        out.springDirections[i] = out.q[i].rightCols(n) - (rows[i] * r).transpose();
    }
    out.solved = true;
    return out;
}

bool hasFlexibleSynergies(const Grasp& grasp)
{
    for (const double kz : grasp.synergies.stiffness) {
        if (!isRigidSynergy(kz)) {
            return true;
        }
    }
    return false;
}

bool coupleSynergies(const Grasp& grasp, const Transform2& objectPose, bool withSensitivities, Analysis& a,
                     double& solveRoundoff, double& termSize, int& negativeModes)
{
    // One set of Jacobians per thread, as the per-finger solves keep theirs
    thread_local std::vector<FingerJacobians> jacobians;
    jacobians.resize(grasp.fingers.size());
    for (std::size_t i = 0; i < grasp.fingers.size(); ++i) {
        fingerJacobiansInto(grasp.fingers[i], objectPose, jacobians[i]);
    }
    const SynergyCoupling c = synergyCoupling(grasp, jacobians);
    if (!c.solved) {
        a.verdict = Verdict::Degenerate;
        a.problems.push_back({ProblemKind::Degenerate, "synergies", c.why});
        a.reason = c.why;
        a.sensitivities.clear();
        return false;
    }
    a.stiffness += c.correction;
    solveRoundoff += c.solveRoundoff;
    termSize += c.termSize;
    negativeModes = c.negativeModes;
    thread_local std::vector<Eigen::Matrix3d> deformations;
    for (std::size_t i = 0; i < grasp.fingers.size(); ++i) {
        const Finger& finger = grasp.fingers[i];
        FingerAnalysis& f = a.fingers[i];
        const FingerJacobians& jac = jacobians[i];
        const int nc = static_cast<int>(jac.contacts.size());
        const int n = static_cast<int>(finger.joints.size());
        f.q = c.q[i];
        deformations.resize(static_cast<std::size_t>(nc));
        for (int k = 0; k < nc; ++k) {
            const ContactJacobian& cj = jac.contacts[static_cast<std::size_t>(k)];
            f.normalForceRates.col(k) = -contactForceRate(cj, f.q, 0);
            if (f.tangentialForceRates.cols() == nc) {
                f.tangentialForceRates.col(k) = -contactForceRate(cj, f.q, 1);
            }
            if (withSensitivities) {
                deformations[static_cast<std::size_t>(k)] = contactDeformationJacobian(cj, f.q, nc);
            }
        }
        if (withSensitivities) {
            FingerAnalysis springs; // the beta columns as the springs deform
            springs.q = f.q;
            springs.q.rightCols(n) = c.springDirections[i];
            appendSensitivities(finger, static_cast<int>(i), jac, springs, deformations, n, a.sensitivities);
        }
    }
    for (std::size_t k = 0; k < grasp.synergies.count() && withSensitivities; ++k) {
        if (isRigidSynergy(grasp.synergies.stiffness[k])) {
            continue; // held: no stiffness to change
        }
        Sensitivity s;
        s.kind = ParameterKind::SynergyStiffness;
        s.finger = -1;
        s.index = static_cast<int>(k);
        s.coefficient = 1.0;
        s.direction = c.rates.row(static_cast<Eigen::Index>(k)).transpose();
        a.sensitivities.push_back(s);
    }
    return true;
}

} // namespace prehensile::detail
