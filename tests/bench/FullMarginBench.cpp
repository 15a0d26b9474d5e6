// The full model's load margin (fullLoadMargin) on the paper example: 36 force directions (with the
// linear weakest and two beside the ring's weakest, 39 in all) and both moments, each found by
// continuation in the load to 1e-3 relative; the editor runs it on a worker thread after an edit.
// Budget: 50 ms (docs/analysis.md, Load margin).

#include "TestGrasps.h"
#include "quality/FullLoadMargin.h"

#include <benchmark/benchmark.h>

using namespace prehensile;

namespace {

void BM_FullLoadMarginPaperExample36(benchmark::State& state)
{
    const Grasp g = test::paperExample();
    const Analysis a = analyze(g, AnalysisOptions{.sensitivities = false, .tolerances = {}});
    const LoadMargin linear = loadMargin(g, a, 360);
    FullMarginOptions options;
    options.directions = 36;
    for (auto _ : state) {
        benchmark::DoNotOptimize(fullLoadMargin(g, a, linear, options));
    }
    const FullLoadMargin m = fullLoadMargin(g, a, linear, options);
    int solves = m.counterClockwise.solves + m.clockwise.solves;
    for (const FullMarginDirection& d : m.forces) {
        solves += d.solves;
    }
    state.counters["weakest_N"] = m.weakest.margin;
    state.counters["directions"] = static_cast<double>(m.forces.size());
    state.counters["solves"] = solves;
}

} // namespace

BENCHMARK(BM_FullLoadMarginPaperExample36)->Unit(benchmark::kMillisecond);
