#include "quality/LoadMargin.h"

#include "geometry/Transform2.h"
#include "mechanics/Actuation.h"
#include "mechanics/LoadedEquilibrium.h"
#include "mechanics/LoadedEquilibriumSolver.h"
#include "model/PartPath.h"
#include "model/Tolerances.h"
#include "model/Validation.h"
#include "quality/FullLoadMargin.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace prehensile {

namespace {

/// Margins this close, relative, are one: which of them is "first" must not depend on rounding.
constexpr double tieTolerance = 1e-12;

} // namespace

MarginDirection LoadMargin::along(const Eigen::Vector3d& wrench) const
{
    MarginDirection d;
    d.wrench = wrench;
    if (!ok || forceRates.rows() == 0) {
        return d;
    }
    const Eigen::VectorXd rates = forceRates * wrench;
    // A rate that is rounding noise of the largest one lets no contact go.
    const double noise = tolerances::rounding * rates.cwiseAbs().maxCoeff();
    for (Eigen::Index c = 0; c < rates.size(); ++c) {
        if (rates(c) < -noise) {
            const double lambda = normalForces(c) / -rates(c);
            // Ties within rounding (mirror-image contacts) go to the first contact, on every build.
            if (lambda < d.margin * (1.0 - tieTolerance)) {
                d.margin = lambda;
                d.firstContact = static_cast<int>(c);
                d.slips = false;
            }
        }
    }
    if (tangentialRates.rows() != rates.size()) {
        return d;
    }
    // Rolling and sticking contacts slip where |f_t + lambda b| = mu (f_n + lambda a): on the
    // cone's edge f_t = mu f_n or f_t = -mu f_n, whichever the load drives f_t towards first.
    const Eigen::VectorXd shear = tangentialRates * wrench;
    const double shearNoise = tolerances::rounding * (shear.cwiseAbs().maxCoeff() + rates.cwiseAbs().maxCoeff());
    for (Eigen::Index c = 0; c < rates.size(); ++c) {
        const double mu = friction(c);
        if (!(mu >= 0.0)) {
            continue;
        }
        const double fn = normalForces(c);
        const double ft = tangentialForces(c);
        for (const double sign : {1.0, -1.0}) {
            // sign (f_t + lambda b) = mu (f_n + lambda a)
            const double closing = sign * shear(c) - mu * rates(c);
            if (closing > shearNoise) {
                const double lambda = std::max(0.0, mu * fn - sign * ft) / closing;
                if (lambda < d.margin * (1.0 - tieTolerance)) {
                    d.margin = lambda;
                    d.firstContact = static_cast<int>(c);
                    d.slips = true;
                }
            }
        }
    }
    return d;
}

LoadMargin loadMargin(const Grasp& given, const Analysis& analysis, int directions)
{
    std::optional<Grasp> computed;
    const Grasp& grasp = graspWithActualForces(given, computed); // an actuated finger's forces are computed
    LoadMargin out;
    if (analysis.verdict != Verdict::Stable) {
        out.error = std::string("the grasp is ") + verdictName(analysis.verdict) +
                    ": a load margin needs a stable equilibrium (G^fs = 0, H^fs positive definite)";
        return out;
    }
    if (analysis.immobilised > 0) {
        out.error = "the rigid surfaces immobilise the object at first order along " +
                    std::to_string(analysis.immobilised) +
                    " direction(s): a load along them is carried by contact forces the stiffness does not decide "
                    "(statically indeterminate), so it gives no margin; give those surface axes a finite stiffness";
        return out;
    }
    directions = std::max(directions, 4);
    int count = 0;
    for (const FingerAnalysis& f : analysis.fingers) {
        count += static_cast<int>(f.contacts.size());
    }
    out.contacts.reserve(static_cast<std::size_t>(count));
    out.normalForces.resize(count);
    out.tangentialForces.resize(count);
    out.friction.resize(count);
    Eigen::Matrix<double, 3, Eigen::Dynamic> rates(3, count);
    Eigen::Matrix<double, 3, Eigen::Dynamic> shearRates(3, count);
    int c = 0;
    for (std::size_t i = 0; i < analysis.fingers.size(); ++i) {
        const FingerAnalysis& f = analysis.fingers[i];
        const Finger& finger = grasp.fingers[i];
        for (std::size_t k = 0; k < f.contacts.size(); ++k, ++c) {
            ContactRef ref = f.contacts[k];
            ref.finger = static_cast<int>(i);
            out.contacts.push_back(ref);
            const Contact& contact = ref.joint < 0 ? finger.baseContacts[static_cast<std::size_t>(ref.contact)]
                                                   : finger.joints[static_cast<std::size_t>(ref.joint)]
                                                         .link.contacts[static_cast<std::size_t>(ref.contact)];
            out.normalForces(c) = contact.normalForce;
            out.tangentialForces(c) = contact.tangentialForce;
            out.friction(c) = contact.model == ContactModel::Sliding ? -1.0 : contact.friction;
            rates.col(c) = f.normalForceRates.col(static_cast<Eigen::Index>(k));
            shearRates.col(c) = f.tangentialForceRates.cols() > 0
                                    ? Eigen::Vector3d(f.tangentialForceRates.col(static_cast<Eigen::Index>(k)))
                                    : Eigen::Vector3d::Zero();
        }
    }
    // d eps / d applied = H^-1 (H symmetric): row c of the force rates is (H^-1 r_c)^T.
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(analysis.stiffness);
    out.forceRates = ldlt.solve(rates).transpose();
    if ((out.friction.array() >= 0.0).any()) {
        out.tangentialRates = ldlt.solve(shearRates).transpose();
    } else {
        out.tangentialRates.resize(0, 3); // every contact slides: no cone bounds the margin
    }
    out.ok = true;
    const Eigen::Matrix2d toObject = fromPose(grasp.objectPose).topLeftCorner<2, 2>().transpose();
    out.forces.reserve(static_cast<std::size_t>(directions));
    for (int k = 0; k < directions; ++k) {
        const double angle = 2.0 * std::numbers::pi * k / directions;
        Eigen::Vector3d w = Eigen::Vector3d::Zero();
        w.head<2>() = toObject * Eigen::Vector2d(std::cos(angle), std::sin(angle));
        MarginDirection d = out.along(w);
        d.angle = angle;
        // Ties within rounding (a mirror-symmetric grasp) go to the first direction, on every build.
        if (out.forces.empty() || d.margin < out.weakest.margin * (1.0 - tieTolerance)) {
            out.weakest = d;
        }
        out.forces.push_back(d);
    }
    out.counterClockwise = out.along(Eigen::Vector3d(0.0, 0.0, 1.0));
    out.clockwise = out.along(Eigen::Vector3d(0.0, 0.0, -1.0));
    return out;
}

