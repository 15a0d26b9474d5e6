// Solver choice: balancing is a strictly convex least squares problem with 3 linear equalities
// and n bounds. Eliminating the equalities over an orthonormal null-space basis of W makes
// G^fs = 0 exact to rounding (1e-16 N), which an SQP such as NLopt's SLSQP only reaches to its
// stopping tolerance; the remaining inequality-constrained least squares is solved by Lawson and
// Hanson's LSI -> LDP -> NNLS reduction, the same finite active-set method SLSQP runs inside, but
// here with its certificate of infeasibility, from which the reason is built. Eigen only.
#include "equilibrium/ForceBalance.h"

#include "equilibrium/ContactWrenches.h"
#include "equilibrium/ForceLimits.h"
#include "equilibrium/LeastDistance.h"
#include "geometry/PlacedContacts.h"
#include "mechanics/Actuation.h"
#include "mechanics/Load.h"
#include "model/JointCoupling.h"
#include "model/Tolerances.h"
#include "model/Validation.h"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace prehensile {

namespace {

/// W with its moment row divided by a length of the grasp (the largest contact distance from the
/// object origin), so that forces and moments weigh alike; same null space.
struct ScaledWrenches {
    ContactWrenches w;
    double length = 1.0;
    Eigen::MatrixXd scaled;   ///< 3 x n
    Eigen::MatrixXd basis;    ///< n x k, orthonormal null space of W (withBasis only)
    Eigen::MatrixXd rowSpace; ///< n x rank, orthonormal basis of the range of W^T
    int rank = 0;
};

/// A direction of W whose pivot is below this fraction of the largest is no constraint: every
/// normal of a disc passes through its centre, so the moment row of W is rounding noise (1e-10
/// relative after a joint moves 1e-10 rad), and balancing that noise exactly would move the
/// forces by O(1). What it leaves unbalanced is at most this relative to the forces, far inside
/// the analysis' equilibrium tolerance (1e-6 relative).
constexpr double wrenchRankTolerance = 1e-8;

/// With withBasis the n x (n - rank) null-space basis too, which costs O(n^2) memory and time:
/// only balanceForces needs it; the rank and the row space are O(n).
ScaledWrenches scaledWrenches(const Grasp& grasp, bool withBasis)
{
    ScaledWrenches s;
    s.w = contactWrenches(grasp);
    const int n = s.w.count();
    double length = 0.0;
    const Transform2 toObject = rigidInverse(fromPose(grasp.objectPose));
    for (const PlacedContact& pc : placedContacts(grasp)) {
        length =
            std::max(length, (toObject.topLeftCorner<2, 2>() * pc.point() + toObject.topRightCorner<2, 1>()).norm());
    }
    s.length = length > 0.0 ? length : 1.0;
    s.scaled = s.w.unit;
    if (n > 0) {
        s.scaled.row(2) /= s.length;
        Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(s.scaled.transpose());
        qr.setThreshold(wrenchRankTolerance);
        s.rank = static_cast<int>(qr.rank());
        s.rowSpace = qr.householderQ() * Eigen::MatrixXd::Identity(n, s.rank);
        if (withBasis) {
            const Eigen::MatrixXd q = qr.householderQ();
            s.basis = q.rightCols(n - s.rank);
        }
    }
    return s;
}

std::string angleText(double radians)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.1f deg", radians * 180.0 / std::numbers::pi);
    return buffer;
}

std::string pointText(const Eigen::Vector2d& p)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "(%.3f, %.3f) mm", p.x() * 1000.0, p.y() * 1000.0);
    return buffer;
}

/// "(F_x, F_y) N and M Nm in the object frame" for a load wrench.
std::string loadText(const Eigen::Vector3d& load)
{
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, "(%.4g N, %.4g N, %.4g Nm; object frame)", load.x(), load.y(), load.z());
    return buffer;
}

