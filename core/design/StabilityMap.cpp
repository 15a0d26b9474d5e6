#include "design/StabilityMap.h"

#include "collision/LayoutFinding.h"
#include "design/DesignLoop.h"
#include "design/DesignPoint.h"
#include "mechanics/EigenvalueSign.h"
#include "model/EnumNames.h"
#include "model/Validation.h"
#include "quality/GraspQuality.h"
#include "quality/LoadMargin.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace prehensile {

namespace {

struct QuantityName {
    MapQuantity quantity;
    const char* name;
};

constexpr std::array<QuantityName, 6> quantityNames{{{MapQuantity::LambdaMin, "lambda_min"},
                                                     {MapQuantity::Lambda2, "lambda_2"},
                                                     {MapQuantity::Lambda3, "lambda_3"},
                                                     {MapQuantity::LoadMargin, "margin"},
                                                     {MapQuantity::EpsilonL1, "epsilon"},
                                                     {MapQuantity::Valid, "valid"}}};

constexpr double none = std::numeric_limits<double>::quiet_NaN();

DesignSteps designSteps(const MapOptions& options)
{
    DesignSteps steps;
    steps.followOutline = options.followOutline;
    steps.reclose = options.reclose;
    steps.rebalance = options.rebalance;
    return steps;
}

/// Which eigenvalue a quantity is (0 to 2), or -1.
int eigenvalueIndex(MapQuantity quantity)
{
    switch (quantity) {
    case MapQuantity::LambdaMin:
        return 0;
    case MapQuantity::Lambda2:
        return 1;
    case MapQuantity::Lambda3:
        return 2;
    default:
        return -1;
    }
}

/// The quantity of the design w holds with both values set; sets verdict, failure when a step
/// before the analysis failed, and sign for an eigenvalue quantity (eigenvalueSign: the sweep's
/// rule).
double valueAt(DesignWorkspace& w, double xValue, double yValue, const MapOptions& options, Verdict& verdict,
               MapPointFailure& failure, signed char& sign)
{
    verdict = Verdict::Degenerate;
    failure = MapPointFailure::None;
    sign = 0;
    const std::array<double, 2> values{xValue, yValue};
    std::optional<Grasp> moved;
    std::string why;
    bool invalidValue = false;
    const Grasp* g = w.apply(values, designSteps(options), moved, &why, &invalidValue);
    if (g == nullptr) {
        // No outline of that size, a hand that cannot close, forces that cannot balance: which
        // one, from the steps asked for (re-closing runs before re-balancing).
        const bool rebalanceFailed =
            options.rebalance && (!options.reclose || why.starts_with("the forces do not balance"));
        failure = invalidValue      ? MapPointFailure::OutlineNotValid
                  : rebalanceFailed ? MapPointFailure::RebalanceFailed
                                    : MapPointFailure::RecloseFailed;
        return none;
    }
    AnalysisOptions analysisOptions;
    analysisOptions.sensitivities = false;
    thread_local Analysis a; // a map's worker analyses cell after cell: the storage is reused
    analyzeInto(*g, analysisOptions, a);
    verdict = a.verdict;
    if (const int k = eigenvalueIndex(options.quantity); k >= 0 && a.valid()) {
        sign =
            static_cast<signed char>(eigenvalueSign(a.eigenvalues, k, analysisOptions.tolerances.relativeEigenvalue));
    }
    switch (options.quantity) {
    case MapQuantity::LambdaMin:
        return a.valid() ? a.eigenvalues(0) : none;
    case MapQuantity::Lambda2:
        return a.valid() ? a.eigenvalues(1) : none;
    case MapQuantity::Lambda3:
        return a.valid() ? a.eigenvalues(2) : none;
    case MapQuantity::LoadMargin: {
        const LoadMargin m = loadMargin(*g, a, 360);
        return m.ok ? m.weakest.margin : none;
    }
    case MapQuantity::EpsilonL1:
        return graspQuality(*g).epsilonL1;
    case MapQuantity::Valid:
        return graspValid(a.stable(), summarizeLayout(checkLayout(*g))) ? 1.0 : 0.0;
    }
    return none;
}

std::string checkAxis(const MapAxis& axis, const char* name)
{
    if (!std::isfinite(axis.from) || !std::isfinite(axis.to) || !std::isfinite(axis.to - axis.from)) {
        return std::string(name) + ": expected a finite range whose span is finite, got " + formatNumber(axis.from) +
               " to " + formatNumber(axis.to);
    }
    if (axis.from == axis.to) {
        return std::string(name) + ": expected two different ends of the range, got " + formatNumber(axis.from) +
               " twice";
    }
    if (axis.steps < 2 || axis.steps > maxMapSteps) {
        return std::string(name) + ": expected 2 to " + std::to_string(maxMapSteps) + " steps, got " +
               std::to_string(axis.steps);
    }
    return {};
}

} // namespace

