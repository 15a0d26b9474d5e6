// Issue 4 targets: a 1000-point parameter sweep <= 20 ms; a 101-point mode energy curve
// (minimised over (alpha, beta)) on the paper example <= 50 ms.

#include "TestGrasps.h"
#include "design/ParameterSweep.h"
#include "mechanics/Analysis.h"
#include "mechanics/FirstOrderMotion.h"
#include "mechanics/LargeMotionSolver.h"
#include "mechanics/ModeEnergyCurve.h"

#include <benchmark/benchmark.h>
#include <cmath>
#include <stdexcept>

using namespace prehensile;

namespace {

void BM_SweepKappaO1000(benchmark::State& state)
{
    const Grasp g = test::paperExample();
    for (auto _ : state) {
        const SweepResult r = sweepParameter(g, "fingers[0].joints[1].contacts[0].kappa_o", 0.0, 300.0, 1000);
        if (!r.ok) {
            throw std::runtime_error(r.error);
        }
        benchmark::DoNotOptimize(r.points.back().eigenvalues);
    }
}
BENCHMARK(BM_SweepKappaO1000)->Unit(benchmark::kMillisecond);

void BM_ModeEnergyCurve101(benchmark::State& state)
{
    const Grasp g = test::paperExample();
    const Analysis a = analyze(g);
    const int mode = static_cast<int>(state.range(0));
    for (auto _ : state) {
        const ModeEnergyCurve c = modeEnergyCurve(g, a, mode, mode == 0 ? 0.2 : 0.003, 101);
        if (!c.ok) {
            throw std::runtime_error(c.message);
        }
        benchmark::DoNotOptimize(c.points.back().energy);
    }
}
BENCHMARK(BM_ModeEnergyCurve101)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

/// One animation frame at first order: Q_i^T eps and the placed frames.
void BM_FirstOrderFrame(benchmark::State& state)
{
    const Grasp g = test::paperExample();
    const Analysis a = analyze(g);
    double t = 0.0;
    for (auto _ : state) {
        t += 0.01;
        const GraspPlacement p = firstOrderPlacement(g, a, modeDisplacement(a, 0, 0.1 * std::sin(t)));
        benchmark::DoNotOptimize(p.fingers.back().contacts.back().fingerFrame);
    }
}
BENCHMARK(BM_FirstOrderFrame)->Unit(benchmark::kMicrosecond);

/// One animation frame of the large motion, warm-started from the previous frame.
void BM_LargeMotionFrame(benchmark::State& state)
{
    const Grasp g = test::paperExample();
    const Analysis a = analyze(g);
    const LargeMotionSolver solver(g);
    std::vector<FingerDisplacement> previous = zeroDisplacement(g);
    double t = 0.0;
    for (auto _ : state) {
        t += 0.05;
        const LargeMotionResult r = solver.solve(modeDisplacement(a, 0, 0.1 * std::sin(t)), &previous);
        if (!r.ok) {
            throw std::runtime_error(r.message);
        }
        previous = r.displacement;
        benchmark::DoNotOptimize(r.energy);
    }
}
BENCHMARK(BM_LargeMotionFrame)->Unit(benchmark::kMicrosecond);

} // namespace
