// Stability maps (docs/design.md, "Stability maps"): every point is analyze() of the grasp with
// both values set, the result does not depend on the thread count, and the zero contour meets
// each row and column where the sweep along it crosses zero.

#include "design/StabilityMap.h"
#include "TestGrasps.h"
#include "collision/LayoutFinding.h"
#include "design/ParameterSweep.h"
#include "mechanics/EigenvalueSign.h"
#include "mechanics/ParameterPath.h"
#include "quality/GraspQuality.h"
#include "quality/LoadMargin.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

using namespace prehensile;

namespace {

const char* const xPath = "fingers[0].joints[1].contacts[0].kappa_o";
const char* const yPath = "fingers[1].joints[1].contacts[0].kappa_o";

/// Bit for bit, NaN equal to NaN.
bool same(double a, double b)
{
    return (std::isnan(a) && std::isnan(b)) || a == b;
}

Grasp withValues(const Grasp& g, double x, double y)
{
    Grasp copy = g;
    resolveParameter(copy, xPath).ref.set(x);
    resolveParameter(copy, yPath).ref.set(y);
    return copy;
}

} // namespace

TEST(StabilityMap, EveryPointEqualsAnalyzeWithBothValuesSet)
{
    const Grasp g = test::paperExample();
    const MapAxis x{xPath, 0.0, 300.0, 13};
    const MapAxis y{yPath, 20.0, 260.0, 9};
    for (const MapQuantity q : {MapQuantity::LambdaMin, MapQuantity::Lambda3, MapQuantity::LoadMargin,
                                MapQuantity::EpsilonL1, MapQuantity::Valid}) {
        MapOptions options;
        options.quantity = q;
        const StabilityMap map = stabilityMap(g, x, y, options);
        ASSERT_TRUE(map.ok) << map.error;
        ASSERT_EQ(map.values.rows(), 9);
        ASSERT_EQ(map.values.cols(), 13);
        EXPECT_EQ(map.xUnit, "1/m");
        EXPECT_EQ(map.currentX, 100.0);
        for (int j = 0; j < 9; ++j) {
            for (int i = 0; i < 13; ++i) {
                const Grasp copy = withValues(g, x.at(i), y.at(j));
                const Analysis a = analyze(copy, AnalysisOptions{.sensitivities = false, .tolerances = {}});
                double expected = std::nan("");
                switch (q) {
                case MapQuantity::LambdaMin:
                    expected = a.eigenvalues(0);
                    break;
                case MapQuantity::Lambda3:
                    expected = a.eigenvalues(2);
                    break;
                case MapQuantity::LoadMargin: {
                    const LoadMargin m = loadMargin(copy, a, 360);
                    expected = m.ok ? m.weakest.margin : std::nan("");
                    break;
                }
                case MapQuantity::EpsilonL1:
                    expected = graspQuality(copy).epsilonL1;
                    break;
                case MapQuantity::Valid:
                    expected = graspValid(a.stable(), summarizeLayout(checkLayout(copy))) ? 1.0 : 0.0;
                    break;
                default:
                    break;
                }
                EXPECT_TRUE(same(map.values(j, i), expected))
                    << mapQuantityName(q) << " at (" << x.at(i) << ", " << y.at(j) << "): " << map.values(j, i)
                    << " vs " << expected;
                EXPECT_EQ(map.verdicts[static_cast<std::size_t>(j * 13 + i)], a.verdict);
            }
        }
    }
}

TEST(StabilityMap, TheThreadCountChangesNothing)
{
    const Grasp g = test::paperExample();
    MapOptions one;
    one.threads = 1;
    MapOptions four;
    four.threads = 4;
    const StabilityMap a = stabilityMap(g, {xPath, 0.0, 300.0, 21}, {yPath, 0.0, 300.0, 17}, one);
    const StabilityMap b = stabilityMap(g, {xPath, 0.0, 300.0, 21}, {yPath, 0.0, 300.0, 17}, four);
    ASSERT_TRUE(a.ok && b.ok);
    for (Eigen::Index k = 0; k < a.values.size(); ++k) {
        EXPECT_TRUE(same(a.values.data()[k], b.values.data()[k])) << k;
    }
    EXPECT_EQ(a.verdicts, b.verdicts);
}

