// Work spread over threads in chunks of 16 indices taken from a shared counter, so that vertices of
// uneven cost (more or fewer occluders in view) balance out. The bake and its bench's raw-Embree
// peer use the same spread, so their times compare the tracing alone.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace phantom::bake {

// Calls work(i) for every i in [0, count) on `threads` threads (0: one per hardware thread).
template <typename PerIndex>
void parallelFor(size_t count, unsigned threads, PerIndex&& work) {
    const unsigned workers = threads ? threads : std::max(1u, std::thread::hardware_concurrency());
    std::atomic<size_t> next{0};
    auto run = [&] {
        for (size_t begin; (begin = next.fetch_add(16)) < count;) {
            for (size_t i = begin; i < std::min(count, begin + 16); ++i) work(i);
        }
    };
    std::vector<std::thread> pool;
    for (unsigned w = 1; w < workers; ++w) pool.emplace_back(run);
    run();
    for (std::thread& t : pool) t.join();
}

}  // namespace phantom::bake
