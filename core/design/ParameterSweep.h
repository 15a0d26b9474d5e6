#pragma once

#include "mechanics/Analysis.h"
#include "model/Grasp.h"
#include "model/Tolerances.h"

#include <Eigen/Core>
#include <atomic>
#include <limits>
#include <string>
#include <vector>

namespace prehensile {

/// Most points of a sweep: a point takes about 160 bytes from sweepParameter to a Python
/// caller's arrays, so a million take about 160 MB.
inline constexpr int maxSweepSteps = 1000000;

struct SweepOptions {
    AnalysisOptions analysis{.sensitivities = false, .tolerances = {}};
    /// Re-apply the outline curvatures (applyOutlineCurvatures) at every step, so that contacts
    /// whose kappa_o follows the outline keep following it while a position or pose is swept.
    /// A swept kappa_o itself stops following the outline.
    bool followOutline = false;
    /// Also the grasp measures at every step (force closure, epsilon L1, load margins): many
    /// times the analysis of a point, so only on request.
    bool measures = false;
    /// Checked before every step; when it reads true the sweep stops and returns the points done.
    const std::atomic<bool>* cancel = nullptr;
};

/// One step of a sweep: the parameter value and what analyze() says there.
struct SweepPoint {
    double value = 0.0;
    Verdict verdict = Verdict::Degenerate;
    bool valid = false;                                    ///< analysis exists (not degenerate)
    Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero(); ///< ascending; zero when not valid
    Eigen::Vector3d wrench = Eigen::Vector3d::Zero();      ///< G^fs; zero when not valid
    /// With SweepOptions::measures: graspQuality and loadMargin at this value. A margin is NaN
    /// when the grasp is not stable there (loadMargin's why), +inf when unbounded.
    bool forceClosed = false;
    double epsilonL1 = 0.0;
    double marginWeakest = std::numeric_limits<double>::quiet_NaN();          ///< N
    double marginCounterClockwise = std::numeric_limits<double>::quiet_NaN(); ///< Nm
    double marginClockwise = std::numeric_limits<double>::quiet_NaN();        ///< Nm
};

/// Where lambda_1 changes sign between two valid neighbouring steps, by linear interpolation.
struct ZeroCrossing {
    double value = 0.0;
    bool stabilityLost = false; ///< lambda_1 goes from > 0 to < 0 as the parameter runs from `from` to `to`
};

struct SweepResult {
    bool ok = false;        ///< the path resolved and the range is usable
    bool cancelled = false; ///< stopped by SweepOptions::cancel; points holds the steps done
    std::string error;      ///< bad path or range, naming it
    std::string path;
    std::string unit;
    double currentValue = 0.0; ///< the parameter's value in the grasp given
    std::vector<SweepPoint> points;
    std::vector<ZeroCrossing> zeroCrossings;
};

/// Analyses the grasp with the parameter at `path` (resolveParameter) set to `steps` values
/// evenly spaced over [from, to], both ends included (steps >= 2; from may exceed to). Every point
/// is analyze() of a copy of the grasp with that value (and, with followOutline, the outline's
/// curvatures applied), so it equals what the editor would show for it. A value of the outline
/// (object.outline.radius, ...) always applies the outline's curvatures, through which alone it
/// enters the analysis; a step at which the outline is not valid (a radius <= 0) has no analysis.
/// Safe to run on a worker thread: it reads only its arguments.
SweepResult sweepParameter(const Grasp& grasp, const std::string& path, double from, double to, int steps,
                           const SweepOptions& options = {});

/// The sign changes of lambda_1 along the points, interpolated linearly between the two steps
/// that enclose each. The sign is eigenvalueSign's (EigenvalueSign.h, as a map's zero contour):
/// a lambda_1 within relativeZero of the point's largest |lambda| counts as zero and has no sign
/// (a marginal grasp stays marginal); no crossing spans an invalid step.
std::vector<ZeroCrossing> eigenvalueZeroCrossings(const std::vector<SweepPoint>& points,
                                                  double relativeZero = tolerances::relativeZero);

} // namespace prehensile
