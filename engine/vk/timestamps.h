// GPU timestamps: a query pool with a begin/end pair per pass, reset from the host once the frame
// that used it has completed (hostQueryReset), read back then.
#pragma once

#include "engine/vk/context.h"

#include <optional>
#include <string>
#include <vector>

namespace phantom::vk {

class TimestampPool {
public:
    TimestampPool() = default;
    TimestampPool(const Context& context, uint32_t pairs, const std::string& name);
    ~TimestampPool();
    TimestampPool(TimestampPool&& other) noexcept { *this = std::move(other); }
    TimestampPool& operator=(TimestampPool&& other) noexcept;

    void writeBegin(VkCommandBuffer cmd, uint32_t pair) const;
    void writeEnd(VkCommandBuffer cmd, uint32_t pair) const;
    // Milliseconds per pair written since the last reset (no value for pairs never written), then
    // resets the pool. Only call once the GPU work that wrote them has completed.
    std::vector<std::optional<double>> collectAndReset(const std::vector<bool>& written);

private:
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueryPool pool_ = VK_NULL_HANDLE;
    uint32_t pairs_ = 0;
    double periodNs_ = 1.0;
};

}  // namespace phantom::vk
