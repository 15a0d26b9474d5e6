#include "quality/FullLoadMargin.h"

#include "geometry/Transform2.h"
#include "mechanics/LoadedEquilibriumSolver.h"
#include "model/Tolerances.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace prehensile {

const char* fullMarginEndName(FullMarginEnd end)
{
    switch (end) {
    case FullMarginEnd::LosesStability:
        return "loses stable equilibrium";
    case FullMarginEnd::ContactLetsGo:
        return "contact lets go";
    case FullMarginEnd::ContactSlips:
        return "contact slips";
    case FullMarginEnd::NotReached:
        break;
    }
    return "not reached";
}

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

/// A point of the branch followed from no load, with its events' slacks: entry 0 is mu^2, mu the
/// smallest eigenvalue of the loaded stiffness relative to H^fs (1 at no load, 0 where stability is
/// lost, and near there linear in the load: mu goes as its square root); entry 1 + c contact c's
/// normal force; entry 1 + n + c its friction slack mu f_n - |f_t| (+inf for a sliding contact).
/// Every slack is positive where the grasp holds.
struct BranchPoint {
    double load = 0.0;
    Eigen::Vector3d eps = Eigen::Vector3d::Zero();
    std::vector<FingerDisplacement> displacement; ///< empty at no load (the fingers start at rest)
    Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
    Eigen::VectorXd slack;
    Eigen::VectorXd rates; ///< d slack / d load where known (at no load, from the linear model); else empty
};

class Events {
public:
    Events(const LoadedEquilibriumSolver& solver, const LoadMargin& linear) : linear_(linear)
    {
        const Eigen::Matrix3d& h0 = solver.stiffness();
        lowerInverse_ = h0.llt().matrixL().solve(Eigen::Matrix3d::Identity());
        const Eigen::Vector3d d = h0.diagonal().cwiseAbs();
        lever_ = d.z() > 0.0 && d.x() > 0.0 ? std::sqrt(d.z() / std::max(d.x(), d.y())) : 1.0;
    }

    Eigen::Index count() const { return 1 + 2 * linear_.normalForces.size(); }
    Eigen::Index contacts() const { return linear_.normalForces.size(); }

    double stabilitySquared(const Eigen::Matrix3d& hessian) const
    {
        const Eigen::Matrix3d m = lowerInverse_ * hessian * lowerInverse_.transpose();
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
        es.computeDirect(m, Eigen::EigenvaluesOnly);
        const double mu = es.eigenvalues()(0);
        return mu * std::abs(mu);
    }

    Eigen::VectorXd slack(const Eigen::Matrix3d& hessian, const Eigen::VectorXd& normal,
                          const Eigen::VectorXd& tangential) const
    {
        const Eigen::Index n = contacts();
        Eigen::VectorXd s(count());
        s(0) = stabilitySquared(hessian);
        for (Eigen::Index c = 0; c < n; ++c) {
            s(1 + c) = normal(c);
            const double mu = linear_.friction(c);
            s(1 + n + c) = mu >= 0.0 ? mu * normal(c) - std::abs(tangential(c)) : infinity;
        }
        return s;
    }

    /// The grasp at no load, with the linear model's rates along `wrench`.
    BranchPoint start(const Eigen::Matrix3d& h0, const Eigen::Vector3d& wrench) const
    {
        BranchPoint p;
        p.hessian = h0;
        const Eigen::Index n = contacts();
        p.slack = slack(h0, linear_.normalForces, linear_.tangentialForces);
        p.slack(0) = 1.0;
        p.rates = Eigen::VectorXd::Constant(count(), std::numeric_limits<double>::quiet_NaN());
        for (Eigen::Index c = 0; c < n; ++c) {
            const double rate = linear_.forceRates.row(c).dot(wrench);
            p.rates(1 + c) = rate;
            const double mu = linear_.friction(c);
            if (mu >= 0.0 && linear_.tangentialRates.rows() == n) {
                const double shear = linear_.tangentialRates.row(c).dot(wrench);
                const double ft = linear_.tangentialForces(c);
                p.rates(1 + n + c) = mu * rate - (ft > 0.0 ? shear : ft < 0.0 ? -shear : std::abs(shear));
            }
        }
        return p;
    }

    /// Object displacements measured in m (the turn times the grasp's lever arm).
    double size(const Eigen::Vector3d& eps) const { return std::hypot(eps.x(), eps.y(), lever_ * eps.z()); }

private:
    const LoadMargin& linear_;
    Eigen::Matrix3d lowerInverse_;
    double lever_ = 1.0;
};

/// The load at which slack j reaches zero by the line through (load0, s0) and (load1, s1), beyond
/// load1 when it falls; +inf when it does not.
double rootAlong(double load0, double s0, double load1, double s1)
{
    if (!std::isfinite(s0) || !std::isfinite(s1) || !(s1 < s0) || load1 == load0) {
        return infinity;
    }
    return load1 + s1 * (load1 - load0) / (s0 - s1);
}

enum class Outcome { Holds, Ends, Lost };

struct Trial {
    Outcome outcome = Outcome::Lost;
    BranchPoint point;
    FullMarginEnd end = FullMarginEnd::LosesStability;
    int contact = -1;
};

