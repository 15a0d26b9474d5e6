// analyze() on the paper example, a 5-finger 4-joint hand and a 10 x 10 hand, with and without
// sensitivities, and the finite-difference energy oracle beside it.

#include "EnergyOracle.h"
#include "RandomGrasps.h"
#include "TestGrasps.h"
#include "io/ProjectFile.h"
#include "mechanics/Analysis.h"

#include <benchmark/benchmark.h>
#include <stdexcept>

using namespace prehensile;

namespace {

Grasp fiveFingerHand()
{
    LoadResult r = loadProjectFile(std::string(PREHENSILE_SOURCE_DIR) + "/projects/five-finger-hand.grasp.json");
    if (!r.ok()) {
        throw std::runtime_error(r.error.message);
    }
    return *r.grasp;
}

/// Ten fingers of ten joints, one contact per link: the largest model the file format allows
/// in joints per finger.
Grasp tenByTen()
{
    test::RandomGraspSpec spec;
    spec.minFingers = 10;
    spec.maxFingers = 10;
    spec.maxJoints = 10;
    Grasp g = test::randomGrasp(7, spec);
    for (Finger& f : g.fingers) {
        f.baseContacts.clear();
        while (f.joints.size() < 10) {
            f.joints.push_back(f.joints.empty() ? Joint{} : f.joints.back());
        }
        for (Joint& j : f.joints) {
            if (j.link.length == 0.0) {
                j.link.length = 0.02;
                j.stiffness = 5.0;
            }
            j.link.contacts.resize(1, j.link.contacts.empty() ? test::randomGrasp(3).fingers[0].joints[0].link.contacts.at(0)
                                                              : j.link.contacts[0]);
        }
    }
    return g;
}

void run(benchmark::State& state, const Grasp& g, bool sensitivities)
{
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

void BM_AnalyzePaperExample(benchmark::State& s) { run(s, test::paperExample(), false); }
void BM_AnalyzePaperExampleWithSensitivities(benchmark::State& s) { run(s, test::paperExample(), true); }
void BM_AnalyzeFiveByFour(benchmark::State& s) { run(s, fiveFingerHand(), false); }
void BM_AnalyzeFiveByFourWithSensitivities(benchmark::State& s) { run(s, fiveFingerHand(), true); }
void BM_AnalyzeTenByTen(benchmark::State& s) { run(s, tenByTen(), false); }
void BM_AnalyzeTenByTenWithSensitivities(benchmark::State& s) { run(s, tenByTen(), true); }

void BM_OraclePaperExample(benchmark::State& state)
{
    const Grasp g = test::paperExample();
    for (auto _ : state) {
        Eigen::Matrix3d h = test::oracleStiffness(g);
        benchmark::DoNotOptimize(h.data());
    }
}

} // namespace

BENCHMARK(BM_AnalyzePaperExample)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AnalyzePaperExampleWithSensitivities)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AnalyzeFiveByFour)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AnalyzeFiveByFourWithSensitivities)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AnalyzeTenByTen)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AnalyzeTenByTenWithSensitivities)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OraclePaperExample)->Unit(benchmark::kMicrosecond);