/// If every contact normal (base frame) lies in one closed half-plane without all of them on one
/// line, the reason; empty otherwise.
std::string halfPlaneReason(const Grasp& grasp)
{
    std::vector<double> angles;
    for (const PlacedContact& pc : placedContacts(grasp)) {
        angles.push_back(std::atan2(pc.normal().y(), pc.normal().x()));
    }
    std::sort(angles.begin(), angles.end());
    const std::size_t m = angles.size();
    double largestGap = -1.0;
    std::size_t after = 0; // the gap runs from angles[after] to the next one
    for (std::size_t i = 0; i < m; ++i) {
        const double next = i + 1 < m ? angles[i + 1] : angles[0] + 2.0 * std::numbers::pi;
        if (next - angles[i] > largestGap) {
            largestGap = next - angles[i];
            after = i;
        }
    }
    const double pi = std::numbers::pi;
    bool collinear = true;
    for (double a : angles) {
        collinear = collinear && std::abs(std::remainder(a - angles[0], pi)) < tolerances::sameAngle;
    }
    if (largestGap < pi - tolerances::sameAngle || collinear) {
        return {};
    }
    const double from = angles[(after + 1) % m];
    const double span = 2.0 * pi - largestGap;
    const double push = std::remainder(from + 0.5 * span, 2.0 * pi);
    return "all " + std::to_string(m) + " contact normals point into one half-plane (directions from " +
           angleText(std::remainder(from, 2.0 * pi)) + " to " + angleText(std::remainder(from + span, 2.0 * pi)) +
           " in the base frame): together they push the object towards " + angleText(push) +
           " and no contact pushes back";
}

/// Why no f > 0 has W f = 0, with the motion all contacts push the object along (Gordan: some y
/// has W^T y >= 0, W^T y != 0; the contacts push along -y).
void explainInfeasible(const Grasp& grasp, const ScaledWrenches& s, ForceBalance& out)
{
    const int n = s.w.count();
    Eigen::MatrixXd g(n + 1, 3);
    g.topRows(n) = s.scaled.transpose();
    g.row(n) = s.scaled.transpose().colwise().sum();
    Eigen::VectorXd h = Eigen::VectorXd::Zero(n + 1);
    h(n) = 1.0;
    const std::optional<Eigen::VectorXd> y = leastDistance(g, h);
    if (y) {
        Eigen::Vector3d motion = -*y;
        motion.z() /= s.length; // back to rad from the scaled moment row
        out.unbalancedMotion = motion.normalized();
    }
    const std::string halfPlane = halfPlaneReason(grasp);
    if (!halfPlane.empty()) {
        out.error = "no normal forces balance the object: " + halfPlane;
        return;
    }
    const Eigen::Vector3d& d = out.unbalancedMotion;
    if (y && std::abs(d.z()) * s.length > tolerances::relativeZero * d.head<2>().norm()) {
        // Turning about p (object frame) where v + omega Omega p = 0: p = Omega v / omega.
        const Eigen::Vector2d p(-d.y() / d.z(), d.x() / d.z());
        const Transform2 pose = fromPose(grasp.objectPose);
        const Eigen::Vector2d base = pose.topLeftCorner<2, 2>() * p + pose.topRightCorner<2, 1>();
        out.error = "no normal forces balance the object: the moment cannot be balanced: the forces that cancel "
                    "in x and y always turn the object " +
                    std::string(d.z() > 0.0 ? "counter-clockwise" : "clockwise") + " about " + pointText(base) +
                    " (base frame) and no contact resists that turn";
        return;
    }
    out.error = "no normal forces balance the object: the " + std::to_string(n) +
                " contact wrenches have no combination with every force pressing that sums to zero";
}

} // namespace

