// analyze() and analyzeInto(): each finger's solve (in the stiffness form, condensed or general,
// or in the compliance form), their sum, the rigid surfaces' first-order decision, and the verdict.

#include "mechanics/Analysis.h"
#include "model/Tolerances.h"

#include "mechanics/Actuation.h"

#include "geometry/Kinematics.h"
#include "mechanics/ContactJacobian.h"
#include "mechanics/FirstOrderMotion.h"
#include "mechanics/Load.h"
#include "mechanics/SymmetricEigen3.h"
#include "mechanics/detail/FingerSolve.h"
#include "mechanics/detail/SynergySolve.h"
#include "model/Finite.h"
#include "model/JointCoupling.h"
#include "model/PartPath.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace prehensile {

using namespace detail;

namespace {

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

/// The sensitivities of H_i to the finger's coupling (version 8), eq. (37) generalised: dH/dK_q =
/// Q_b (dK_q) Q_b^T with Q_b the betas' columns of Q_i. An entry [a][b] of joint_stiffness moved
/// with its mirror gives q_a q_b^T + q_b q_a^T (q_a q_a^T on the diagonal); a tendon's k_t gives
/// (Q_b r)(Q_b r)^T.
void appendCouplingSensitivities(const Finger& finger, int fingerIndex, const FingerAnalysis& out, int nc, int n,
                                 std::vector<Sensitivity>& sens)
{
    Sensitivity s;
    s.finger = fingerIndex;
    s.contact = -1;
    if (!finger.jointStiffness.empty()) {
        s.kind = ParameterKind::JointCoupling;
        for (int a = 0; a < n; ++a) {
            for (int b = a; b < n; ++b) {
                s.joint = a;
                s.index = b;
                s.coefficient = a == b ? 1.0 : 2.0;
                s.direction = out.q.col(2 * nc + a);
                s.pairedDirection = a == b ? Eigen::Vector3d::Zero() : Eigen::Vector3d(out.q.col(2 * nc + b));
                sens.push_back(s);
            }
        }
    }
    s.kind = ParameterKind::TendonStiffness;
    s.joint = 0;
    s.coefficient = 1.0;
    s.pairedDirection.setZero();
    for (std::size_t t = 0; t < finger.tendons.size(); ++t) {
        const Tendon& tendon = finger.tendons[t];
        s.index = static_cast<int>(t);
        s.direction.setZero();
        for (int k = 0; k < n; ++k) {
            s.direction += tendon.radii[static_cast<std::size_t>(k)] * out.q.col(2 * nc + k);
        }
        sens.push_back(s);
    }
}

} // namespace

namespace detail {

/// The sensitivities of H_i to the finger's parameters, eqs. (34)-(38), from Q_i and each
/// contact's deformation J_c [I; Q^T].
void appendSensitivities(const Finger& finger, int fingerIndex, const FingerJacobians& jac, const FingerAnalysis& out,
                         const std::vector<Eigen::Matrix3d>& deformations, int n, std::vector<Sensitivity>& sens)
{
    const int nc = static_cast<int>(jac.contacts.size());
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
    appendCouplingSensitivities(finger, fingerIndex, out, nc, n, sens);
}

} // namespace detail

