#include "engine/vk/timestamps.h"

#include "engine/vk/debug.h"

#include <utility>

namespace phantom::vk {

TimestampPool::TimestampPool(const Context& context, uint32_t pairs, const std::string& name)
    : device_(context.device()), pairs_(pairs), periodNs_(context.properties().limits.timestampPeriod) {
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = 2 * pairs;
    PHANTOM_VK(vkCreateQueryPool(device_, &info, nullptr, &pool_));
    setName(context, VK_OBJECT_TYPE_QUERY_POOL, pool_, name);
    vkResetQueryPool(device_, pool_, 0, 2 * pairs);
}

TimestampPool::~TimestampPool() {
    if (pool_) vkDestroyQueryPool(device_, pool_, nullptr);
}

TimestampPool& TimestampPool::operator=(TimestampPool&& other) noexcept {
    if (this != &other) {
        if (pool_) vkDestroyQueryPool(device_, pool_, nullptr);
        device_ = std::exchange(other.device_, VK_NULL_HANDLE);
        pool_ = std::exchange(other.pool_, VK_NULL_HANDLE);
        pairs_ = other.pairs_;
        periodNs_ = other.periodNs_;
    }
    return *this;
}

void TimestampPool::writeBegin(VkCommandBuffer cmd, uint32_t pair) const {
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, pool_, 2 * pair);
}

void TimestampPool::writeEnd(VkCommandBuffer cmd, uint32_t pair) const {
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, pool_, 2 * pair + 1);
}

std::vector<std::optional<double>> TimestampPool::collectAndReset(const std::vector<bool>& written) {
    std::vector<std::optional<double>> result(pairs_);
    for (uint32_t pair = 0; pair < pairs_ && pair < written.size(); ++pair) {
        if (!written[pair]) continue;
        uint64_t ticks[2] = {0, 0};
        PHANTOM_VK(vkGetQueryPoolResults(device_, pool_, 2 * pair, 2, sizeof(ticks), ticks, sizeof(uint64_t),
                                         VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
        result[pair] = static_cast<double>(ticks[1] - ticks[0]) * periodNs_ * 1e-6;
    }
    vkResetQueryPool(device_, pool_, 0, 2 * pairs_);
    return result;
}

}  // namespace phantom::vk