std::vector<Eigen::Index> pressingContacts(const Eigen::MatrixXd& wrenches)
{
    // Contact c presses in some f >= 0 with W f = 0 exactly when no y has W^T y >= 0 with
    // w_c . y > 0 (Gordan's alternative). So peel: on the contacts R still in, find y with
    // W_R^T y >= 0 and sum(W_R^T y) >= 1, a least-distance problem in 3 unknowns (NNLS on 4 rows,
    // O(|R|) per iteration); drop the contacts with w_c . y > 0, which cannot press; stop when no
    // such y exists, when Gordan gives an f > 0 on all of R with W_R f = 0. After a round the
    // wrenches left lie in the plane y^perp, so at most 4 rounds run: linear in the contacts,
    // where one least-distance problem in n - 3 unknowns per contact was quintic.
    std::vector<Eigen::Index> remaining(static_cast<std::size_t>(wrenches.cols()));
    for (Eigen::Index c = 0; c < wrenches.cols(); ++c) {
        remaining[static_cast<std::size_t>(c)] = c;
    }
    while (!remaining.empty()) {
        const auto r = static_cast<Eigen::Index>(remaining.size());
        Eigen::MatrixXd g(r + 1, 3);
        for (Eigen::Index k = 0; k < r; ++k) {
            g.row(k) = wrenches.col(remaining[static_cast<std::size_t>(k)]).transpose();
        }
        g.row(r) = g.topRows(r).colwise().sum();
        Eigen::VectorXd h = Eigen::VectorXd::Zero(r + 1);
        h(r) = 1.0;
        const std::optional<Eigen::VectorXd> y = leastDistance(g, h);
        if (!y) {
            break;
        }
        const double tolerance =
            tolerances::relativeZero * (1.0 + y->norm() * g.topRows(r).rowwise().norm().maxCoeff());
        std::vector<Eigen::Index> kept;
        for (Eigen::Index k = 0; k < r; ++k) {
            if (!(g.row(k).dot(*y) > tolerance)) {
                kept.push_back(remaining[static_cast<std::size_t>(k)]);
            }
        }
        if (kept.size() == remaining.size()) {
            break; // the certificate is at round-off: nothing more can be told apart
        }
        remaining = std::move(kept);
    }
    return remaining;
}

namespace {

ForceBalance balanceGivenForces(const Grasp& grasp, const BalanceOptions& options);

/// How far a held (computed) force may move in the balance of the others, relative: the rounding
/// of the actuation's solve, far below the analysis' equilibrium tolerance (1e-6).
constexpr double heldSlab = 1e-9;

/// The actuated fingers' contacts of `balanced` keep the values `given` has: their forces are
/// derived on every read (graspWithActualForces), never stored.
void keepPlaceholders(const Grasp& given, Grasp& balanced)
{
    for (std::size_t i = 0; i < given.fingers.size(); ++i) {
        if (forcesFromActuation(given.fingers[i])) {
            balanced.fingers[i] = given.fingers[i];
        }
    }
}

/// An actuated finger's normal forces are set by its tendon and return springs (mechanics/
/// Actuation.h): they are held at their computed values, and only the other fingers' forces are
/// balanced. With every force computed it is a check: the forces balance the object or not.
ForceBalance balanceAroundActuation(const Grasp& grasp, const BalanceOptions& options)
{
    ForceBalance out;
    const ActuatedForces actuated = actuatedForces(grasp);
    if (actuated.problem) {
        out.error = actuated.problem->message;
        return out;
    }
    BalanceOptions held = options;
    int free = 0;
    for (std::size_t i = 0; i < grasp.fingers.size(); ++i) {
        const Finger& f = actuated.grasp.fingers[i];
        const bool computed = forcesFromActuation(f);
        const auto hold = [&](int joint, int k, const Contact& c) {
            if (!computed || c.model != ContactModel::Sliding) {
                free += computed ? 0 : 1;
                return;
            }
            // A slab of 1e-9 relative, not an equality: the least-distance solve needs an interior.
            const double slab = heldSlab * std::abs(c.normalForce);
            held.forceBounds.push_back({{static_cast<int>(i), joint, k}, c.normalForce - slab, c.normalForce + slab});
        };
        for (std::size_t k = 0; k < f.baseContacts.size(); ++k) {
            hold(-1, static_cast<int>(k), f.baseContacts[k]);
        }
        for (std::size_t j = 0; j < f.joints.size(); ++j) {
            for (std::size_t k = 0; k < f.joints[j].link.contacts.size(); ++k) {
                hold(static_cast<int>(j), static_cast<int>(k), f.joints[j].link.contacts[k]);
            }
        }
    }
    for (const ForceBound& b : held.forceBounds) {
        const double f = 0.5 * (b.lower + b.upper);
        if (f < options.minimumForce) {
            out.error = contactPath(b.contact.finger, b.contact.joint, b.contact.contact) +
                        ": its normal force from the actuation, " + formatRounded(f) +
                        " N, is below the minimum normal force of " + formatNumber(options.minimumForce) + " N";
            return out;
        }
    }
    if (free > 0) {
        out = balanceGivenForces(actuated.grasp, held);
        if (out.balanced) {
            // The held forces as computed, exactly; the residual says what the slab left.
            const ContactWrenches w = contactWrenches(actuated.grasp);
            for (std::size_t c = 0; c < out.contacts.size(); ++c) {
                const ContactRef& r = out.contacts[c];
                if (forcesFromActuation(actuated.grasp.fingers[static_cast<std::size_t>(r.finger)])) {
                    out.forces(static_cast<Eigen::Index>(c)) = w.normalForces(static_cast<Eigen::Index>(c));
                }
            }
            const Eigen::Vector3d loads = grasp.load.any() ? loadTerms(grasp).wrench : Eigen::Vector3d::Zero();
            out.residual = w.unit * out.forces + w.tangentialWrench - loads;
            out.grasp = withNormalForces(actuated.grasp, out.contacts, out.forces);
            keepPlaceholders(grasp, *out.grasp);
        }
        return out;
    }
    // Every force is computed: nothing to choose, the object's balance is what it is.
    const ScaledWrenches s = scaledWrenches(actuated.grasp, false);
    const ContactWrenches& w = s.w;
    const Eigen::Vector3d loads = grasp.load.any() ? loadTerms(grasp).wrench : Eigen::Vector3d::Zero();
    out.contacts = w.contacts;
    out.forces = w.normalForces;
    out.residual = w.unit * w.normalForces + w.tangentialWrench - loads;
    const double scale = w.normalForces.cwiseAbs().sum() + loads.head<2>().norm();
    const double miss = out.residual.head<2>().norm() + std::abs(out.residual.z()) / s.length;
    if (miss <= 1e-9 * scale) {
        out.balanced = true;
        out.grasp = grasp; // the forces are the computed ones already: nothing to store
        return out;
    }
    out.error = "every normal force comes from the actuation and they leave the object unbalanced by " +
                loadText(out.residual) + ": change the tension, the pulley radii or the return springs";
    return out;
}

} // namespace

