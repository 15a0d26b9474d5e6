#pragma once

#include "design/DesignPoint.h"
#include "design/WorkerThreads.h"

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace prehensile {

/// How forEachDesign shares the designs out.
struct DesignLoopOptions {
    std::size_t designs = 0;   ///< designs 0 to designs - 1
    std::size_t blockSize = 1; ///< designs handed to a thread at a time, in order
    /// A fresh workspace per design: re-closing and re-balancing move values other than the
    /// parameters, so that each design must start from the grasp given. Otherwise each thread
    /// keeps one workspace and only sets its parameters anew.
    bool fresh = false;
    int threads = 0; ///< 0: one per hardware thread; never more than the blocks
    /// Checked before every design; when it reads true every thread stops after its design.
    const std::atomic<bool>* cancel = nullptr;
};

/// The one worker loop of a map (StabilityMap), an evaluation (Evaluate) and a sweep
/// (ParameterSweep): every design is a DesignWorkspace of the grasp with the parameters at `paths`,
/// which the visitor sets and analyses. Each thread makes its own visitor (makeVisitor()) and calls
/// visitor(design, workspace) for each design it takes, then visitor.blockDone(first, end) after
/// each whole block and visitor.finish() when it has no more (for a visitor that has them), so a
/// visitor keeps its storage and results per thread. Returns true when cancelled.
template <class MakeVisitor>
bool forEachDesign(const Grasp& grasp, const std::vector<std::string>& paths, const DesignLoopOptions& options,
                   MakeVisitor&& makeVisitor)
{
    const std::size_t block = std::max<std::size_t>(1, options.blockSize);
    const std::size_t blocks = (options.designs + block - 1) / block;
    std::atomic<std::size_t> nextBlock{0};
    std::atomic<bool> stopped{false};
    runOnThreads(options.threads, blocks, [&]() {
        auto visitor = makeVisitor();
        std::optional<DesignWorkspace> shared;
        for (std::size_t b = nextBlock.fetch_add(1); b < blocks && !stopped.load(); b = nextBlock.fetch_add(1)) {
            const std::size_t first = b * block;
            const std::size_t end = std::min(options.designs, first + block);
            for (std::size_t d = first; d < end; ++d) {
                if (options.cancel != nullptr && options.cancel->load(std::memory_order_relaxed)) {
                    stopped.store(true);
                    break;
                }
                std::optional<DesignWorkspace> own;
                if (options.fresh) {
                    own.emplace(grasp, paths);
                } else if (!shared) {
                    shared.emplace(grasp, paths);
                }
                visitor(d, options.fresh ? *own : *shared);
            }
            if (stopped.load()) {
                break;
            }
            if constexpr (requires { visitor.blockDone(first, end); }) {
                visitor.blockDone(first, end);
            }
        }
        if constexpr (requires { visitor.finish(); }) {
            visitor.finish();
        }
    });
    return stopped.load();
}

} // namespace prehensile
