// Batch evaluation (design/Evaluate.h): designs per second of the paper example, on 1 and 2
// threads, as a study's chunk runs them. Wall time: the work is on worker threads.
#include "design/Evaluate.h"
#include "model/PaperExample.h"

#include <benchmark/benchmark.h>
#include <random>

using namespace prehensile;

namespace {

void BM_EvaluatePaperExample(benchmark::State& state)
{
    const Grasp g = paperExample();
    const std::vector<std::string> paths{"fingers[0].joints[1].contacts[0].kappa_f", "fingers[1].joints[0].stiffness"};
    const std::size_t rows = 100000;
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> kappa(40.0, 400.0);
    std::uniform_real_distribution<double> stiffness(0.05, 1.0);
    std::vector<double> values;
    values.reserve(2 * rows);
    for (std::size_t r = 0; r < rows; ++r) {
        values.push_back(kappa(rng));
        values.push_back(stiffness(rng));
    }
    EvaluateOptions options;
    options.threads = static_cast<int>(state.range(0));
    for (auto _ : state) {
        const EvaluateResult result = evaluateDesigns(g, paths, values, options);
        benchmark::DoNotOptimize(result.verdicts.data());
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(rows));
    state.counters["threads"] = static_cast<double>(state.range(0));
}

} // namespace

BENCHMARK(BM_EvaluatePaperExample)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
