// The --stats JSON (ARCHITECTURE §7): device, size, views, frame count, frame time and latency
// (median, p95), GPU time per pass (median) and the passes the graph culled.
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

class RunStats {
public:
    void addFrame(const graph::FrameTiming& timing, std::chrono::steady_clock::time_point captured);
    nlohmann::json toJson(const std::string& device, uint32_t width, uint32_t height, uint32_t views,
                          const graph::Executor& executor) const;

private:
    std::vector<double> frameMs_;
    std::vector<double> latencyMs_;
    std::map<size_t, std::vector<double>> passMs_;
    std::chrono::steady_clock::time_point lastCompleted_{};
    size_t frames_ = 0;
};

}  // namespace phantom::apps