TEST(StabilityMap, TheZeroContourMeetsEachRowAndColumnWhereItsSweepCrosses)
{
    // The paper example loses stability as either distal kappa_o grows past about 100-150 1/m:
    // the contour of lambda_min = 0 crosses the map. Along row j (y fixed) the sweep of x finds
    // its crossings by the same linear interpolation as the contour's ends on that row's edges,
    // so each is a contour end there and each contour end on the row is one of them; likewise
    // along a column.
    const Grasp g = test::paperExample();
    const MapAxis x{xPath, 0.0, 300.0, 31};
    const MapAxis y{yPath, 0.0, 300.0, 25};
    const StabilityMap map = stabilityMap(g, x, y);
    ASSERT_TRUE(map.ok) << map.error;
    const std::vector<ContourSegment> contour = zeroContour(map);
    ASSERT_FALSE(contour.empty());
    std::vector<Eigen::Vector2d> ends;
    for (const ContourSegment& s : contour) {
        ends.push_back(s.a);
        ends.push_back(s.b);
    }
    const auto endsOn = [&](int axis, double value) {
        std::vector<double> along;
        for (const Eigen::Vector2d& e : ends) {
            if (e(axis) == value) {
                along.push_back(e(1 - axis));
            }
        }
        std::sort(along.begin(), along.end());
        along.erase(std::unique(along.begin(), along.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }),
                    along.end());
        return along;
    };
    int crossingsChecked = 0;
    for (const int j : {0, 6, 12, 18, 24}) { // rows: sweep x at y = y.at(j)
        Grasp row = g;
        resolveParameter(row, yPath).ref.set(y.at(j));
        const SweepResult sweep = sweepParameter(row, xPath, x.from, x.to, x.steps);
        ASSERT_TRUE(sweep.ok);
        for (int i = 0; i < x.steps; ++i) {
            EXPECT_TRUE(same(map.values(j, i), sweep.points[static_cast<std::size_t>(i)].eigenvalues(0)));
        }
        const std::vector<double> along = endsOn(1, y.at(j));
        ASSERT_EQ(along.size(), sweep.zeroCrossings.size()) << "row " << j;
        for (std::size_t k = 0; k < along.size(); ++k) {
            EXPECT_NEAR(along[k], sweep.zeroCrossings[k].value, 1e-12 * 300.0) << "row " << j;
            ++crossingsChecked;
        }
    }
    for (const int i : {0, 10, 20, 30}) { // columns: sweep y at x = x.at(i)
        Grasp column = g;
        resolveParameter(column, xPath).ref.set(x.at(i));
        const SweepResult sweep = sweepParameter(column, yPath, y.from, y.to, y.steps);
        ASSERT_TRUE(sweep.ok);
        const std::vector<double> along = endsOn(0, x.at(i));
        ASSERT_EQ(along.size(), sweep.zeroCrossings.size()) << "column " << i;
        for (std::size_t k = 0; k < along.size(); ++k) {
            EXPECT_NEAR(along[k], sweep.zeroCrossings[k].value, 1e-12 * 300.0) << "column " << i;
            ++crossingsChecked;
        }
    }
    EXPECT_GE(crossingsChecked, 4);
}

TEST(StabilityMap, SweepAndContourAgreeNextToAZeroCrossing)
{
    // A kappa_o sweep from c (1 - 1e-6) to c (1 + 1e-4), c where lambda_1 = 0: its first point's
    // lambda_1 is zero within the verdict's tolerance (1e-9 of its own largest |lambda|), so the
    // sweep finds no crossing, while the map judged zero against 1e-9 of its largest |value| (the
    // row's lambda_1 of 1e-6 N/m at most) and drew a segment. One rule: no segment either.
    const Grasp g = test::paperExample();
    const auto lambdaAt = [&](double kappa) {
        Grasp copy = g;
        resolveParameter(copy, xPath).ref.set(kappa);
        return analyze(copy).eigenvalues(0);
    };
    double stable = 100.0; // lambda_1 > 0
    double unstable = 120.0;
    ASSERT_GT(lambdaAt(stable), 0.0);
    ASSERT_LT(lambdaAt(unstable), 0.0);
    for (int k = 0; k < 60; ++k) {
        const double middle = 0.5 * (stable + unstable);
        (lambdaAt(middle) > 0.0 ? stable : unstable) = middle;
    }
    const double c = stable;
    const MapAxis x{xPath, c * (1.0 - 1e-6), c * (1.0 + 1e-4), 11};
    Grasp probe = g;
    const double yValue = resolveParameter(probe, yPath).ref.value();
    const MapAxis y{yPath, yValue, yValue * (1.0 + 1e-12), 2};
    const StabilityMap map = stabilityMap(g, x, y);
    ASSERT_TRUE(map.ok) << map.error;
    ASSERT_EQ(map.signs.size(), 22u);
    Grasp row = g;
    resolveParameter(row, yPath).ref.set(y.at(0));
    const SweepResult sweep = sweepParameter(row, xPath, x.from, x.to, x.steps);
    ASSERT_TRUE(sweep.ok);
    // The first points are marginal and the rest unstable: no crossing in either.
    EXPECT_EQ(sweep.points.front().verdict, Verdict::Marginal);
    EXPECT_EQ(sweep.points.back().verdict, Verdict::Unstable);
    EXPECT_TRUE(sweep.zeroCrossings.empty());
    int marginal = 0;
    for (int i = 0; i < x.steps; ++i) {
        const SweepPoint& p = sweep.points[static_cast<std::size_t>(i)];
        EXPECT_EQ(map.signs[static_cast<std::size_t>(i)], eigenvalueSign(p.eigenvalues, 0, 1e-9)) << i;
        EXPECT_EQ(map.signs[static_cast<std::size_t>(i)] == 0, p.verdict == Verdict::Marginal) << i;
        marginal += p.verdict == Verdict::Marginal ? 1 : 0;
    }
    EXPECT_GE(marginal, 1);
    EXPECT_LT(marginal, x.steps);
    EXPECT_TRUE(zeroContour(map).empty());
}