ForceBalance balanceForces(const Grasp& grasp, const BalanceOptions& options)
{
    if (anyForcesFromActuation(grasp) && options.minimumForce > 0.0 && std::isfinite(options.minimumForce)) {
        return balanceAroundActuation(grasp, options);
    }
    return balanceGivenForces(grasp, options);
}

namespace {

ForceBalance balanceGivenForces(const Grasp& grasp, const BalanceOptions& options)
{
    ForceBalance out;
    if (!(options.minimumForce > 0.0) || !std::isfinite(options.minimumForce)) {
        out.error = "the minimum normal force must be a number > 0 N, got " + formatNumber(options.minimumForce);
        return out;
    }
    const ScaledWrenches s = scaledWrenches(grasp, true);
    out.contacts = s.w.contacts;
    const int n = s.w.count();
    if (n == 0) {
        out.error = "the grasp has no contacts, so there are no forces to balance";
        return out;
    }
    const ForceLimits limits = forceLimits(s.w.contacts, options);
    if (!limits.error.empty()) {
        out.error = limits.error;
        return out;
    }
    // With loads the forces must carry them: W f = the loads' wrench (G^fs = W f - it = 0). A
    // particular solution f_p (least norm) and f = f_p + N z keep that exact for every z.
    // The tangential forces of rolling and sticking contacts stay as they are: the normal forces
    // carry what they leave.
    const Eigen::Vector3d loads = grasp.load.any() ? loadTerms(grasp).wrench : Eigen::Vector3d::Zero();
    Eigen::Vector3d load = loads - s.w.tangentialWrench;
    // Tangential forces that carry the loads exactly leave rounding, not a load: nothing to carry.
    const auto size = [&s](const Eigen::Vector3d& w) { return w.head<2>().norm() + std::abs(w.z()) / s.length; };
    if (size(load) <= tolerances::rounding * (size(loads) + size(s.w.tangentialWrench))) {
        load.setZero();
    }
    const std::string carried = s.w.tangentialWrench.isZero()
                                    ? "the load " + loadText(load)
                                    : "the load less the tangential forces, " + loadText(load) + ",";
    Eigen::VectorXd particular = Eigen::VectorXd::Zero(n);
    if (load != Eigen::Vector3d::Zero()) {
        Eigen::Vector3d rhs = load;
        rhs.z() /= s.length;
        Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(s.scaled);
        cod.setThreshold(wrenchRankTolerance);
        particular = cod.solve(rhs);
        if (!((s.scaled * particular - rhs).norm() <= tolerances::relativeZero * rhs.norm())) {
            out.error = "no normal forces carry " + carried +
                        ": the contact normals cannot push the object in that direction at all (the contact "
                        "wrenches span " +
                        std::to_string(s.rank) + " of the 3 directions)";
            return out;
        }
    }
    const int k = n - s.rank;
    if (k == 0) {
        if (load != Eigen::Vector3d::Zero()) {
            // One set of forces carries the load: it balances if every one presses enough.
            Eigen::Index weakest = 0;
            (particular - limits.lower).minCoeff(&weakest);
            Eigen::Index strongest = 0;
            const bool belowUpper = (limits.upper - particular).minCoeff(&strongest) >= 0.0;
            if (particular(weakest) >= limits.lower(weakest) && belowUpper) {
                out.forces = particular;
                out.residual = s.w.unit * out.forces - load;
                out.balanced = true;
                out.grasp = withNormalForces(grasp, s.w.contacts, out.forces);
                return out;
            }
            const bool low = particular(weakest) < limits.lower(weakest);
            const Eigen::Index c = low ? weakest : strongest;
            const ContactRef& ref = s.w.contacts[static_cast<std::size_t>(c)];
            out.error = "the only normal forces that carry " + carried + " leave " +
                        contactPath(ref.finger, ref.joint, ref.contact) + " at " + formatNumber(particular(c)) +
                        (low ? " N, below the least of " + formatNumber(limits.lower(c))
                             : " N, above its upper bound of " + formatNumber(limits.upper(c))) +
                        " N (the contacts have no internal force to add)";
            return out;
        }
        explainInfeasible(grasp, s, out);
        return out;
    }
    // LSI: min ||E z - e|| s.t. f_p + N z >= f_min, E = D N, e = D (f0 - f_p), D = diag(1 / f0) (relative).
    const Eigen::VectorXd& f0 = s.w.normalForces;
    const Eigen::VectorXd weight = f0.cwiseMax(options.minimumForce).cwiseInverse();
    const Eigen::MatrixXd e = weight.asDiagonal() * s.basis;
    const Eigen::VectorXd target = weight.cwiseProduct(f0 - particular);
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(e);
    const Eigen::MatrixXd q1 = qr.householderQ() * Eigen::MatrixXd::Identity(n, k);
    const Eigen::MatrixXd r = qr.matrixQR().topRows(k).triangularView<Eigen::Upper>();
    const Eigen::VectorXd projected = q1.transpose() * target;
    // z = R^-1 (y + Q1^T e): LDP in y with A = N R^-1, b = f_min - f_p - A Q1^T e.
    const Eigen::MatrixXd a = r.transpose().triangularView<Eigen::Lower>().solve(s.basis.transpose()).transpose();
    // The bounds: f_c <= u_c is -A_c y >= -(u_c - f_p,c - A_c Q1^T e).
    const auto upperRows = static_cast<Eigen::Index>(limits.bounded.size());
    Eigen::MatrixXd g(n + upperRows, k);
    Eigen::VectorXd h(n + upperRows);
    const Eigen::VectorXd centre = particular + a * projected; // f at y = 0
    g.topRows(n) = a;
    h.head(n) = limits.lower - centre;
    for (Eigen::Index row = 0; row < upperRows; ++row) {
        const Eigen::Index c = limits.bounded[static_cast<std::size_t>(row)];
        g.row(n + row) = -a.row(c);
        h(n + row) = centre(c) - limits.upper(c);
    }
    const std::optional<Eigen::VectorXd> y = leastDistance(g, h);
    if (!y) {
        if (!limits.bounded.empty()) {
            out.error = "no normal forces of at least " + formatNumber(options.minimumForce) + " N" +
                        boundsText(s.w.contacts, limits) +
                        (load != Eigen::Vector3d::Zero() ? " carry " + carried : std::string(" balance the object")) +
                        ": widen the bounds or leave some of the forces free";
            return out;
        }
        if (load != Eigen::Vector3d::Zero()) {
            // An internal force pressing at every contact, scaled up, would carry any load in the
            // range of W: so here some contact cannot press, and none of the ways to carry the
            // load keeps every contact pressing.
            out.error = "no normal forces of at least " + formatNumber(options.minimumForce) + " N carry " + carried +
                        ": every way of carrying it needs some contact to pull; add a contact that pushes against "
                        "the load";
            return out;
        }
        explainInfeasible(grasp, s, out);
        return out;
    }
    const Eigen::VectorXd z = r.triangularView<Eigen::Upper>().solve(*y + projected);
    out.forces = particular + s.basis * z;
    // A force outside its limits by the rounding of the least-distance solution only (it is
    // feasible to 1e-9 of its scale) is put on its limit: "at least the minimum" and the bounds
    // hold exactly, and the residual below reports what that leaves.
    for (Eigen::Index c = 0; c < n; ++c) {
        out.forces(c) = std::clamp(out.forces(c), limits.lower(c), limits.upper(c));
    }
    out.residual = s.w.unit * out.forces - load;
    out.balanced = true;
    out.grasp = withNormalForces(grasp, s.w.contacts, out.forces);
    return out;
}

} // namespace

