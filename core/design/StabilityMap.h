#pragma once

#include "mechanics/Analysis.h"
#include "model/Grasp.h"
#include "model/Tolerances.h"

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace prehensile {

/// What a stability map shows at each point (docs/design.md, "Stability maps").
enum class MapQuantity {
    LambdaMin,  ///< lambda_1 of H^fs (its unit: N/m or Nm/rad, as the eigenvector is)
    Lambda2,    ///< lambda_2
    Lambda3,    ///< lambda_3
    LoadMargin, ///< the weakest force of the load margin, N (none where the grasp is not stable)
    EpsilonL1,  ///< Ferrari and Canny's epsilon L1 (0 without force closure)
    Valid       ///< 1 where the grasp is stable and its layout has no error, else 0
};

/// "lambda_min", "lambda_2", "lambda_3", "margin", "epsilon", "valid": the words of the CLI.
const char* mapQuantityName(MapQuantity quantity);
std::optional<MapQuantity> mapQuantityFromName(std::string_view name);

/// Most steps along one axis of a map (a million points in all).
inline constexpr int maxMapSteps = 1000;

/// The step that left a point of a map without an analysis, before analyze() could run.
enum class MapPointFailure : std::uint8_t {
    None,            ///< the point was analysed (its verdict says how it went)
    OutlineNotValid, ///< the values give an outline of no size (a radius <= 0)
    RecloseFailed,   ///< the hand does not close on the object there
    RebalanceFailed, ///< the normal forces cannot be balanced there
    NotComputed      ///< the map was cancelled before the point
};

/// "outline not valid", "re-closing failed", "re-balance failed", "not computed"; "" for None.
const char* mapPointFailureName(MapPointFailure failure);

/// One axis of a map: the parameter at `path` (as sweep takes it) over `steps` evenly spaced
/// values from `from` to `to`, both ends included.
struct MapAxis {
    std::string path;
    double from = 0.0;
    double to = 0.0;
    int steps = 0;
    /// The value of step k, exact at both ends.
    double at(int k) const { return k == steps - 1 ? to : from + (to - from) * (static_cast<double>(k) / (steps - 1)); }
};

struct MapOptions {
    MapQuantity quantity = MapQuantity::LambdaMin;
    /// Re-apply the outline's curvatures at every point (contacts whose kappa_o follows it), as
    /// sweep's followOutline.
    bool followOutline = false;
    /// Re-close the hand on the object at every point (keepFingersClosed: the contacts back on
    /// the outline, the forces balanced and scaled to the grasp's total). Needs an outline.
    bool reclose = false;
    /// Re-balance the normal forces at every point (balanceForces), so that G^fs = 0 there.
    bool rebalance = false;
    /// Worker threads; 0: one per hardware thread. The values do not depend on it.
    int threads = 0;
    /// Checked before every point; when it reads true the map stops (cancelled, values NaN beyond):
    /// a map over a slow grasp stops within a point's time, not a row's.
    const std::atomic<bool>* cancel = nullptr;
    /// Incremented as each row is done, for a progress bar.
    std::atomic<int>* rowsDone = nullptr;
    /// Incremented as each point is done, for progress and an estimate of the time left.
    std::atomic<long>* pointsDone = nullptr;
};

/// A stability map: the quantity over the grid of two parameters.
struct StabilityMap {
    bool ok = false;        ///< both paths resolved and the ranges are usable
    bool cancelled = false; ///< stopped by MapOptions::cancel
    std::string error;      ///< a bad path, range or option, naming it
    MapAxis x;
    MapAxis y;
    std::string xUnit;
    std::string yUnit;
    double currentX = 0.0; ///< the parameters' values in the grasp given
    double currentY = 0.0;
    MapQuantity quantity = MapQuantity::LambdaMin;
    /// values(j, i): the quantity at (x.at(i), y.at(j)); NaN where there is none (no analysis,
    /// no margin where the grasp is not stable, a point whose re-closing or re-balancing failed),
    /// +infinity for an eigenvalue rigid surfaces immobilise at first order.
    Eigen::MatrixXd values;
    /// The verdict at each point, row by row (index j * x.steps + i); Degenerate where a step
    /// failed before the analysis (failures says which).
    std::vector<Verdict> verdicts;
    /// The step that failed at each point, in the same order; None where the point was analysed.
    std::vector<MapPointFailure> failures;
    /// For an eigenvalue quantity: its sign at each point by eigenvalueSign (the sweep's rule, with
    /// the point's own eigenvalues and the verdict's tolerance), row by row; the zero contour
    /// follows it. Empty for the other quantities.
    std::vector<signed char> signs;
};

/// Maps the quantity over x times y. Each point is what analyze() (and the measure) gives for a
/// copy of the grasp with both values set (and the options' outline, re-closing and re-balancing
/// applied), exactly as a sweep's point is: so a row equals the sweep of x at that y. Rows are
/// shared between worker threads; every point starts from the grasp given, so the result is
/// the same for any thread count. Safe to run on a worker thread: it reads only its arguments.
StabilityMap stabilityMap(const Grasp& grasp, const MapAxis& x, const MapAxis& y, const MapOptions& options = {});

/// One segment of a contour, in parameter values (x, y).
struct ContourSegment {
    Eigen::Vector2d a = Eigen::Vector2d::Zero();
    Eigen::Vector2d b = Eigen::Vector2d::Zero();
};

/// Where the map's values cross zero (lambda_min: where stability is lost), by marching squares:
/// each segment end lies on a grid edge whose two values have opposite signs, at the point where
/// the value interpolated linearly along that edge is zero (as a sweep's zero crossing), so the
/// contour meets a row or a column exactly where the sweep along it crosses. The signs are the
/// map's `signs` (an eigenvalue: the sweep's rule, point by point); for another quantity a value
/// within relativeZero of the largest finite |value| counts as zero and has no sign. A cell with a
/// corner that has none (NaN, infinite or zero) has no segment. A cell whose four signs alternate
/// (a saddle) is split by the sign of its centre's mean.
std::vector<ContourSegment> zeroContour(const StabilityMap& map, double relativeZero = tolerances::relativeZero);

} // namespace prehensile
