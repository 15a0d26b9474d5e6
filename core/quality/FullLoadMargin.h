#pragma once

#include "mechanics/Analysis.h"
#include "mechanics/EnergyMinimizer.h"
#include "model/Grasp.h"
#include "quality/LoadMargin.h"

#include <Eigen/Core>
#include <atomic>
#include <limits>
#include <string>
#include <vector>

namespace prehensile {

class LoadedEquilibriumSolver;

/// What ends the full model's margin along a direction.
enum class FullMarginEnd {
    LosesStability, ///< the object loses its stable equilibrium (the loaded stiffness stops being
                    ///< positive definite, or the minimum jumps away): it turns or slides out
    ContactLetsGo,  ///< a contact's normal force reaches zero
    ContactSlips,   ///< a rolling or sticking contact reaches the edge of its friction cone
    NotReached,     ///< neither, up to the search limit
};

/// "loses stable equilibrium", "contact lets go", "contact slips", "not reached".
const char* fullMarginEndName(FullMarginEnd end);

/// The full model's margin along one load direction.
struct FullMarginDirection {
    /// Force directions: the angle of the force in the base frame, rad; pure moments: NaN.
    double angle = std::numeric_limits<double>::quiet_NaN();
    Eigen::Vector3d wrench = Eigen::Vector3d::Zero();              ///< the unit applied wrench, object frame
    double linearMargin = std::numeric_limits<double>::infinity(); ///< LoadMargin::along, N or Nm
    /// The largest load along `wrench` (N, or Nm for a moment) at which the full energy was found
    /// to have a stable equilibrium with every contact pressing (and inside its cone), on the
    /// branch followed from no load; the search limit when nothing ended it.
    double margin = 0.0;
    /// The smallest load found to end it, within the tolerance above `margin`; +inf when not reached.
    double endsAt = std::numeric_limits<double>::infinity();
    FullMarginEnd end = FullMarginEnd::NotReached;
    int contact = -1; ///< index into LoadMargin::contacts of the contact that lets go or slips; -1 otherwise
    int solves = 0;   ///< loaded equilibria solved along this direction
    Eigen::Vector3d eps = Eigen::Vector3d::Zero(); ///< the object's displacement at `margin` (m, m, rad)
};

struct FullMarginOptions {
    int directions = 36;             ///< force directions evenly spaced from 0 (>= 4)
    double relativeTolerance = 1e-3; ///< endsAt - margin <= this times endsAt
    bool moments = true;             ///< also the pure moments either way
    /// Also the linear model's weakest direction and the two half a ring step either side of the
    /// ring's weakest; false: the ring only (a curve beside the linear one at the same angles).
    bool refine = true;
    /// Raised by another thread to stop early (the result is then not ok, error "cancelled").
    const std::atomic<bool>* cancel = nullptr;
    MinimizeOptions minimize;
};

/// The load margin in the full energy (docs/analysis.md, "Load margin"): along each direction the
/// largest load for which the explicit energy still has a stable equilibrium with every contact
/// force compressive, found by continuation in the load magnitude (each loaded equilibrium starts
/// from the last, LoadedEquilibriumSolver) with the end bracketed and then narrowed by secant
/// predictions on the events (lambda_min of the loaded stiffness relative to H^fs, squared, and
/// every contact's normal force and friction slack) safeguarded by bisection, to
/// relativeTolerance.
struct FullLoadMargin {
    bool ok = false;
    std::string error; ///< why there is none; empty when ok
    double relativeTolerance = 1e-3;
    double forceLimit = 0.0;  ///< N: the search along force directions stops here
    double momentLimit = 0.0; ///< Nm: and along the moments here
    /// Force directions, angles ascending: the ring and, with options.refine, the linear model's
    /// weakest direction and the two either side of the ring's weakest, half a ring step away.
    std::vector<FullMarginDirection> forces;
    FullMarginDirection weakest;          ///< of `forces`, the smallest margin
    FullMarginDirection counterClockwise; ///< the pure moment +1 Nm (when options.moments)
    FullMarginDirection clockwise;        ///< the pure moment -1 Nm
};

/// `linear` must be loadMargin(grasp, analysis, ...) and `analysis` that of `grasp`.
FullLoadMargin fullLoadMargin(const Grasp& grasp, const Analysis& analysis, const LoadMargin& linear,
                              const FullMarginOptions& options = {});

/// One direction: `wrench` a unit wrench in the object frame, the search up to `limit`.
FullMarginDirection fullMarginAlong(const LoadedEquilibriumSolver& solver, const LoadMargin& linear,
                                    const Eigen::Vector3d& wrench, double limit, double relativeTolerance);

} // namespace prehensile
