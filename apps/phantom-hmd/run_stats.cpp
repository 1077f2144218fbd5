#include "apps/phantom-hmd/run_stats.h"

#include "apps/phantom-hmd/resident_memory.h"
#include "engine/vk/memory.h"

#include <algorithm>
#include <cmath>

namespace phantom::apps {

double percentile(std::vector<double> values, double fraction) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const double position = fraction * static_cast<double>(values.size() - 1);
    const auto below = static_cast<size_t>(std::floor(position));
    const size_t above = std::min(below + 1, values.size() - 1);
    const double t = position - static_cast<double>(below);
    return values[below] * (1.0 - t) + values[above] * t;
}

namespace {

// Capacity for `count` values whose pages are already resident: push_back then writes into
// memory the process already holds.
void reserveResident(std::vector<double>& values, size_t count) {
    values.resize(count);
    values.clear();
}

MemorySample sampleNow(size_t frame, const std::vector<double>& frameMs, size_t windowStart) {
    const std::vector<double> window(frameMs.begin() + static_cast<ptrdiff_t>(windowStart), frameMs.end());
    return {frame, residentBytes(), vk::DeviceMemory::liveAllocations(), vk::DeviceMemory::liveBytes(),
            percentile(window, 0.95)};
}

}  // namespace

RunStats::RunStats(size_t expectedFrames) : expectedFrames_(std::min(expectedFrames, kPreallocatedFrames)) {
    reserveResident(frameMs_, expectedFrames_);
    reserveResident(latencyMs_, expectedFrames_);
    samples_.reserve(expectedFrames_ / kSampleFrames + 2);
}

void RunStats::addFrame(const graph::FrameTiming& timing, std::chrono::steady_clock::time_point captured) {
    using Ms = std::chrono::duration<double, std::milli>;
    if (frames_ > 0) frameMs_.push_back(Ms(timing.completed - lastCompleted_).count());
    lastCompleted_ = timing.completed;
    latencyMs_.push_back(Ms(timing.completed - captured).count());
    for (size_t pass = 0; pass < timing.passGpuMs.size(); ++pass) {
        if (!timing.passGpuMs[pass]) continue;
        std::vector<double>& times = passMs_[pass];
        if (times.capacity() == 0) reserveResident(times, expectedFrames_);
        times.push_back(*timing.passGpuMs[pass]);
    }
    ++frames_;
    if (frames_ % kSampleFrames == 0) {
        samples_.push_back(sampleNow(frames_, frameMs_, windowStart_));
        windowStart_ = frameMs_.size();
    }
}

nlohmann::json RunStats::toJson(const std::string& device, uint32_t width, uint32_t height, uint32_t views,
                                const graph::Executor& executor) const {
    const graph::CompiledGraph& compiled = executor.compiled();
    nlohmann::json passes = nlohmann::json::array();
    for (size_t i = 0; i < compiled.passes.size(); ++i) {
        nlohmann::json pass{{"name", compiled.passes[i].name}, {"queue", graph::laneName(compiled.passes[i].lane)}};
        auto found = passMs_.find(i);
        pass["gpu_ms_median"] = found == passMs_.end() ? nlohmann::json(nullptr)
                                                       : nlohmann::json(percentile(found->second, 0.5));
        passes.push_back(pass);
    }
    return {{"device", device},
            {"width", width},
            {"height", height},
            {"views", views},
            {"frames", frames_},
            {"frame_ms", {{"median", percentile(frameMs_, 0.5)}, {"p95", percentile(frameMs_, 0.95)}}},
            {"passes", passes},
            {"culled_passes", compiled.culled},
            {"latency_ms", {{"median", percentile(latencyMs_, 0.5)}}},
            {"memory",
             {{"transient_bytes_per_slot", executor.transientBytesPerSlot()},
              {"transient_bytes_unaliased", compiled.unaliasedBytes},
              {"frames_in_flight", executor.framesInFlight()},
              {"device_allocations", vk::DeviceMemory::liveAllocations()},
              {"device_bytes", vk::DeviceMemory::liveBytes()}}},
            {"samples", samplesJson()}};
}

nlohmann::json RunStats::samplesJson() const {
    nlohmann::json samples = nlohmann::json::array();
    for (const MemorySample& s : samples_) {
        samples.push_back({{"frame", s.frame},
                           {"rss_bytes", s.residentBytes},
                           {"device_allocations", s.deviceAllocations},
                           {"device_bytes", s.deviceBytes},
                           {"frame_ms_p95", s.frameMsP95}});
    }
    return samples;
}

}  // namespace phantom::apps
