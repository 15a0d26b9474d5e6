// The path outline kind (issue 35): closest point on a 200-segment path (target <= 2 us) and
// the layout checks of the 5 x 4 hand round a 200-segment outline (target <= 1 ms); the path
// validation with its sweep-line crossing check.
#include "LayoutTestGrasps.h"
#include "collision/LayoutFinding.h"
#include "geometry/ObjectOutline.h"
#include "model/PathCurve.h"

#include <benchmark/benchmark.h>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

using namespace prehensile;

namespace {

/// A smooth closed path of n Beziers (Catmull-Rom tangents) through the points of
/// r(theta) = 30 mm + 0.3 mm sin(7 theta): the shape of a traced, slightly wavy disc.
ObjectShape wavyDisc(int n)
{
    std::vector<Eigen::Vector2d> p;
    for (int k = 0; k < n; ++k) {
        const double a = 2.0 * std::numbers::pi * k / n;
        const double r = 0.030 + 0.0003 * std::sin(7.0 * a);
        p.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    const auto at = [&](int k) { return p[static_cast<std::size_t>((k % n + n) % n)]; };
    ObjectShape s;
    s.kind = OutlineKind::Path;
    for (int k = 0; k < n; ++k) {
        PathSegment b;
        b.kind = PathSegmentKind::Bezier;
        b.from = at(k);
        b.to = at(k + 1);
        b.control1 = at(k) + (at(k + 1) - at(k - 1)) / 6.0;
        b.control2 = at(k + 1) - (at(k + 2) - at(k)) / 6.0;
        s.path.push_back(b);
    }
    return s;
}

void BM_PathClosestPoint_200Segments(benchmark::State& state)
{
    const ObjectOutline outline(wavyDisc(200), Pose2{0.001, 0.002, 0.3});
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(-0.045, 0.045);
    std::vector<Eigen::Vector2d> queries;
    for (int k = 0; k < 1024; ++k) {
        queries.emplace_back(unit(rng), unit(rng));
    }
    std::size_t k = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(outline.closestPoint(queries[k++ % queries.size()]));
    }
}
BENCHMARK(BM_PathClosestPoint_200Segments)->Unit(benchmark::kMicrosecond);

void BM_CheckLayout_Hand5x4_Path200(benchmark::State& state)
{
    Grasp g = test::envelopingHand(5, 4);
    g.objectShape = wavyDisc(200);
    for (auto _ : state) {
        benchmark::DoNotOptimize(checkLayout(g));
    }
}
BENCHMARK(BM_CheckLayout_Hand5x4_Path200)->Unit(benchmark::kMicrosecond);

/// The whole validation of a path (closed, no cusp, no crossing by the sweep over chord boxes) on
/// a wavy disc of n Beziers: 200 is an imported outline, 4,000 near the most a path may have.
void BM_PathFault_WavyDisc(benchmark::State& state)
{
    const ObjectShape s = wavyDisc(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        benchmark::DoNotOptimize(pathFault(s.path));
    }
}
BENCHMARK(BM_PathFault_WavyDisc)->Arg(200)->Arg(4000)->Unit(benchmark::kMicrosecond);

} // namespace
