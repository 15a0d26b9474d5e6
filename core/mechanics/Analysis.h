#pragma once

#include "model/ContactRef.h"
#include "model/Grasp.h"
#include "model/Validation.h"

#include <Eigen/Core>
#include <boost/container/small_vector.hpp>
#include <string>
#include <vector>

namespace prehensile {

enum class Verdict {
    Stable,           ///< G^fs = 0 and H^fs positive definite (and every finger's U_ww too)
    Marginal,         ///< G^fs = 0, H^fs positive semi-definite with lambda_min ~ 0
    Unstable,         ///< G^fs = 0 and H^fs (or a finger's U_ww) has a negative eigenvalue
    NotInEquilibrium, ///< G^fs != 0: the contact forces do not balance
    Unresolved,       ///< G^fs = 0, but H^fs keeps too few digits to tell the sign of lambda_1
    Degenerate        ///< no analysis: see Analysis::problems
};

/// "stable", "marginal", "unstable", "not in equilibrium", "unresolved", "degenerate"
const char* verdictName(Verdict v);

/// Tolerances of the verdict (documented in docs/analysis.md).
struct VerdictTolerances {
    /// Equilibrium: |G_x|, |G_y| <= relativeWrench * sum of normal forces, and
    /// |G_zeta| <= relativeWrench * sum of normal forces * largest contact distance from the
    /// object origin.
    double relativeWrench = 1e-6;
    /// Definiteness: lambda counts as zero when |lambda| <= relativeEigenvalue * max |lambda|.
    double relativeEigenvalue = 1e-9;
};

/// How each finger's Schur complement is solved (docs/analysis.md, "Stiff surfaces").
enum class SolveForm {
    Automatic, ///< the stiffness form, or the compliance form where the stiffness form loses digits
    Stiffness, ///< U_ee - U_ew U_ww^-1 U_we always (the paper's)
    Compliance ///< the saddle-point form in C = S_p^-1 always
};

struct AnalysisOptions {
    bool sensitivities = true;
    SolveForm form = SolveForm::Automatic;
    VerdictTolerances tolerances;
};

/// The most contacts one finger can have: GraspLimits::maxContactsPerLink on its base and on each
/// of its links.
constexpr int maxFingerContacts = GraspLimits::maxContactsPerLink * (GraspLimits::maxJoints + 1);

/// One finger's part of the analysis. The finger's internal coordinates w are ordered
/// (alpha_o, alpha_f) per contact, base contacts first then link by link, then beta (one per
/// joint, proximal first). A rolling contact's alpha_o = -alpha_f and a sticking contact's
/// alphas are zero: their rows of Q_i follow those constraints.
struct FingerAnalysis {
    /// User-provided, so that a vector of them grows without first zeroing each (value
    /// initialisation zeroes an object whose default constructor is implicit): the members'
    /// initialisers below are all of it.
    FingerAnalysis() {}

