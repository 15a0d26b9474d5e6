// Force closure and epsilon (L1 by Qhull, L-infinity by candidate facet normals) on the
// five-finger hand with friction 0.5 at every contact, and without friction; its load margin over
// 360 directions, from an analysis (the margin alone) and from the grasp (analysis included).

#include "io/ProjectFile.h"
#include "quality/GraspQuality.h"
#include "quality/LoadMargin.h"

#include <benchmark/benchmark.h>
#include <stdexcept>

using namespace prehensile;

namespace {

Grasp fiveFingerHand(double friction)
{
    LoadResult r = loadProjectFile(std::string(PREHENSILE_SOURCE_DIR) + "/projects/five-finger-hand.grasp.json");
    if (!r.ok()) {
        throw std::runtime_error(r.error.message);
    }
    for (Finger& f : r.grasp->fingers) {
        for (Joint& j : f.joints) {
            for (Contact& c : j.link.contacts) {
                c.friction = friction;
            }
        }
    }
    return *r.grasp;
}

void BM_QualityFiveFingerHandFriction(benchmark::State& state)
{
    const Grasp g = fiveFingerHand(0.5);
    for (auto _ : state) {
        benchmark::DoNotOptimize(graspQuality(g));
    }
    const GraspQuality q = graspQuality(g);
    state.counters["force_closure"] = q.forceClosure ? 1 : 0;
    state.counters["epsilon_l1"] = q.epsilonL1;
    state.counters["epsilon_inf"] = q.epsilonLInfinity.value_or(-1.0);
}

void BM_QualityFiveFingerHandFrictionless(benchmark::State& state)
{
    const Grasp g = fiveFingerHand(0.0);
    for (auto _ : state) {
        benchmark::DoNotOptimize(graspQuality(g));
    }
    state.counters["force_closure"] = graspQuality(g).forceClosure ? 1 : 0;
}

void BM_LoadMarginFiveFingerHand360(benchmark::State& state)
{
    const Grasp g = fiveFingerHand(0.0);
    const Analysis a = analyze(g, AnalysisOptions{.sensitivities = false, .tolerances = {}});
    for (auto _ : state) {
        benchmark::DoNotOptimize(loadMargin(g, a, 360));
    }
    const LoadMargin m = loadMargin(g, a, 360);
    state.counters["ok"] = m.ok ? 1 : 0;
    state.counters["weakest_N"] = m.weakest.margin;
}

void BM_LoadMarginWithAnalysisFiveFingerHand360(benchmark::State& state)
{
    const Grasp g = fiveFingerHand(0.0);
    for (auto _ : state) {
        const Analysis a = analyze(g, AnalysisOptions{.sensitivities = false, .tolerances = {}});
        benchmark::DoNotOptimize(loadMargin(g, a, 360));
    }
}

} // namespace

BENCHMARK(BM_LoadMarginFiveFingerHand360)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LoadMarginWithAnalysisFiveFingerHand360)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QualityFiveFingerHandFriction)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QualityFiveFingerHandFrictionless)->Unit(benchmark::kMicrosecond);