const char* mapPointFailureName(MapPointFailure failure)
{
    static constexpr EnumName<MapPointFailure> names[] = {{MapPointFailure::None, ""},
                                                          {MapPointFailure::OutlineNotValid, "outline not valid"},
                                                          {MapPointFailure::RecloseFailed, "re-closing failed"},
                                                          {MapPointFailure::RebalanceFailed, "re-balance failed"},
                                                          {MapPointFailure::NotComputed, "not computed"}};
    return nameOf(names, failure, "");
}

const char* mapQuantityName(MapQuantity quantity)
{
    for (const QuantityName& q : quantityNames) {
        if (q.quantity == quantity) {
            return q.name;
        }
    }
    return "lambda_min";
}

std::optional<MapQuantity> mapQuantityFromName(std::string_view name)
{
    for (const QuantityName& q : quantityNames) {
        if (name == q.name) {
            return q.quantity;
        }
    }
    return std::nullopt;
}

StabilityMap stabilityMap(const Grasp& grasp, const MapAxis& x, const MapAxis& y, const MapOptions& options)
{
    StabilityMap map;
    map.x = x;
    map.y = y;
    map.quantity = options.quantity;
    for (const auto& [axis, name] : {std::pair{&x, "x"}, std::pair{&y, "y"}}) {
        if (std::string why = checkAxis(*axis, name); !why.empty()) {
            map.error = why;
            return map;
        }
    }
    if (x.path == y.path) {
        map.error = "y: the same parameter as x (" + x.path + "): a map needs two";
        return map;
    }
    {
        const std::vector<std::string> paths{x.path, y.path};
        if (options.reclose && grasp.objectShape.kind == OutlineKind::None) {
            map.error = "reclose: the object has no outline to close the hand on";
            return map;
        }
        for (const auto& [path, name] : {std::pair{&x.path, "x: "}, std::pair{&y.path, "y: "}}) {
            if (std::string why = checkDesignParameters(grasp, {*path}, {}); !why.empty()) {
                map.error = name + why;
                return map;
            }
        }
        const DesignWorkspace probe(grasp, paths);
        map.xUnit = probe.parameters()[0].unit;
        map.yUnit = probe.parameters()[1].unit;
        map.currentX = probe.parameters()[0].ref.value();
        map.currentY = probe.parameters()[1].ref.value();
    }
    map.ok = true;
    map.values = Eigen::MatrixXd::Constant(y.steps, x.steps, none);
    const std::size_t points = static_cast<std::size_t>(x.steps) * static_cast<std::size_t>(y.steps);
    map.verdicts.assign(points, Verdict::Degenerate);
    map.failures.assign(points, MapPointFailure::NotComputed);
    if (eigenvalueIndex(options.quantity) >= 0) {
        map.signs.assign(points, 0);
    }
    // Rows are handed out one at a time; each point's value depends on its two values alone.
    DesignLoopOptions loop;
    loop.designs = points;
    loop.blockSize = static_cast<std::size_t>(x.steps);
    loop.fresh = options.reclose || options.rebalance;
    loop.threads = options.threads;
    loop.cancel = options.cancel;
    struct Visitor {
        StabilityMap& map;
        const MapOptions& options;
        void operator()(std::size_t k, DesignWorkspace& w)
        {
            const auto steps = static_cast<std::size_t>(map.x.steps);
            const auto i = static_cast<int>(k % steps);
            const auto j = static_cast<int>(k / steps);
            signed char sign = 0;
            map.values(j, i) = valueAt(w, map.x.at(i), map.y.at(j), options, map.verdicts[k], map.failures[k], sign);
            if (!map.signs.empty()) {
                map.signs[k] = sign;
            }
            if (options.pointsDone != nullptr) {
                options.pointsDone->fetch_add(1, std::memory_order_relaxed);
            }
        }
        void blockDone(std::size_t, std::size_t) const
        {
            if (options.rowsDone != nullptr) {
                options.rowsDone->fetch_add(1);
            }
        }
    };
    map.cancelled = forEachDesign(grasp, {x.path, y.path}, loop, [&map, &options] { return Visitor{map, options}; });
    return map;
}

