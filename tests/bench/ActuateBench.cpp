// Actuate (collision/Actuate.h) on the two-finger tendon gripper: from its open form (the rest
// posture, no finger contacts) to the closed grasp with its contacts made, the layout checked and
// the forces computed. Target: at most 1 ms (issue 34).
#include "collision/Actuate.h"
#include "io/ProjectFile.h"

#include <benchmark/benchmark.h>
#include <stdexcept>
#include <string>

namespace {

prehensile::Grasp openGripper()
{
    const prehensile::LoadResult r = prehensile::loadProjectFile(std::string(PREHENSILE_SOURCE_DIR) +
                                                                 "/tests/data/actuate/tendon-gripper.open.grasp.json");
    if (!r.ok()) {
        throw std::runtime_error(r.error.message);
    }
    return *r.grasp;
}

void BM_ActuateTwoFingerTendonGripper(benchmark::State& s)
{
    const prehensile::Grasp g = openGripper();
    for (auto _ : s) {
        prehensile::ActuateResult r = prehensile::actuate(g);
        if (!r.ok()) {
            s.SkipWithError("the gripper does not close");
            break;
        }
        benchmark::DoNotOptimize(r);
    }
}

} // namespace

BENCHMARK(BM_ActuateTwoFingerTendonGripper)->Unit(benchmark::kMicrosecond);
