#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>
#include <thread>
#include <vector>

namespace prehensile {

/// Runs `work` on `threads` threads at once (0: one per hardware thread), never more than
/// `useful` (the number of pieces the work splits into), this thread being one of them; returns
/// when all have. The work shares its pieces out itself (an atomic counter), so results do not
/// depend on the count.
inline void runOnThreads(int threads, std::size_t useful, const std::function<void()>& work)
{
    const std::size_t wanted =
        threads > 0 ? static_cast<std::size_t>(threads) : std::max<std::size_t>(1, std::thread::hardware_concurrency());
    const std::size_t count = std::clamp<std::size_t>(wanted, 1, std::max<std::size_t>(useful, 1));
    std::vector<std::thread> pool;
    pool.reserve(count - 1);
    for (std::size_t t = 1; t < count; ++t) {
        pool.emplace_back(work);
    }
    work();
    for (std::thread& t : pool) {
        t.join();
    }
}

} // namespace prehensile
