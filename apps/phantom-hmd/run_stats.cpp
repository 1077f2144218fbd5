#include "apps/phantom-hmd/run_stats.h"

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

void RunStats::addFrame(const graph::FrameTiming& timing, std::chrono::steady_clock::time_point captured) {
    using Ms = std::chrono::duration<double, std::milli>;
    if (frames_ > 0) frameMs_.push_back(Ms(timing.completed - lastCompleted_).count());
    lastCompleted_ = timing.completed;
    latencyMs_.push_back(Ms(timing.completed - captured).count());
    for (size_t pass = 0; pass < timing.passGpuMs.size(); ++pass) {
        if (timing.passGpuMs[pass]) passMs_[pass].push_back(*timing.passGpuMs[pass]);
    }
    ++frames_;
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
              {"device_bytes", vk::DeviceMemory::liveBytes()}}}};
}

}  // namespace phantom::apps
