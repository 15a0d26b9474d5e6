// Layout checks, force balancing and snapping; target: all checks for a 5-finger 4-joint hand
// <= 1 ms (issue 5), so they can run on every drag event.
#include "LayoutTestGrasps.h"
#include "collision/CloseHand.h"
#include "collision/LayoutFinding.h"
#include "equilibrium/ForceBalance.h"
#include "geometry/OutlineContacts.h"
#include "geometry/PlaceContact.h"
#include "io/ProjectFile.h"

#include <benchmark/benchmark.h>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

using namespace prehensile;

namespace {

/// The 5 x 4 hand round a 30 mm disc, with the disc's outline replaced by a similar curved one
/// that must be tessellated (20 contacts, 20 links, 5 palm discs).
Grasp handWithOutline(OutlineKind kind)
{
    Grasp g = test::envelopingHand(5, 4);
    ObjectShape& s = g.objectShape;
    s.kind = kind;
    if (kind == OutlineKind::Ellipse) {
        s.semiAxisX = 0.030;
        s.semiAxisY = 0.028;
    } else if (kind == OutlineKind::Stadium) {
        s.radius = 0.028;
        s.length = 0.004;
    } else if (kind == OutlineKind::RoundedPolygon) {
        s.radius = 0.008;
        s.vertices.clear();
        for (int k = 0; k < 8; ++k) {
            const double a = 2.0 * std::numbers::pi * k / 8.0;
            s.vertices.emplace_back(0.031 * std::cos(a), 0.031 * std::sin(a));
        }
    }
    return g;
}

void BM_CheckLayout_Hand5x4_Circle(benchmark::State& state)
{
    const Grasp g = test::envelopingHand(5, 4);
    for (auto _ : state) {
        benchmark::DoNotOptimize(checkLayout(g));
    }
}
BENCHMARK(BM_CheckLayout_Hand5x4_Circle)->Unit(benchmark::kMicrosecond);

void BM_CheckLayout_Hand5x4_Outline(benchmark::State& state)
{
    const Grasp g = handWithOutline(static_cast<OutlineKind>(state.range(0)));
    for (auto _ : state) {
        benchmark::DoNotOptimize(checkLayout(g));
    }
}
BENCHMARK(BM_CheckLayout_Hand5x4_Outline)
    ->Arg(static_cast<int>(OutlineKind::Ellipse))
    ->Arg(static_cast<int>(OutlineKind::Stadium))
    ->Arg(static_cast<int>(OutlineKind::RoundedPolygon))
    ->ArgName("kind")
    ->Unit(benchmark::kMicrosecond);

void BM_CheckLayout_PaperExample(benchmark::State& state)
{
    const Grasp g = test::paperExampleWithOutline();
    for (auto _ : state) {
        benchmark::DoNotOptimize(checkLayout(g));
    }
}
BENCHMARK(BM_CheckLayout_PaperExample)->Unit(benchmark::kMicrosecond);

void BM_BalanceForces_Hand5x4(benchmark::State& state)
{
    Grasp g = test::envelopingHand(5, 4);
    int k = 0;
    for (Finger& f : g.fingers) {
        for (Joint& j : f.joints) {
            j.link.contacts[0].normalForce = 0.5 + 0.37 * (k++ % 5);
        }
    }
    for (auto _ : state) {
        benchmark::DoNotOptimize(balanceForces(g));
    }
}
BENCHMARK(BM_BalanceForces_Hand5x4)->Unit(benchmark::kMicrosecond);

void BM_SnapContact_PaperExample(benchmark::State& state)
{
    Grasp g = test::paperExampleWithOutline();
    g.fingers[0].joints[1].link.contacts[0].position = 0.012;
    for (auto _ : state) {
        benchmark::DoNotOptimize(snapContactToOutline(g, {0, 1, 0}));
    }
}
BENCHMARK(BM_SnapContact_PaperExample)->Unit(benchmark::kMicrosecond);

// Issue 11 targets: placeContactOnOutline <= 5 us, closeHand on the five-finger hand <= 1 ms.
void BM_PlaceContactOnOutline_PaperExample(benchmark::State& state)
{
    const Grasp g = test::paperExampleWithOutline();
    for (auto _ : state) {
        benchmark::DoNotOptimize(placeContactOnOutline(g, {0, 1, 0}));
    }
}
BENCHMARK(BM_PlaceContactOnOutline_PaperExample)->Unit(benchmark::kMicrosecond);

/// A grasp with every joint turned against its closing direction by `by` rad.
Grasp opened(Grasp g, double by)
{
    for (Finger& f : g.fingers) {
        for (std::size_t j = 0; j < f.joints.size(); ++j) {
            f.joints[j].initialValue -= closingDirection(f, j) * by;
        }
    }
    return g;
}

void BM_CloseHand_PaperExampleOpened20deg(benchmark::State& state)
{
    const Grasp g = opened(test::paperExampleWithOutline(), 20.0 * std::numbers::pi / 180.0);
    for (auto _ : state) {
        benchmark::DoNotOptimize(closeHand(g));
    }
}
BENCHMARK(BM_CloseHand_PaperExampleOpened20deg)->Unit(benchmark::kMicrosecond);

/// The five-finger, four-joint hand round a 30 mm disc (20 links, 20 contacts), every joint
/// opened by 5 degrees.
void BM_CloseHand_Hand5x4Opened5deg(benchmark::State& state)
{
    const Grasp g = opened(test::envelopingHand(5, 4), 5.0 * std::numbers::pi / 180.0);
    for (auto _ : state) {
        benchmark::DoNotOptimize(closeHand(g));
    }
}
BENCHMARK(BM_CloseHand_Hand5x4Opened5deg)->Unit(benchmark::kMicrosecond);

Grasp fiveFingerHandProject()
{
    LoadResult r = loadProjectFile(std::string(PREHENSILE_SOURCE_DIR) + "/projects/five-finger-hand.grasp.json");
    if (!r.ok()) {
        throw std::runtime_error(r.error.message);
    }
    return *r.grasp;
}

/// projects/five-finger-hand.grasp.json (five fingers of three joints round an ellipse, 10 pads),
/// every joint opened by 5 degrees.
void BM_CloseHand_FiveFingerHandOpened5deg(benchmark::State& state)
{
    const Grasp g = opened(fiveFingerHandProject(), 5.0 * std::numbers::pi / 180.0);
    for (auto _ : state) {
        benchmark::DoNotOptimize(closeHand(g));
    }
}
BENCHMARK(BM_CloseHand_FiveFingerHandOpened5deg)->Unit(benchmark::kMicrosecond);

/// Keeping that hand on its object after the object moved 0.2 mm (one drag move's worth).
void BM_KeepFingersClosed_FiveFingerHandMoved(benchmark::State& state)
{
    Grasp g = fiveFingerHandProject();
    g.objectPose.x += 0.0002;
    for (auto _ : state) {
        benchmark::DoNotOptimize(keepFingersClosed(g));
    }
}
BENCHMARK(BM_KeepFingersClosed_FiveFingerHandMoved)->Unit(benchmark::kMicrosecond);

/// The keep-closed drag: one move of a mouse drag of the object. 16 seeded drags of up to 5 mm,
/// each in 25 equal moves, every move kept closed from the state the move before left (as the
/// editor's merged command does); the inputs of those 400 moves are made once, then timed in
/// turn. The body check and, when taken, the fallback to closing are in the time. The median
/// over the repetitions is the figure (target <= 4 ms).
void BM_KeepFingersClosed_FiveFingerHandDrag(benchmark::State& state)
{
    const Grasp start = fiveFingerHandProject();
    std::mt19937 rng(32);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<Grasp> moves;
    for (int d = 0; d < 16; ++d) {
        const double length = 0.005 * std::sqrt(unit(rng));
        const double angle = 2.0 * std::numbers::pi * unit(rng);
        Grasp kept = start;
        for (int m = 1; m <= 25; ++m) {
            Grasp g = kept;
            g.objectPose.x = start.objectPose.x + length * std::cos(angle) * m / 25.0;
            g.objectPose.y = start.objectPose.y + length * std::sin(angle) * m / 25.0;
            moves.push_back(g);
            const CloseHandResult r = keepFingersClosed(g);
            kept = r.ok() ? *r.grasp : g;
        }
    }
    std::size_t k = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(keepFingersClosed(moves[k++ % moves.size()]));
    }
}
BENCHMARK(BM_KeepFingersClosed_FiveFingerHandDrag)
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

/// The same hand closed already: what keeping the fingers on the object costs when nothing moved.
void BM_CloseHand_Hand5x4Closed(benchmark::State& state)
{
    const Grasp g = test::envelopingHand(5, 4);
    for (auto _ : state) {
        benchmark::DoNotOptimize(closeHand(g));
    }
}
BENCHMARK(BM_CloseHand_Hand5x4Closed)->Unit(benchmark::kMicrosecond);

} // namespace