namespace {

/// The free-coordinate basis T of a finger with rolling or sticking contacts, in storage kept per
/// thread (reached only by such fingers: a finger whose contacts all slide touches none of it).
const Eigen::MatrixXd& freeBasisOf(const FingerJacobians& jac, int m)
{
    thread_local Eigen::MatrixXd basis;
    freeCoordinateBasisInto(jac, m, basis);
    return basis;
}

/// Assembles U_zz of one finger (z = eps, w) from its contacts and joints, then the Schur
/// complement, eqs. (30)-(31); in the compliance form where the stiffness form would lose digits.
FingerResult analyzeFinger(const Grasp& grasp, int fingerIndex, const Transform2& objectPose, bool withSensitivities,
                           SolveForm form, FingerAnalysis& out, std::vector<Sensitivity>& sens)
{
    const Finger& finger = grasp.fingers[static_cast<std::size_t>(fingerIndex)];
    // out may hold an earlier design's finger (analyzeInto): what some paths leave unset is reset.
    out.internalNegativeModes = 0;
    out.forcesFromActuation = false;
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
    const Eigen::MatrixXd* free = constrained ? &freeBasisOf(jac, m) : nullptr;
    bool solved = false;
    resizeTo(out.immobilised, 3, 0);
    if (form != SolveForm::Compliance && !rigid) {
        // The common case, a finger whose contacts all slide and whose U_ww is positive definite:
        // condensed contact by contact. Anything else (rolling or sticking, indefinite, singular):
        // the general path.
        solved = free == nullptr && condensedSlidingSolve(finger, jac, out, rcond, result) == FixedSolve::Solved;
        if (!solved) {
            solved = schurComplement(finger, jac, m, free, out, rcond, result);
        }
    }
    // The stiffness form loses the digits of U_ww's spread (a stiff S_p on soft joints): where it
    // keeps fewer than 10 of H_i's, or calls U_ww singular, the compliance form decides.
    constexpr double unitRoundoff = std::numeric_limits<double>::epsilon();
    if (form == SolveForm::Compliance || rigid ||
        (form == SolveForm::Automatic &&
         (!solved ||
          unitRoundoff * result.solveRoundoff > tolerances::stiffnessFormDigits * scaledNorm(out.stiffness)))) {
        double mixedRcond = 0.0;
        if (!solved) {
            // Nothing of the stiffness form to keep: the compliance form writes out and result
            // directly (a failed solve has set only out.immobilised, reset here).
            solved = mixedSchurComplement(finger, jac, m, free, out, mixedRcond, result);
            if (solved) {
                rcond = mixedRcond;
            } else {
                resizeTo(out.immobilised, 3, 0);
            }
        } else {
            // The compliance form beside the stiffness form's result, into storage kept per thread
            // (copies that reuse it; the swap hands the better one over without allocating).
            thread_local FingerAnalysis mixedOut;
            thread_local FingerResult mixedResult;
            mixedOut = out;
            mixedResult = result;
            if (mixedSchurComplement(finger, jac, m, free, mixedOut, mixedRcond, mixedResult) &&
                mixedResult.solveRoundoff < result.solveRoundoff) {
                std::swap(out, mixedOut);
                std::swap(result, mixedResult);
                rcond = mixedRcond;
            }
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
    appendSensitivities(finger, fingerIndex, jac, out, deformations, n, sens);
    return result;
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
            if (need > contact.friction * (1.0 + tolerances::rounding)) {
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

/// a.immobilised, a.eigenvalues and a.eigenvectors from H^fs and the fingers' forbidden
/// displacements: the allowed directions first (their eigenvalues in order), then the forbidden
/// ones at an infinite eigenvalue.
void eigenOfAllowed(Analysis& a)
{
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
}

/// a.verdict and a.reason once H^fs, its eigenvalues, the equilibrium and the accuracy are known
/// (docs/analysis.md): tolLambda is the zero band of lambda_1, size the grasp's length scale.
void decideVerdict(const Grasp& grasp, double tolLambda, double size, Analysis& a)
{
    const double lambdaMin = a.eigenvalues(0);
    const int allowedCount = 3 - a.immobilised;
    int internalUnstableFinger = -1;
    for (std::size_t i = 0; i < a.fingers.size() && internalUnstableFinger < 0; ++i) {
        if (a.fingers[i].internalNegativeModes > 0) {
            internalUnstableFinger = static_cast<int>(i);
        }
    }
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

} // namespace

Analysis analyze(const Grasp& grasp, const AnalysisOptions& options)
{
    Analysis a;
    analyzeInto(grasp, options, a);
    return a;
}

namespace {

void analyzeGivenForces(const Grasp& grasp, const AnalysisOptions& options, Analysis& a);

} // namespace

void analyzeInto(const Grasp& grasp, const AnalysisOptions& options, Analysis& a)
{
    if (!anyForcesFromActuation(grasp)) {
        analyzeGivenForces(grasp, options, a); // the usual case: every force as typed
        return;
    }
    // Forces from actuation (docs/analysis.md, "Actuation"): derived on every analysis, never stored.
    // The grasp is checked as given first (its placeholders aside), then analysed with the forces.
    if (std::vector<GraspProblem> problems = validateGrasp(grasp); !problems.empty()) {
        analyzeGivenForces(grasp, options, a);
        return;
    }
    const ActuatedForces forces = actuatedForces(grasp);
    if (forces.problem) {
        analyzeGivenForces(Grasp{}, options, a); // resets a to "no analysis"
        a.verdict = Verdict::NotInEquilibrium;
        a.reason = forces.problem->message;
        a.problems = {*forces.problem};
        a.fingers.clear();
        a.fingers.resize(grasp.fingers.size());
        return;
    }
    analyzeGivenForces(forces.grasp, options, a);
    for (std::size_t i = 0; i < grasp.fingers.size() && i < a.fingers.size(); ++i) {
        a.fingers[i].forcesFromActuation = forcesFromActuation(grasp.fingers[i]);
    }
}

namespace {

void analyzeGivenForces(const Grasp& grasp, const AnalysisOptions& options, Analysis& a)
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
    double forceScale = 0.0;
    double lengthScale = 0.0;
    double solveRoundoff = 0.0;
    double termSize = 0.0;
    // With synergies the sensitivities wait for the coupled Q_i (coupleSynergies).
    const bool synergies = hasFlexibleSynergies(grasp);
    for (std::size_t i = 0; i < grasp.fingers.size(); ++i) {
        FingerResult r = analyzeFinger(grasp, static_cast<int>(i), objectPose, options.sensitivities && !synergies,
                                       options.form, a.fingers[i], a.sensitivities);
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
        a.wrench += a.fingers[i].wrench;       // eq. (33)
        a.stiffness += a.fingers[i].stiffness; // eq. (33)
    }
    int synergyNegativeModes = 0;
    if (synergies &&
        !coupleSynergies(grasp, objectPose, options.sensitivities, a, solveRoundoff, termSize, synergyNegativeModes)) {
        return;
    }
    if (grasp.load.any()) {
        const LoadTerms load = loadTerms(grasp);
        a.loadWrench = load.wrench;
        a.loadStiffness = load.stiffness;
        a.wrench += load.gradient;
        a.stiffness += load.stiffness;
        // The equilibrium tolerance scales with every force that must balance.
        forceScale +=
            load.wrench.head<2>().norm() + std::abs(load.wrench.z()) / std::max(lengthScale, tolerances::leverFloor);
        termSize += scaledNorm(load.stiffness);
    }
    if (!a.stiffness.allFinite() || !a.wrench.allFinite()) {
        a.verdict = Verdict::Degenerate;
        a.reason = "the stiffness matrix is not finite";
        a.problems.push_back({ProblemKind::Degenerate, "fingers", a.reason});
        a.sensitivities.clear();
        return;
    }
    eigenOfAllowed(a);
    const int allowedCount = 3 - a.immobilised;
    normaliseSigns(a.eigenvectors);
    for (Sensitivity& s : a.sensitivities) {
        for (int p = 0; p < 3; ++p) {
            // d lambda = v^T dH v; a direction immobilised at first order stays so
            s.eigenvalueDerivatives(p) = p < allowedCount ? s.eigenvalueDerivative(a.eigenvectors.col(p)) : 0.0;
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
    const double tolMoment = tolForce * std::max(lengthScale, tolerances::leverFloor);
    a.inEquilibrium =
        std::abs(a.wrench.x()) <= tolForce && std::abs(a.wrench.y()) <= tolForce && std::abs(a.wrench.z()) <= tolMoment;
    // The finite eigenvalues set the scale (a grasp immobilised in every direction has none: H^fs's).
    const double lambdaScale =
        allowedCount > 0 ? a.eigenvalues.head(allowedCount).cwiseAbs().maxCoeff() : scaledNorm(a.stiffness);
    const double tolLambda = options.tolerances.relativeEigenvalue * lambdaScale;
    estimateAccuracy(grasp, solveRoundoff + 3.0 * scaledNorm(a.stiffness), termSize,
                     std::max(lengthScale, tolerances::lengthScaleFloor), tolLambda, lambdaScale, a);
    decideVerdict(grasp, tolLambda, std::max(lengthScale, tolerances::lengthScaleFloor), a);
    if (synergyNegativeModes > 0 && (a.verdict == Verdict::Stable || a.verdict == Verdict::Marginal)) {
        a.verdict = Verdict::Unstable;
        a.reason = "synergies: the hand is unstable along its synergies (the condensed synergy stiffness has " +
                   std::to_string(synergyNegativeModes) + " negative eigenvalue(s)): its joints give way together";
    }
}

} // namespace

} // namespace prehensile
