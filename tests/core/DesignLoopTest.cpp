// The one worker loop of maps, evaluations and sweeps (design/DesignLoop.h): every design is
// visited exactly once whatever the thread count and block size, each block is reported done once,
// a fresh workspace per design starts from the grasp given, and a cancel stops every thread.
#include "design/DesignLoop.h"
#include "mechanics/ParameterPath.h"
#include "model/PaperExample.h"

#include <atomic>
#include <gtest/gtest.h>
#include <vector>

using namespace prehensile;

namespace {

const std::string kappaPath = "fingers[0].joints[0].contacts[0].kappa_f";

/// Counts the designs and blocks a loop visits; each thread's visitor adds its own to the totals.
struct Counts {
    std::vector<std::atomic<int>> visits;
    std::atomic<std::size_t> blockDesigns{0};
    std::atomic<int> blocks{0};
    std::atomic<int> finished{0};
    explicit Counts(std::size_t designs) : visits(designs) {}
};

struct CountingVisitor {
    Counts& counts;
    void operator()(std::size_t design, DesignWorkspace&) { counts.visits[design].fetch_add(1); }
    void blockDone(std::size_t first, std::size_t end)
    {
        counts.blockDesigns.fetch_add(end - first);
        counts.blocks.fetch_add(1);
    }
    void finish() { counts.finished.fetch_add(1); }
};

} // namespace

TEST(DesignLoop, VisitsEveryDesignOnceForAnyThreadsAndBlocks)
{
    const Grasp grasp = paperExample();
    for (const int threads : {1, 2, 5}) {
        for (const std::size_t block : {std::size_t{1}, std::size_t{7}, std::size_t{256}}) {
            Counts counts(103);
            DesignLoopOptions loop;
            loop.designs = 103;
            loop.blockSize = block;
            loop.threads = threads;
            const bool cancelled =
                forEachDesign(grasp, {kappaPath}, loop, [&counts] { return CountingVisitor{counts}; });
            EXPECT_FALSE(cancelled);
            for (std::size_t d = 0; d < 103; ++d) {
                EXPECT_EQ(counts.visits[d].load(), 1)
                    << "design " << d << ", " << threads << " threads, block " << block;
            }
            EXPECT_EQ(counts.blockDesigns.load(), 103u);
            EXPECT_EQ(counts.blocks.load(), static_cast<int>((103 + block - 1) / block));
            // One visitor per thread, each finished once: as many threads as asked, never more than blocks.
            EXPECT_EQ(counts.finished.load(), std::min<int>(threads, counts.blocks.load()));
        }
    }
}

TEST(DesignLoop, AFreshWorkspaceStartsFromTheGraspGivenAndASharedOneKeepsItsValues)
{
    const Grasp grasp = paperExample();
    Grasp probe = grasp;
    const double given = resolveParameter(probe, kappaPath).ref.value();
    for (const bool fresh : {true, false}) {
        std::vector<double> seen(10, 0.0);
        DesignLoopOptions loop;
        loop.designs = 10;
        loop.threads = 1;
        loop.fresh = fresh;
        forEachDesign(grasp, {kappaPath}, loop, [&seen, given] {
            return [&seen, given](std::size_t d, DesignWorkspace& w) {
                seen[d] = w.parameters()[0].ref.value(); // what the design starts from
                w.parameters()[0].ref.set(given + 1.0 + static_cast<double>(d));
            };
        });
        EXPECT_EQ(seen[0], given);
        for (std::size_t d = 1; d < seen.size(); ++d) {
            // Exact: a fresh copy of the grasp, or the value the design before set.
            EXPECT_EQ(seen[d], fresh ? given : given + static_cast<double>(d)) << "design " << d;
        }
    }
}

TEST(DesignLoop, ACancelStopsEveryThreadAndIsReturned)
{
    const Grasp grasp = paperExample();
    std::atomic<bool> cancel{false};
    std::atomic<int> visited{0};
    DesignLoopOptions loop;
    loop.designs = 100000;
    loop.blockSize = 16;
    loop.threads = 3;
    loop.cancel = &cancel;
    const bool cancelled = forEachDesign(grasp, {kappaPath}, loop, [&] {
        return [&](std::size_t, DesignWorkspace&) {
            if (visited.fetch_add(1) == 50) {
                cancel.store(true);
            }
        };
    });
    EXPECT_TRUE(cancelled);
    // Each of the 3 threads finishes the design under way at most: 51 + 3 at the most.
    EXPECT_GE(visited.load(), 51);
    EXPECT_LE(visited.load(), 54);
}