Trial tryLoad(const LoadedEquilibriumSolver& solver, const Events& events, const BranchPoint& from,
              const Eigen::Vector3d& wrench, double load)
{
    Trial t;
    // Predictor: the tangent of the branch at `from`, d eps / d load = H^-1 wrench.
    const Eigen::Vector3d tangent = from.hessian.ldlt().solve(wrench);
    const Eigen::Vector3d start = from.eps + (load - from.load) * tangent;
    const LoadedEquilibrium e =
        solver.solve(load * wrench, &start, from.displacement.empty() ? nullptr : &from.displacement);
    if (!e.ok) {
        return t; // no stable equilibrium near the branch
    }
    // A minimum far from the branch is another one: the branch ended on the way (it turned or slid
    // away and settled elsewhere). Near a fold the branch moves at most twice the tangent's
    // prediction; four times bounds it with room.
    const double predicted = events.size((load - from.load) * tangent);
    if (events.size(e.eps - from.eps) > 4.0 * predicted + tolerances::rounding) {
        return t;
    }
    t.point.load = load;
    t.point.eps = e.eps;
    t.point.displacement = e.displacement;
    t.point.hessian = e.reducedHessian;
    t.point.slack = events.slack(e.reducedHessian, e.normalForces, e.tangentialForces);
    // The first contact event on the way, by linear interpolation from `from`.
    double first = infinity;
    const Eigen::Index n = events.contacts();
    for (Eigen::Index j = 1; j < t.point.slack.size(); ++j) {
        if (t.point.slack(j) <= 0.0) {
            const double s0 = from.slack(j);
            const double at = s0 > 0.0 ? from.load + (load - from.load) * s0 / (s0 - t.point.slack(j)) : from.load;
            if (at < first) {
                first = at;
                t.end = j <= n ? FullMarginEnd::ContactLetsGo : FullMarginEnd::ContactSlips;
                t.contact = static_cast<int>(j <= n ? j - 1 : j - 1 - n);
            }
        }
    }
    t.outcome = std::isfinite(first) ? Outcome::Ends : Outcome::Holds;
    return t;
}

} // namespace

FullMarginDirection fullMarginAlong(const LoadedEquilibriumSolver& solver, const LoadMargin& linear,
                                    const Eigen::Vector3d& wrench, double limit, double relativeTolerance)
{
    FullMarginDirection out;
    out.wrench = wrench;
    out.linearMargin = linear.along(wrench).margin;
    const Events events(solver, linear);
    BranchPoint low = events.start(solver.stiffness(), wrench);
    std::optional<BranchPoint> previous;
    double high = infinity;
    std::optional<Eigen::VectorXd> highSlack; // the slacks at `high` when an equilibrium was found there
    FullMarginEnd end = FullMarginEnd::NotReached;
    int contact = -1;
    bool bisect = false;
    const double tol = relativeTolerance;
    constexpr int maxSolves = 60;
    while (out.solves < maxSolves && (std::isinf(high) || high - low.load > tol * high) && low.load < limit) {
        // Where the first event is predicted: between the bracket's ends when the far end has an
        // equilibrium, else extrapolated from the last two points of the branch (or the linear
        // model's rates at no load).
        double predicted = infinity;
        for (Eigen::Index j = 0; j < low.slack.size(); ++j) {
            double r = infinity;
            if (highSlack) {
                const double s0 = low.slack(j);
                const double s1 = (*highSlack)(j);
                if (s1 <= 0.0 && s0 > 0.0) {
                    r = low.load + (high - low.load) * s0 / (s0 - s1);
                }
            } else if (previous) {
                r = rootAlong(previous->load, previous->slack(j), low.load, low.slack(j));
            } else if (low.rates.size() > 0 && low.rates(j) < 0.0) {
                r = low.load + low.slack(j) / -low.rates(j);
            }
            predicted = std::min(predicted, r);
        }
        // Aim just short of the predicted end, or, when already there, just past it to close the
        // bracket.
        double aim = predicted * (1.0 - 0.4 * tol);
        if (aim <= low.load * (1.0 + 0.5 * tol)) {
            aim = low.load * (1.0 + 0.9 * tol);
        }
        double load = 0.0;
        if (std::isinf(high)) {
            double step = 0.0;
            if (previous) {
                step = 3.0 * (low.load - previous->load);
            } else {
                step = 0.5 * (std::isfinite(out.linearMargin) ? std::min(out.linearMargin, limit) : 0.25 * limit);
            }
            load = std::min({low.load + step, std::isfinite(predicted) ? aim : infinity, limit});
        } else {
            const double width = high - low.load;
            if (!bisect && predicted > low.load && predicted < high) {
                load = std::clamp(aim, low.load + 0.02 * width, high - 0.02 * width);
            } else {
                load = low.load + 0.5 * width;
            }
        }
        const double widthBefore = high - low.load;
        Trial t = tryLoad(solver, events, low, wrench, load);
        ++out.solves;
        if (t.outcome == Outcome::Holds) {
            previous = std::move(low);
            low = std::move(t.point);
        } else {
            high = load;
            end = t.outcome == Outcome::Lost ? FullMarginEnd::LosesStability : t.end;
            contact = t.outcome == Outcome::Lost ? -1 : t.contact;
            if (t.outcome == Outcome::Ends) {
                highSlack = t.point.slack;
            } else {
                highSlack.reset();
            }
        }
        // Safeguard: a prediction that does not halve the bracket is followed by a bisection.
        bisect = std::isfinite(widthBefore) && high - low.load > 0.5 * widthBefore;
    }
    out.margin = low.load;
    out.eps = low.eps;
    out.endsAt = high;
    out.end = std::isfinite(high) ? end : FullMarginEnd::NotReached;
    out.contact = std::isfinite(high) ? contact : -1;
    return out;
}

