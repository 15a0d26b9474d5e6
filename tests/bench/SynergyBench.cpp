// analyze() on the paper example with two synergies (version 9): the coupled solve beside the
// per-finger one (target: at most 4 us).

#include "TestGrasps.h"
#include "mechanics/Analysis.h"

#include <benchmark/benchmark.h>

using namespace prehensile;

namespace {

/// The paper example with two flexible synergies: the fingers closing together, and the distal
/// joints against the proximal ones.
Grasp paperExampleWithSynergies()
{
    Grasp g = test::paperExample();
    g.synergies.matrix = {{1.0, 0.5}, {0.8, -1.0}, {1.0, 0.5}, {0.8, -1.0}};
    g.synergies.stiffness = {0.4, 2.0};
    return g;
}

void runSynergies(benchmark::State& state, bool sensitivities)
{
    const Grasp g = paperExampleWithSynergies();
    AnalysisOptions o;
    o.sensitivities = sensitivities;
    if (!analyze(g, o).valid()) {
        state.SkipWithError("the benchmark grasp does not analyse");
        return;
    }
    for (auto _ : state) {
        Analysis a = analyze(g, o);
        benchmark::DoNotOptimize(a.stiffness.data());
    }
}

void BM_AnalyzePaperExampleWithTwoSynergies(benchmark::State& s)
{
    runSynergies(s, false);
}

void BM_AnalyzePaperExampleWithTwoSynergiesAndSensitivities(benchmark::State& s)
{
    runSynergies(s, true);
}

} // namespace

BENCHMARK(BM_AnalyzePaperExampleWithTwoSynergies)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AnalyzePaperExampleWithTwoSynergiesAndSensitivities)->Unit(benchmark::kMicrosecond);
