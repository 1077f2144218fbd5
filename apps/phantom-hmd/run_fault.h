// A Vulkan error in the middle of a run (a lost device, exhausted device or host memory): the
// frame loop stops there, the frames in flight are waited for where the device still answers, and
// the run writes what is whole: its stats with the fault, and the last completed frame unless the
// device is lost. It exits with 1, the message naming the pass that was recorded or submitted.
#pragma once

#include "engine/graph/execute.h"
#include "engine/vk/check.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace phantom::apps {

struct RunFault {
    std::string message;  // the call, the result and where (engine/graph/execute.cpp's pass or batch)
    VkResult result = VK_ERROR_UNKNOWN;
    bool deviceLost() const { return result == VK_ERROR_DEVICE_LOST; }
};

RunFault faultOf(const vk::Error& error);

// Waits for the frames in flight; a Vulkan error there becomes `fault` when there was none.
void finishFrames(graph::Executor& executor, std::optional<RunFault>& fault);

nlohmann::json faultJson(const RunFault& fault, uint32_t framesRendered);

// Says on stderr what failed and what was written; returns 1 (kExitRuntimeFailure).
int reportFault(const RunFault& fault, uint32_t framesRendered, bool frameWritten, bool statsWritten);

}  // namespace phantom::apps