InternalForces internalForces(const Grasp& grasp)
{
    InternalForces out;
    const ScaledWrenches s = scaledWrenches(grasp, false);
    const int n = s.w.count();
    out.contactCount = n;
    out.rank = s.rank;
    out.nullSpaceDimension = n - s.rank;
    out.canPress.assign(static_cast<std::size_t>(n), false);
    if (out.nullSpaceDimension == 0) {
        return out;
    }
    const std::vector<Eigen::Index> pressing = pressingContacts(s.scaled);
    for (const Eigen::Index c : pressing) {
        out.canPress[static_cast<std::size_t>(c)] = true;
    }
    if (pressing.empty()) {
        return out;
    }
    Eigen::MatrixXd sub(3, static_cast<Eigen::Index>(pressing.size()));
    for (std::size_t k = 0; k < pressing.size(); ++k) {
        sub.col(static_cast<Eigen::Index>(k)) = s.scaled.col(pressing[k]);
    }
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(sub);
    qr.setThreshold(tolerances::pressingRank);
    out.dimension = static_cast<int>(pressing.size()) - static_cast<int>(qr.rank());
    return out;
}

ScaledForces scaleInternalForce(const Grasp& grasp, double factor)
{
    ScaledForces out;
    if (!(factor > 0.0) || !std::isfinite(factor)) {
        out.message = "the internal force scale must be a number > 0, got " + formatNumber(factor);
        return out;
    }
    const ScaledWrenches s = scaledWrenches(grasp, false);
    const Eigen::VectorXd& f = s.w.normalForces;
    // The projection on null(W) is f less its projection on the row space of W: O(n). Forces
    // that balance (W f zero to the rounding of their own size) are internal as a whole: their
    // part in the row space is that rounding, which keeps its size in newtons, so scaled down by
    // 1e-12 the forces would no longer balance it (close --squeeze 1e-12 was "not in
    // equilibrium"). Scaled whole, the balance keeps its relative accuracy at any factor.
    const bool balanced =
        s.w.count() > 0 && (s.scaled * f).norm() <= tolerances::rounding * (s.scaled.cwiseAbs() * f.cwiseAbs()).norm();
    const Eigen::VectorXd internal = s.w.count() > 0 && !balanced
                                         ? Eigen::VectorXd(f - s.rowSpace * (s.rowSpace.transpose() * f))
                                         : Eigen::VectorXd(f);
    const Eigen::VectorXd scaled = (f - internal) + factor * internal;
    for (int c = 0; c < s.w.count(); ++c) {
        if (!(scaled(c) > 0.0)) {
            const ContactRef& ref = s.w.contacts[static_cast<std::size_t>(c)];
            out.message = contactPath(ref.finger, ref.joint, ref.contact) + ": scaling the internal force by " +
                          formatNumber(factor) + " leaves a normal force of " + formatNumber(scaled(c)) +
                          " N, which does not press";
            return out;
        }
    }
    out.grasp = withNormalForces(grasp, s.w.contacts, scaled);
    return out;
}

} // namespace prehensile