TEST(StabilityMap, ASaddleCellIsSplitByItsCentre)
{
    // Four corners of alternating sign: two segments, each cutting off the corners whose sign
    // the centre's mean does not share.
    StabilityMap map;
    map.ok = true;
    map.x = {"x", 0.0, 1.0, 2};
    map.y = {"y", 0.0, 1.0, 2};
    map.values.resize(2, 2);
    map.values << 1.0, -1.0, //  (0,0) (1,0)
        -1.0, 3.0;           //  (0,1) (1,1): mean 0.5 > 0, like corners (0,0) and (1,1)
    const std::vector<ContourSegment> c = zeroContour(map);
    ASSERT_EQ(c.size(), 2u);
    // Corner (1, 0) cut off by the crossings on its two edges: (0.5, 0) and (1, 0.25).
    const auto has = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
        for (const ContourSegment& s : c) {
            if (((s.a - a).norm() < 1e-15 && (s.b - b).norm() < 1e-15) ||
                ((s.a - b).norm() < 1e-15 && (s.b - a).norm() < 1e-15)) {
                return true;
            }
        }
        return false;
    };
    EXPECT_TRUE(has({0.5, 0.0}, {1.0, 0.25}));
    EXPECT_TRUE(has({0.25, 1.0}, {0.0, 0.5})); // and corner (0, 1)
}

TEST(StabilityMap, BadAxesAreNamedAndCancelStops)
{
    const Grasp g = test::paperExample();
    const auto error = [&](const MapAxis& x, const MapAxis& y, const MapOptions& o = {}) {
        const StabilityMap m = stabilityMap(g, x, y, o);
        EXPECT_FALSE(m.ok);
        return m.error;
    };
    EXPECT_EQ(error({"fingers[7].base.x", 0, 1, 3}, {yPath, 0, 1, 3}).rfind("x: fingers[7]", 0), 0u);
    EXPECT_EQ(error({xPath, 0, 1, 3}, {yPath, 0, 1, 1}).rfind("y: expected 2 to 1000 steps, got 1", 0), 0u);
    EXPECT_EQ(error({xPath, 0, 1, 3}, {xPath, 0, 1, 3}).rfind("y: the same parameter as x", 0), 0u);
    EXPECT_EQ(error({xPath, 0, INFINITY, 3}, {yPath, 0, 1, 3}).rfind("x: expected a finite range", 0), 0u);
    EXPECT_EQ(error({xPath, 0, 1, 3}, {yPath, 2, 2, 3}), "y: expected two different ends of the range, got 2 twice");
    Grasp noOutline = g;
    noOutline.objectShape.kind = OutlineKind::None;
    MapOptions reclose;
    reclose.reclose = true;
    EXPECT_FALSE(stabilityMap(noOutline, {xPath, 0, 1, 3}, {yPath, 0, 1, 3}, reclose).ok);

    const std::atomic<bool> cancel{true};
    MapOptions cancelled;
    cancelled.cancel = &cancel;
    const StabilityMap m = stabilityMap(g, {xPath, 0, 300, 10}, {yPath, 0, 300, 10}, cancelled);
    EXPECT_TRUE(m.ok);
    EXPECT_TRUE(m.cancelled);
    EXPECT_TRUE(std::isnan(m.values(9, 9)));
}

