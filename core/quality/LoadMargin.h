#pragma once

#include "mechanics/Analysis.h"
#include "mechanics/EnergyMinimizer.h"
#include "model/ContactRef.h"
#include "model/Grasp.h"

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

namespace prehensile {

/// The largest load along one direction before the first contact lets go.
struct MarginDirection {
    /// Force directions: the angle of the force in the base frame, rad (from +x, counter-clockwise).
    /// Pure moments: NaN.
    double angle = std::numeric_limits<double>::quiet_NaN();
    /// The unit applied wrench in the object frame: (cos, sin, 0) turned into the object frame,
    /// or (0, 0, +-1) for a pure moment.
    Eigen::Vector3d wrench = Eigen::Vector3d::Zero();
    /// The largest load along `wrench`, N (force directions) or Nm (moments), at which the first
    /// contact's normal force reaches zero in the linear model; +inf when every normal force
    /// stays or grows (the linear model lets no contact go in that direction).
    double margin = std::numeric_limits<double>::infinity();
    int firstContact = -1; ///< index into LoadMargin::contacts of the contact that lets go; -1 with an infinite margin
    /// true: the first contact (rolling or sticking) slips there, its |f_t| reaching friction * f_n;
    /// false: its normal force reaches zero.
    bool slips = false;
};

/// The load margin of a stable grasp (docs/analysis.md, "Load margin"): an extra wrench lambda d
/// on the object moves it by eps = lambda H^fs^-1 d (the fingers following at first order), and
/// changes every contact's normal force by lambda r_c . H^fs^-1 d, with r_c the rate
/// FingerAnalysis::normalForceRates. The margin along d is the smallest lambda that brings a
/// normal force to zero, or a rolling or sticking contact's tangential force (rate
/// FingerAnalysis::tangentialForceRates) to the edge of its friction cone, |f_t| = mu f_n. A sliding
/// contact carries no friction, so only its normal force bounds the margin.
struct LoadMargin {
    bool ok = false;
    std::string error; ///< why there is no margin (the grasp is not in a stable equilibrium); empty when ok
    std::vector<ContactRef> contacts; ///< in the order of the analysis
    Eigen::VectorXd normalForces;     ///< the contacts' normal forces with the grasp's own loads, N
    /// Row c: d(normal force c) / d(applied wrench), N per (N, N, Nm): r_c^T H^fs^-1.
    Eigen::Matrix<double, Eigen::Dynamic, 3> forceRates;
    Eigen::VectorXd tangentialForces; ///< f_t per contact, N (0 at sliding contacts)
    /// Row c: d(tangential force c) / d(applied wrench), like forceRates; no rows when every
    /// contact slides.
    Eigen::Matrix<double, Eigen::Dynamic, 3> tangentialRates;
    /// Per contact: its friction coefficient if it rolls or sticks (the cone bounds the margin),
    /// -1 if it slides (no cone).
    Eigen::VectorXd friction;
    std::vector<MarginDirection> forces; ///< one per force direction, angles ascending from 0
    MarginDirection counterClockwise;    ///< the pure moment +1 Nm
    MarginDirection clockwise;           ///< the pure moment -1 Nm
    MarginDirection weakest;             ///< the force direction of the smallest margin (of `forces`)

    /// The margin along any unit wrench in the object frame (same rule as the directions).
    MarginDirection along(const Eigen::Vector3d& wrench) const;
};

/// The margin over `directions` evenly spaced force directions (>= 4) and the two pure moments.
/// `analysis` must be that of `grasp`.
LoadMargin loadMargin(const Grasp& grasp, const Analysis& analysis, int directions = 360);

/// One load of a check of the linear margin against the explicit energy.
struct MarginCheckPoint {
    double fraction = 0.0; ///< of the margin
    double load = 0.0;     ///< N or Nm
    /// The first contact's normal force, linear model, N; for a contact that slips its friction
    /// slack mu f_n - |f_t| instead (zero at the margin).
    double linearForce = 0.0;
    double force = 0.0; ///< the same from the energy minimum (loadedEquilibrium), N
    /// The margin the minimum implies, load f0 / (f0 - force), against the linear margin: relative
    /// difference |implied - margin| / margin.
    double relativeDifference = 0.0;
    bool ok = false;
    std::string message; ///< why the minimisation failed, when it did
};

/// The linear margin along one direction checked against the nonlinear minimiser: the load is
/// applied at each fraction of the margin, the energy minimised over eps and every finger's
/// (alpha, beta), and the first contact's normal force compared with the linear prediction. The
/// nonlinear margin (where that force reaches zero in the full energy) is found by bisection
/// when the minimiser holds that far.
struct MarginCheck {
    MarginDirection direction;
    std::vector<MarginCheckPoint> points;
    /// The largest checked fraction up to which every point agrees to 1e-3 relative; 0 if none.
    double agreesUpTo = 0.0;
    /// The load at which the full energy first fails: a contact's normal force reaches zero, or
    /// the object loses its stable equilibrium (the reduced Hessian stops being positive
    /// definite: it turns or slides away); NaN when neither happens up to 4 times the margin.
    double nonlinearMargin = std::numeric_limits<double>::quiet_NaN();
    bool nonlinearLetsGo = false; ///< true: a contact lets go there; false: the equilibrium is lost
    std::string note;             ///< where the two part, in words
};

MarginCheck checkMargin(const Grasp& grasp, const Analysis& analysis, const LoadMargin& margin,
                        const MarginDirection& direction, const std::vector<double>& fractions,
                        const MinimizeOptions& options = {});

} // namespace prehensile
