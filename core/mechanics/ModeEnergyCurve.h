#pragma once

#include "mechanics/Analysis.h"
#include "mechanics/EnergyMinimizer.h"
#include "model/Grasp.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace prehensile {

struct ModeEnergyOptions {
    /// false: minimise the energy over (alpha, beta) at every amplitude (the large motion);
    /// true: let the fingers follow at first order, (alpha, beta) = Q_i^T eps, eq. (30).
    bool firstOrder = false;
    MinimizeOptions minimize;
};

struct ModeEnergyPoint {
    double amplitude = 0.0;        ///< a: eps_o = a v_p (units of v_p: m, m, rad)
    double energy = 0.0;           ///< U^fs(a v_p) - U^fs(0), J, with (alpha, beta) minimised or first order
    double quadratic = 0.0;        ///< 1/2 lambda_p a^2, J: the linear analysis' prediction
    int iterations = 0;            ///< Newton iterations, summed over the fingers (0 for first order)
    double relativeGradient = 0.0; ///< LargeMotionResult::relativeGradient at the minimum (0 for first order)
};

/// The energy along one eigenmode of H^fs against the quadratic the linear analysis predicts.
struct ModeEnergyCurve {
    bool ok = false;
    std::string message; ///< why there is no curve; names the amplitude where a minimisation failed
    int mode = 0;        ///< index into Analysis::eigenvalues (0 = lambda_1, the smallest)
    double eigenvalue = 0.0;
    Eigen::Vector3d eigenvector = Eigen::Vector3d::Zero();
    std::vector<ModeEnergyPoint> points; ///< amplitudes ascending
};

/// U^fs(a v_p) - U^fs(0) for `steps` amplitudes evenly spaced over [-amplitude, amplitude]
/// (both ends included), against 1/2 lambda_p a^2 (eq. (33): H^fs is the Hessian of U^fs once
/// alpha and beta are minimised out). The minimisation starts at the amplitude nearest 0 from the
/// first-order motion and walks outwards, each point warm-started from its neighbour. `mode` is
/// the index into analysis.eigenvalues; the analysis must be that of `grasp` and valid.
ModeEnergyCurve modeEnergyCurve(const Grasp& grasp, const Analysis& analysis, int mode, double amplitude, int steps,
                                const ModeEnergyOptions& options = {});

} // namespace prehensile