TEST(StabilityMap, RebalancingAtEveryPointKeepsEquilibrium)
{
    // Moving a contact along its link unbalances the forces; re-balanced at every point the grasp
    // is in equilibrium everywhere, so no point is "not in equilibrium".
    const Grasp g = test::paperExample();
    const MapAxis x{"fingers[0].joints[1].contacts[0].position", 0.012, 0.018, 4};
    const MapAxis y{"fingers[1].joints[1].contacts[0].position", 0.012, 0.018, 4};
    const StabilityMap plain = stabilityMap(g, x, y);
    MapOptions options;
    options.rebalance = true;
    const StabilityMap balanced = stabilityMap(g, x, y, options);
    ASSERT_TRUE(plain.ok && balanced.ok) << plain.error << balanced.error;
    int unbalanced = 0;
    for (std::size_t k = 0; k < plain.verdicts.size(); ++k) {
        unbalanced += plain.verdicts[k] == Verdict::NotInEquilibrium ? 1 : 0;
        EXPECT_NE(balanced.verdicts[k], Verdict::NotInEquilibrium) << k;
    }
    EXPECT_GT(unbalanced, 0);
}

TEST(StabilityMap, CancelStopsWithinAPointAndEveryPointIsCounted)
{
    // One worker over a row of 1000 points (the layout checked at each): a cancel raised once the
    // first point is done stops the map before its row ends, so a map of slow points stops
    // within a point's time, not a row's. The points done are counted one by one.
    const Grasp g = test::paperExample();
    const MapAxis x{xPath, 50, 150, 1000};
    const MapAxis y{yPath, 100, 200, 2};
    std::atomic<bool> cancel{false};
    std::atomic<long> pointsDone{0};
    MapOptions options;
    options.quantity = MapQuantity::Valid;
    options.threads = 1;
    options.cancel = &cancel;
    options.pointsDone = &pointsDone;
    std::thread watcher([&] {
        while (pointsDone.load() < 1) {
            std::this_thread::yield();
        }
        cancel.store(true);
    });
    const StabilityMap m = stabilityMap(g, x, y, options);
    watcher.join();
    ASSERT_TRUE(m.ok) << m.error;
    EXPECT_TRUE(m.cancelled);
    const long done = pointsDone.load();
    EXPECT_GE(done, 1);
    EXPECT_LT(done, 1000);
    EXPECT_EQ(m.values(0, 0), 1.0);
    EXPECT_TRUE(std::isnan(m.values(0, 999)));
    EXPECT_EQ(m.failures[0], MapPointFailure::None);
    EXPECT_EQ(m.failures[999], MapPointFailure::NotComputed);

    // Uncancelled, every point is counted once.
    pointsDone = 0;
    MapOptions all;
    all.pointsDone = &pointsDone;
    const StabilityMap full = stabilityMap(g, {xPath, 50, 150, 7}, {yPath, 100, 200, 5}, all);
    EXPECT_EQ(pointsDone.load(), 35);
    EXPECT_EQ(std::count(full.failures.begin(), full.failures.end(), MapPointFailure::None), 35);
}

TEST(StabilityMap, APointWhoseReBalanceFailsSaysWhich)
{
    // Distal normals tilted far apart: at (-1.5, 1.5) no normal forces balance. That point has no
    // value and its failure is the re-balance; (0.5, 0) balances and is analysed.
    const Grasp g = test::paperExample();
    const MapAxis x{"fingers[0].joints[1].contacts[0].normal_tilt", -1.5, 1.5, 4};
    const MapAxis y{"fingers[1].joints[1].contacts[0].normal_tilt", -1.5, 1.5, 3};
    MapOptions options;
    options.rebalance = true;
    const StabilityMap m = stabilityMap(g, x, y, options);
    ASSERT_TRUE(m.ok) << m.error;
    EXPECT_EQ(m.failures[2 * 4 + 0], MapPointFailure::RebalanceFailed);
    EXPECT_TRUE(std::isnan(m.values(2, 0)));
    EXPECT_EQ(m.failures[1 * 4 + 2], MapPointFailure::None);
    EXPECT_EQ(m.verdicts[1 * 4 + 2], Verdict::Stable);
    EXPECT_STREQ(mapPointFailureName(MapPointFailure::RebalanceFailed), "re-balance failed");
}