namespace {

/// How far the first contact of a direction is from failing, from its forces: the normal force
/// when it lets go, mu f_n - sign f_t (sign: the edge of the cone it reaches) when it slips. Zero
/// at the margin and linear in the load in the linear model.
double slack(const LoadMargin& margin, const MarginDirection& d, double normal, double tangential)
{
    if (!d.slips) {
        return normal;
    }
    const auto c = static_cast<Eigen::Index>(d.firstContact);
    const double atMargin = margin.tangentialForces(c) + d.margin * margin.tangentialRates.row(c).dot(d.wrench);
    const double sign = atMargin >= 0.0 ? 1.0 : -1.0;
    return margin.friction(c) * normal - sign * tangential;
}

} // namespace

MarginCheck checkMargin(const Grasp& grasp, const Analysis& analysis, const LoadMargin& margin,
                        const MarginDirection& direction, const std::vector<double>& fractions,
                        const MinimizeOptions& options)
{
    MarginCheck out;
    out.direction = direction;
    if (!margin.ok) {
        out.note = margin.error;
        return out;
    }
    if (!std::isfinite(direction.margin) || direction.firstContact < 0) {
        out.note = "the linear model lets no contact go in this direction: there is no margin to check";
        return out;
    }
    const auto c = static_cast<Eigen::Index>(direction.firstContact);
    const double f0 = slack(margin, direction, margin.normalForces(c), margin.tangentialForces(c));
    const double shearRate =
        margin.tangentialRates.rows() > c ? margin.tangentialRates.row(c).dot(direction.wrench) : 0.0;
    const double rate = slack(margin, direction, margin.forceRates.row(c).dot(direction.wrench), shearRate);
    bool agreeing = true;
    for (double fraction : fractions) {
        MarginCheckPoint p;
        p.fraction = fraction;
        p.load = fraction * direction.margin;
        p.linearForce = f0 + p.load * rate;
        const LoadedEquilibrium e = loadedEquilibrium(grasp, analysis, p.load * direction.wrench, options);
        if (!e.ok) {
            p.message = e.message;
            agreeing = false;
            out.points.push_back(p);
            continue;
        }
        p.ok = true;
        p.force = slack(margin, direction, e.normalForces(c), e.tangentialForces(c));
        const double implied = f0 > p.force ? p.load * f0 / (f0 - p.force) : std::numeric_limits<double>::infinity();
        p.relativeDifference = std::abs(implied - direction.margin) / direction.margin;
        if (agreeing && p.relativeDifference <= tolerances::linearMarginAgreement) {
            out.agreesUpTo = std::max(out.agreesUpTo, fraction);
        } else {
            agreeing = false;
        }
        out.points.push_back(p);
    }
    // The nonlinear margin: the full model's along this direction (fullMarginAlong), searched up to
    // four times the linear margin and narrowed to 1e-10 relative.
    const LoadedEquilibriumSolver solver(grasp, analysis, options);
    const FullMarginDirection full =
        fullMarginAlong(solver, margin, direction.wrench, 4.0 * direction.margin, tolerances::fullMarginNarrowing);
    const double low = full.margin;
    if (full.end != FullMarginEnd::NotReached) {
        out.nonlinearMargin = 0.5 * (full.margin + full.endsAt);
        out.nonlinearLetsGo = full.end != FullMarginEnd::LosesStability;
    }
    char buffer[320];
    if (std::isnan(out.nonlinearMargin)) {
        std::snprintf(buffer, sizeof buffer,
                      "the linear margin agrees with the energy minimum to 1e-3 up to %.3g of it; the minimiser "
                      "found no load up to %.3g times the margin where a contact lets go or slips",
                      out.agreesUpTo, low / direction.margin);
    } else {
        std::snprintf(buffer, sizeof buffer,
                      "the linear margin agrees with the energy minimum to 1e-3 up to %.3g of it; in the full "
                      "energy %s at %.6g, %+.3g %% from the linear %.6g",
                      out.agreesUpTo,
                      out.nonlinearLetsGo ? "a contact lets go or slips"
                                          : "the object loses its stable equilibrium (it turns or slides away)",
                      out.nonlinearMargin, 100.0 * (out.nonlinearMargin - direction.margin) / direction.margin,
                      direction.margin);
    }
    out.note = buffer;
    return out;
}

} // namespace prehensile