    Eigen::Vector3d wrench = Eigen::Vector3d::Zero();    ///< G_i^fs, eq. (29)
    Eigen::Matrix3d stiffness = Eigen::Matrix3d::Zero(); ///< H_i^fs, eq. (31)
    Eigen::MatrixXd q; ///< Q_i^fs = [d alpha / d eps, d beta / d eps], eq. (30), 3 x dim w
    // The joint torques, the contact list and the normal force rates are held inside the finger's
    // result, up to the sizes the file format allows (a few contacts in place, the rest on the heap
    // for the contact list), rather than each on the heap: with the finger list in place too
    // (Analysis::fingers), a fresh analysis of the paper example allocates three times (the
    // verdict's reason, each finger's Q_i) instead of ten (docs/python.md, "Speed").
    /// tau_a, eq. (27), Nm or N
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, GraspLimits::maxJoints, 1> jointTorques;
    boost::container::small_vector<ContactRef, 8> contacts; ///< contacts in the order of w
    /// Column c: d(normal force of contact c) / d eps_o, N per (m, m, rad), with the finger's
    /// alpha and beta following at first order (eq. (30)): the linear model of the load margin.
    Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, maxFingerContacts> normalForceRates;
    /// Column c: d(tangential force f_t = -f_y of contact c) / d eps_o, likewise. Empty (3 x 0) when every
    /// contact of the finger slides: only rolling and sticking contacts carry friction.
    Eigen::Matrix<double, 3, Eigen::Dynamic> tangentialForceRates;
    /// Per contact: |f_t| / f_n, the friction coefficient its forces need (0 at a sliding contact).
    /// Empty when every contact of the finger slides.
    Eigen::VectorXd frictionNeeded;
    int internalNegativeModes = 0; ///< negative eigenvalues of U_ww (finger unstable by itself)
    /// The finger's normal forces came from its actuation (tendon tension and return springs,
    /// mechanics/Actuation.h), not from the file: derived, shown as such.
    bool forcesFromActuation = false;
    /// H_i came from the compliance form (a stiff S_p on which the stiffness form would lose
    /// digits, or a rigid axis: docs/analysis.md, "Stiff surfaces").
    bool complianceForm = false;
    /// The object displacements the finger's rigid surface axes forbid at first order (orthonormal
    /// columns, 3 x k; docs/analysis.md, "Rigid surfaces"): its rigid constraints outnumber what
    /// its joints and sliding can follow. H_i is then the finite stiffness on the displacements
    /// the finger allows (zero along these), and Q_i and the force rates are those of the allowed
    /// part of eps. Empty (3 x 0) for a finger without such constraints.
    Eigen::Matrix<double, 3, Eigen::Dynamic> immobilised;
};

enum class ParameterKind {
    KappaObject,
    KappaFinger,
    JointStiffness,
    SurfaceStiffnessX,
    SurfaceStiffnessY,
    SurfaceStiffnessZeta,
    /// An entry [joint][index] (joint <= index) of the finger's joint_stiffness, moved with its
    /// mirror [index][joint] (version 8)
    JointCoupling,
    /// The stiffness k_t of the finger's tendon `index` (joint 0: the tendon starts there)
    TendonStiffness,
    /// The stiffness k_z of the hand's synergy `index` (version 9; finger -1: the hand's)
    SynergyStiffness
};

/// dH^fs / dp = coefficient * b b^T for one parameter p, eqs. (34)-(38); coefficient is the contact's
/// f_x (< 0) for curvatures and 1 for stiffnesses. The same holds for every contact model
/// (docs/analysis.md, "Contact models").
struct Sensitivity {
    ParameterKind kind = ParameterKind::KappaObject;
    int finger = 0;
    int joint = -1;   ///< -1: a base contact
    int contact = -1; ///< -1: a joint parameter
    int index =
        -1; ///< JointCoupling: the column of the entry; TendonStiffness: the tendon; SynergyStiffness: the synergy
    double coefficient = 1.0;
    Eigen::Vector3d direction = Eigen::Vector3d::Zero(); ///< b
    /// d: an off-diagonal joint_stiffness entry [a][b] moves H^fs by the rank-two
    /// coefficient (b d^T + d b^T) / 2 with b, d the beta_a, beta_b columns of Q_i; unused (zero)
    /// for every other parameter, whose dH/dp = coefficient b b^T.
    Eigen::Vector3d pairedDirection = Eigen::Vector3d::Zero();
    Eigen::Vector3d eigenvalueDerivatives = Eigen::Vector3d::Zero(); ///< d lambda_p / dp, ascending p

    bool paired() const { return kind == ParameterKind::JointCoupling && index != joint; }
    Eigen::Matrix3d stiffnessDerivative() const
    {
        if (paired()) {
            const Eigen::Matrix3d bd = direction * pairedDirection.transpose();
            return 0.5 * coefficient * (bd + bd.transpose());
        }
        return coefficient * direction * direction.transpose();
    }
    /// d lambda / dp along a unit eigenvector v: v^T (dH/dp) v
    double eigenvalueDerivative(const Eigen::Vector3d& v) const
    {
        const double proj = v.dot(direction);
        return coefficient * proj * (paired() ? v.dot(pairedDirection) : proj);
    }
};

/// Path of the parameter in the project file, e.g. "fingers[0].joints[1].contacts[0].kappa_o".
std::string parameterPath(const Sensitivity& s);
/// Unit of the parameter: "1/m", "Nm/rad", "N/m".
const char* parameterUnit(const Sensitivity& s, const Grasp& grasp);

/// How many digits of H^fs survive rounding (docs/analysis.md, "Accuracy"). stiffnessError is a
/// bound on ||delta H^fs||_2 in H^fs's own units, from the conditioning of each finger's solve
/// (the Schur complement U_ee - U_ew U_ww^-1 U_we cancels when U_ww spans many orders of
/// magnitude) and from the distance of the grasp from the base origin against its size (every
/// lever arm is a difference of coordinates). By Weyl's theorem it bounds each eigenvalue's error.
struct AnalysisAccuracy {
    double stiffnessError = 0.0;
    double digits = 16.0;          ///< log10(max |lambda| / stiffnessError), 0 to 16
    double lambdaMinDigits = 16.0; ///< log10(|lambda_1| / stiffnessError), 0 to 16
    /// When digits < 6, or lambda_1 lies outside the verdict's zero band with lambdaMinDigits < 3:
    /// what costs the digits, in words.
    std::string warning;
};

/// Fewer significant digits of H^fs than this are reported (panel, CLI text, JSON warning).
inline constexpr double accuracyWarningDigits = 6.0;

struct Analysis {
    Verdict verdict = Verdict::Degenerate;
    std::vector<GraspProblem> problems; ///< why the grasp is degenerate or invalid; empty otherwise
    std::string reason;                 ///< one line saying why the verdict is what it is