FullLoadMargin fullLoadMargin(const Grasp& grasp, const Analysis& analysis, const LoadMargin& linear,
                              const FullMarginOptions& options)
{
    FullLoadMargin out;
    out.relativeTolerance = options.relativeTolerance;
    if (!linear.ok) {
        out.error = linear.error;
        return out;
    }
    const LoadedEquilibriumSolver solver(grasp, analysis, options.minimize);
    if (!solver.problem().empty()) {
        out.error = solver.problem();
        return out;
    }
    // The search reaches four times the linear model's largest finite margin (of the forces, and
    // of the moments), or four times the contacts' total force (and that over the lever arm).
    double force = 0.0;
    for (const MarginDirection& d : linear.forces) {
        if (std::isfinite(d.margin)) {
            force = std::max(force, d.margin);
        }
    }
    const double totalForce = linear.normalForces.cwiseAbs().sum();
    out.forceLimit = 4.0 * (force > 0.0 ? force : totalForce);
    double moment = 0.0;
    for (const MarginDirection* d : {&linear.counterClockwise, &linear.clockwise}) {
        if (std::isfinite(d->margin)) {
            moment = std::max(moment, d->margin);
        }
    }
    const Eigen::Vector3d h = analysis.stiffness.diagonal().cwiseAbs();
    const double lever = h.z() > 0.0 && h.x() > 0.0 ? std::sqrt(h.z() / std::max(h.x(), h.y())) : 1.0;
    out.momentLimit = moment > 0.0 ? 4.0 * moment : out.forceLimit * lever;

    const Eigen::Matrix2d toObject = fromPose(grasp.objectPose).topLeftCorner<2, 2>().transpose();
    const auto cancelled = [&options] { return options.cancel != nullptr && options.cancel->load(); };
    const auto along = [&](double angle) {
        Eigen::Vector3d w = Eigen::Vector3d::Zero();
        w.head<2>() = toObject * Eigen::Vector2d(std::cos(angle), std::sin(angle));
        FullMarginDirection d = fullMarginAlong(solver, linear, w, out.forceLimit, options.relativeTolerance);
        d.angle = angle;
        return d;
    };
    const int directions = std::max(options.directions, 4);
    const double ringStep = 2.0 * std::numbers::pi / directions;
    for (int k = 0; k < directions; ++k) {
        if (cancelled()) {
            out.error = "cancelled";
            return out;
        }
        out.forces.push_back(along(ringStep * k));
    }
    std::vector<double> extra;
    if (options.refine && std::isfinite(linear.weakest.margin)) {
        extra.push_back(linear.weakest.angle);
    }
    const auto weakestRing = std::min_element(out.forces.begin(), out.forces.end(),
                                              [](const auto& a, const auto& b) { return a.margin < b.margin; });
    if (options.refine) {
        extra.push_back(weakestRing->angle - 0.5 * ringStep);
        extra.push_back(weakestRing->angle + 0.5 * ringStep);
    }
    for (double angle : extra) {
        angle = std::fmod(angle + 2.0 * std::numbers::pi, 2.0 * std::numbers::pi);
        const bool known = std::any_of(out.forces.begin(), out.forces.end(), [angle](const auto& d) {
            return std::abs(d.angle - angle) < tolerances::sameAngle;
        });
        if (known) {
            continue;
        }
        if (cancelled()) {
            out.error = "cancelled";
            return out;
        }
        out.forces.push_back(along(angle));
    }
    std::sort(out.forces.begin(), out.forces.end(), [](const auto& a, const auto& b) { return a.angle < b.angle; });
    out.weakest = out.forces.front();
    for (const FullMarginDirection& d : out.forces) {
        // Ties within the tolerance (a mirror-symmetric grasp) go to the first direction.
        if (d.margin < out.weakest.margin * (1.0 - tolerances::rounding)) {
            out.weakest = d;
        }
    }
    if (options.moments) {
        if (cancelled()) {
            out.error = "cancelled";
            return out;
        }
        out.counterClockwise =
            fullMarginAlong(solver, linear, Eigen::Vector3d(0.0, 0.0, 1.0), out.momentLimit, options.relativeTolerance);
        out.clockwise = fullMarginAlong(solver, linear, Eigen::Vector3d(0.0, 0.0, -1.0), out.momentLimit,
                                        options.relativeTolerance);
    }
    out.ok = true;
    return out;
}

} // namespace prehensile
