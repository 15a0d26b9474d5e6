// The grasp planner (issue 32): a 1,000-candidate plan of the paper's hand round its stadium in at
// most 2 s on the 2-core build machine; and one candidate (close, balance, analyse, check the
// layout), the unit the plan and the brute-force grid (tests/tools/PlannerGrid.cpp) are made of.

#include "design/GraspPlanner.h"
#include "io/ProjectFile.h"

#include <benchmark/benchmark.h>
#include <numbers>

namespace {

using namespace prehensile;

Grasp paperExampleFile()
{
    return *loadProjectFile(std::string(PREHENSILE_SOURCE_DIR) + "/projects/paper-example.grasp.json").grasp;
}

void BM_Plan1000CandidatesPaperExample(benchmark::State& state)
{
    const Grasp g = paperExampleFile();
    PlanOptions o;
    o.candidates = 1000;
    o.threads = static_cast<int>(state.range(0));
    o.lowerOffset = {-0.005, -0.005, -0.5 * std::numbers::pi};
    o.upperOffset = {0.005, 0.005, 0.5 * std::numbers::pi};
    for (auto _ : state) {
        const PlanResult r = planGrasp(g, o);
        benchmark::DoNotOptimize(r.candidates.data());
        state.counters["candidates"] = static_cast<double>(r.candidates.size());
    }
}
BENCHMARK(BM_Plan1000CandidatesPaperExample)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_PlanCandidatePaperExample(benchmark::State& state)
{
    const Grasp g = paperExampleFile();
    const double rho = planCharacteristicLength(g, {});
    Pose2 pose = g.objectPose;
    pose.y -= 0.0001;
    for (auto _ : state) {
        const PlanCandidate c = evaluatePlanCandidate(g, pose, 8.0, DesignObjective::LambdaMin, rho);
        benchmark::DoNotOptimize(c.lambdaMin);
    }
}
BENCHMARK(BM_PlanCandidatePaperExample)->Unit(benchmark::kMicrosecond);

} // namespace
