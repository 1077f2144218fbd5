// The --stats JSON (ARCHITECTURE §7): device, size, views, frame count, frame time and latency
// (median, p95), GPU time per pass (median) and the passes the graph culled, and every
// kSampleFrames frames the resident memory, the live device allocations and the frame time p95
// since the sample before (the soak's figures, docs/bench/soak.md).
#pragma once

#include "engine/graph/compiled.h"
#include "engine/graph/execute.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace phantom::apps {

double percentile(std::vector<double> values, double fraction);

constexpr size_t kSampleFrames = 100;
// Per-frame records allocated up front for at most this many frames (0.8 MB a series): a soak's
// 10,000 fit, a run of millions grows its records as it goes.
constexpr size_t kPreallocatedFrames = 100'000;

struct MemorySample {
    size_t frame = 0;  // frames completed
    size_t residentBytes = 0;
    uint32_t deviceAllocations = 0;
    uint64_t deviceBytes = 0;
    double frameMsP95 = 0;  // of the frames since the previous sample
};

class RunStats {
public:
    // The per-frame records for `expectedFrames` (at most kPreallocatedFrames) are allocated and
    // touched here, before the first frame, so that the resident memory the samples record grows
    // only with what the frames leak.
    explicit RunStats(size_t expectedFrames = 0);
    void addFrame(const graph::FrameTiming& timing, std::chrono::steady_clock::time_point captured);
    nlohmann::json toJson(const std::string& device, uint32_t width, uint32_t height, uint32_t views,
                          const graph::Executor& executor) const;

private:
    nlohmann::json samplesJson() const;
    std::vector<double> frameMs_;
    std::vector<double> latencyMs_;
    std::map<size_t, std::vector<double>> passMs_;
    std::vector<MemorySample> samples_;
    size_t expectedFrames_ = 0;
    size_t windowStart_ = 0;  // the first of frameMs_ since the last sample
    std::chrono::steady_clock::time_point lastCompleted_{};
    size_t frames_ = 0;
};

}  // namespace phantom::apps
