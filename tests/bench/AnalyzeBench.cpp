// analyze() on the paper example, a 5-finger 4-joint hand and a 10 x 10 hand, with and without
// sensitivities, and the finite-difference energy oracle beside it.

#include "EnergyOracle.h"
#include "RandomGrasps.h"
#include "TestGrasps.h"
#include "io/ProjectFile.h"
#include "mechanics/Analysis.h"

#include <benchmark/benchmark.h>
#include <cmath>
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

/// Ten fingers of ten revolute joints around a circle, one contact on every link: the largest
/// chain the file format allows.
Grasp tenByTen()
{
    Grasp g;
    g.name = "ten by ten";
    for (int i = 0; i < 10; ++i) {
        Finger f;
        const double angle = 2.0 * 3.141592653589793 * i / 10.0;
        f.base = {0.09 * std::cos(angle), 0.09 * std::sin(angle), angle + 1.7};
        for (int j = 0; j < 10; ++j) {
            Joint joint;
            joint.initialValue = j == 0 ? 0.0 : 0.12;
            joint.stiffness = 2.0;
            joint.link.length = 0.008;
            joint.link.thickness = 0.004;
            Contact c;
            c.position = 0.004;
            c.side = Side::Left;
            c.surfaceOffset = 0.002;
            c.kappaObject = 20.0;
            c.kappaFinger = 100.0;
            c.surfaceStiffness = Eigen::Vector3d(800.0, 800.0, 5.0).asDiagonal();
            c.normalForce = 1.0;
            joint.link.contacts.push_back(c);
            f.joints.push_back(joint);
        }
        g.fingers.push_back(f);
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

void BM_AnalyzePaperExample(benchmark::State& s)
{
    run(s, test::paperExample(), false);
}
/// analyzeInto() on one Analysis, as batch evaluation and map workers run design after design:
/// no allocation once the first design has sized its storage.
void BM_AnalyzeIntoPaperExample(benchmark::State& state)
{
    const Grasp g = test::paperExample();
    AnalysisOptions o;
    o.sensitivities = false;
    Analysis a;
    analyzeInto(g, o, a);
    if (!a.valid()) {
        state.SkipWithError("the benchmark grasp does not analyse");
        return;
    }
    for (auto _ : state) {
        analyzeInto(g, o, a);
        benchmark::DoNotOptimize(a.stiffness.data());
    }
}
void BM_AnalyzePaperExampleWithSensitivities(benchmark::State& s)
{
    run(s, test::paperExample(), true);
}
void BM_AnalyzeFiveFingerHand(benchmark::State& s)
{
    run(s, fiveFingerHand(), false);
}
void BM_AnalyzeFiveFingerHandWithSensitivities(benchmark::State& s)
{
    run(s, fiveFingerHand(), true);
}
void BM_AnalyzeTenByTen(benchmark::State& s)
{
    run(s, tenByTen(), false);
}
void BM_AnalyzeTenByTenWithSensitivities(benchmark::State& s)
{
    run(s, tenByTen(), true);
}

/// The paper example with every contact rolling or sticking (the free-coordinate basis T), and
/// with pads of 1e12 N/m (the compliance form decides): the contact-model variants of issue 13.
Grasp paperExampleWith(ContactModel model)
{
    Grasp g = test::paperExample();
    for (Finger& f : g.fingers) {
        for (Joint& j : f.joints) {
            for (Contact& c : j.link.contacts) {
                c.model = model;
                c.friction = 0.5;
            }
        }
    }
    return g;
}

Grasp stiffPaperExample()
{
    Grasp g = test::paperExample();
    for (Finger& f : g.fingers) {
        for (Joint& j : f.joints) {
            for (Contact& c : j.link.contacts) {
                c.surfaceStiffness = Eigen::Vector3d(1e12, 1e12, 1e8).asDiagonal();
            }
        }
    }
    return g;
}

/// The paper example with every pad rigid along its normal (the classic rigid contact across
/// finite shear and turn springs), or along all three axes with sticking (the object immobilised
/// at first order: the rank decisions and the reduced system).
Grasp rigidPaperExample(bool everyAxis)
{
    Grasp g = everyAxis ? paperExampleWith(ContactModel::Sticking) : test::paperExample();
    for (Finger& f : g.fingers) {
        for (Joint& j : f.joints) {
            for (Contact& c : j.link.contacts) {
                for (int a = 0; a < (everyAxis ? 3 : 1); ++a) {
                    c.rigid[static_cast<std::size_t>(a)] = true;
                    c.surfaceStiffness.row(a).setZero();
                    c.surfaceStiffness.col(a).setZero();
                }
            }
        }
    }
    return g;
}

/// The paper example with a tendon of 2e4 N/m over both joints of each finger (version 8): the
/// coupling fills the betas' block of the condensed solve.
void BM_AnalyzePaperExampleWithTendons(benchmark::State& s)
{
    Grasp g = test::paperExample();
    for (Finger& f : g.fingers) {
        f.tendons.push_back({{0.01, 0.008}, 2e4, 5.0});
    }
    run(s, g, false);
}

/// The paper example with a coupled joint_stiffness on each finger.
void BM_AnalyzePaperExampleWithJointCoupling(benchmark::State& s)
{
    Grasp g = test::paperExample();
    for (Finger& f : g.fingers) {
        f.jointStiffness = {{2.0, -1.0}, {-1.0, 2.0}};
    }
    run(s, g, false);
}

void BM_AnalyzePaperExampleRigidNormals(benchmark::State& s)
{
    run(s, rigidPaperExample(false), false);
}
void BM_AnalyzePaperExampleRigidSticking(benchmark::State& s)
{
    run(s, rigidPaperExample(true), false);
}
void BM_AnalyzePaperExampleRolling(benchmark::State& s)
{
    run(s, paperExampleWith(ContactModel::Rolling), false);
}
void BM_AnalyzePaperExampleSticking(benchmark::State& s)
{
    run(s, paperExampleWith(ContactModel::Sticking), false);
}
void BM_AnalyzePaperExampleStiffPads(benchmark::State& s)
{
    run(s, stiffPaperExample(), false);
}
void BM_AnalyzePaperExampleComplianceForm(benchmark::State& s)
{
    AnalysisOptions o;
    o.sensitivities = false;
    o.form = SolveForm::Compliance;
    const Grasp g = test::paperExample();
    for (auto _ : s) {
        Analysis a = analyze(g, o);
        benchmark::DoNotOptimize(a.stiffness.data());
    }
}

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
BENCHMARK(BM_AnalyzeIntoPaperExample)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AnalyzePaperExampleWithSensitivities)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AnalyzePaperExampleWithTendons)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AnalyzePaperExampleWithJointCoupling)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AnalyzePaperExampleRolling)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AnalyzePaperExampleSticking)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AnalyzePaperExampleStiffPads)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AnalyzePaperExampleComplianceForm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AnalyzePaperExampleRigidNormals)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AnalyzePaperExampleRigidSticking)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AnalyzeFiveFingerHand)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AnalyzeFiveFingerHandWithSensitivities)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AnalyzeTenByTen)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AnalyzeTenByTenWithSensitivities)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OraclePaperExample)->Unit(benchmark::kMicrosecond);