std::vector<ContourSegment> zeroContour(const StabilityMap& map, double relativeZero)
{
    std::vector<ContourSegment> segments;
    const Eigen::MatrixXd& v = map.values;
    if (!map.ok || v.rows() < 2 || v.cols() < 2) {
        return segments;
    }
    double largest = 0.0;
    for (Eigen::Index k = 0; k < v.size(); ++k) {
        if (std::isfinite(v.data()[k])) {
            largest = std::max(largest, std::abs(v.data()[k]));
        }
    }
    const double zero = relativeZero * largest;
    const auto signOf = [zero](double value) {
        if (!std::isfinite(value) || std::abs(value) <= zero) {
            return 0;
        }
        return value > 0.0 ? 1 : -1;
    };
    const auto columns = static_cast<std::size_t>(v.cols());
    const bool pointSigns = map.signs.size() == static_cast<std::size_t>(v.size());
    const auto sign = [&](int j, int i) {
        const auto at = static_cast<std::size_t>(j) * columns + static_cast<std::size_t>(i);
        return pointSigns ? static_cast<int>(map.signs[at]) : signOf(v(j, i));
    };
    // The point on the edge from p to q (parameter values) where the linear interpolation of
    // the values vp, vq is zero: the sweep's zero crossing formula.
    const auto cross = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, double vp, double vq) {
        return Eigen::Vector2d(p + (q - p) * (vp / (vp - vq)));
    };
    for (int j = 0; j + 1 < static_cast<int>(v.rows()); ++j) {
        for (int i = 0; i + 1 < static_cast<int>(v.cols()); ++i) {
            // Corners counter-clockwise from (i, j).
            const std::array<Eigen::Vector2d, 4> p{
                Eigen::Vector2d(map.x.at(i), map.y.at(j)), Eigen::Vector2d(map.x.at(i + 1), map.y.at(j)),
                Eigen::Vector2d(map.x.at(i + 1), map.y.at(j + 1)), Eigen::Vector2d(map.x.at(i), map.y.at(j + 1))};
            const std::array<double, 4> value{v(j, i), v(j, i + 1), v(j + 1, i + 1), v(j + 1, i)};
            std::array<int, 4> s{};
            bool signless = false;
            const std::array<std::array<int, 2>, 4> corner{{{j, i}, {j, i + 1}, {j + 1, i + 1}, {j + 1, i}}};
            for (std::size_t k = 0; k < 4; ++k) {
                s[k] = sign(corner[k][0], corner[k][1]);
                signless = signless || s[k] == 0;
            }
            if (signless) {
                continue;
            }
            // The crossing on each edge k (corner k to k + 1) whose ends differ in sign.
            std::vector<int> edges;
            for (int k = 0; k < 4; ++k) {
                if (s[static_cast<std::size_t>(k)] != s[static_cast<std::size_t>((k + 1) % 4)]) {
                    edges.push_back(k);
                }
            }
            const auto at = [&](int k) {
                const std::size_t a = static_cast<std::size_t>(k);
                const std::size_t b = static_cast<std::size_t>((k + 1) % 4);
                return cross(p[a], p[b], value[a], value[b]);
            };
            if (edges.size() == 2) {
                segments.push_back({at(edges[0]), at(edges[1])});
            } else if (edges.size() == 4) {
                // A saddle: the centre's mean decides which corners the contour separates.
                const double centre = 0.25 * (value[0] + value[1] + value[2] + value[3]);
                if ((centre > 0.0) == (s[0] > 0)) {
                    // corners 0 and 2 joined through the centre: corners 1 and 3 are cut off
                    segments.push_back({at(0), at(1)});
                    segments.push_back({at(2), at(3)});
                } else {
                    // corners 1 and 3 joined: corners 0 and 2 are cut off
                    segments.push_back({at(3), at(0)});
                    segments.push_back({at(1), at(2)});
                }
            }
        }
    }
    return segments;
}

} // namespace prehensile