    /// G^fs = (f_x, f_y, m), N and Nm, eq. (33), plus the loads' dV/deps (Load.h).
    Eigen::Vector3d wrench = Eigen::Vector3d::Zero();
    /// H^fs, eq. (33), plus the loads' d2V/deps2 (Load.h).
    Eigen::Matrix3d stiffness = Eigen::Matrix3d::Zero();
    /// The loads' wrench on the object (weight and external wrench, object frame, about its
    /// origin); zero without loads. G^fs = sum of the fingers' G_i - loadWrench.
    Eigen::Vector3d loadWrench = Eigen::Vector3d::Zero();
    Eigen::Matrix3d loadStiffness = Eigen::Matrix3d::Zero(); ///< the loads' part of H^fs
    /// Ascending. Where rigid surfaces immobilise the object at first order along k directions
    /// (immobilised > 0), the first 3 - k are those of H^fs on the displacements still
    /// allowed (its second-order behaviour there: Rimon and Burdick) and the last k are +infinity.
    Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();
    /// Column p is the unit vector of eigenvalue p; the last `immobilised` columns span the
    /// displacements immobilised at first order.
    Eigen::Matrix3d eigenvectors = Eigen::Matrix3d::Zero();
    /// How many directions of eps rigid surface axes forbid at first order: 0 (the usual case) to 3
    /// (the object cannot move at all at first order). H^fs (stiffness) is then the finite part:
    /// the fingers' stiffness on what each allows, plus the loads'.
    int immobilised = 0;
    bool inEquilibrium = false;
    AnalysisAccuracy accuracy;
    /// The fingers' results, in the grasp's order. Four are held in place (most hands; the paper
    /// example has two), the rest on the heap: a fresh analysis of such a hand does not allocate
    /// the list (docs/python.md, "Speed").
    boost::container::small_vector<FingerAnalysis, 4> fingers;
    std::vector<Sensitivity> sensitivities;

    bool valid() const { return verdict != Verdict::Degenerate; }
    bool stable() const { return verdict == Verdict::Stable; }
};

/// A small object displacement eps = (x, y, zeta) (object frame: m, m, rad) in words: "sliding
/// along (0.6, 0.8)" when it barely turns (its centre of rotation lies beyond 1000 sizes), else
/// "turning about (x, y) m" (the point of the object frame that stays put). size: the grasp's
/// size, m.
std::string describeDisplacement(const Eigen::Vector3d& eps, double size);

/// One direction of the object's displacement in an immobility classification.
struct ImmobilityMotion {
    Eigen::Vector3d direction = Eigen::Vector3d::Zero(); ///< unit eps (m, m, rad), object frame
    double eigenvalue = 0.0; ///< of H^fs on the allowed displacements; +infinity at first order
    std::string words;       ///< describeDisplacement
    /// At second order: "held" (eigenvalue > 0), "escapes" (< 0) or "undecided" (zero within the
    /// verdict's tolerance); "immobilised" at first order.
    std::string behaviour;
};

/// Rimon and Burdick's classification of a grasp whose surfaces are rigid along some axis
/// (docs/analysis.md, "Rigid surfaces"): the displacements no motion of the fingers can follow
/// without deforming a rigid axis (immobilised at first order), and how H^fs treats the rest at
/// second order.
struct Immobility {
    bool rigid = false;                        ///< some contact has a rigid axis; else nothing below
    std::vector<ImmobilityMotion> firstOrder;  ///< immobilised at first order
    std::vector<ImmobilityMotion> secondOrder; ///< allowed at first order, ascending eigenvalue
    /// "immobilised at first order", "immobilised at second order", "escapes at second order",
    /// "undecided at second order" or "not classified (the grasp is <verdict>)".
    std::string summary;
};

/// The classification of an analysis of `grasp`; rigid false when no contact has a rigid axis.
Immobility immobility(const Analysis& analysis, const Grasp& grasp);

/// The quasi-static stability analysis of a grasp (Sections 3-5).
Analysis analyze(const Grasp& grasp, const AnalysisOptions& options = {});

/// analyze() into out, keeping the storage of its vectors, matrices and strings: the same result,
/// without allocating again, for loops over many designs (batch evaluation, maps). out may hold
/// any earlier analysis.
void analyzeInto(const Grasp& grasp, const AnalysisOptions& options, Analysis& out);

} // namespace prehensile
