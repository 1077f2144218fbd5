#include "engine/vk/one_shot.h"

#include "engine/vk/descriptors.h"

#include <cstring>

namespace phantom::vk {

void submitOnce(const Context& context, const std::function<void(VkCommandBuffer)>& record) {
    const VkDevice device = context.device();
    uint32_t family = 0;
    while (!(context.queueFamilies()[family].flags & VK_QUEUE_GRAPHICS_BIT)) ++family;
    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
    poolInfo.queueFamilyIndex = family;
    VkCommandPool pool = VK_NULL_HANDLE;
    PHANTOM_VK(vkCreateCommandPool(device, &poolInfo, nullptr, &pool));
    // Destroyed after the wait below (or the pool's destruction on failure), so it outlives its sets' use.
    DescriptorArena descriptors(context, "one_shot.descriptors");
    try {
        VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        allocate.commandPool = pool;
        allocate.commandBufferCount = 1;
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        PHANTOM_VK(vkAllocateCommandBuffers(device, &allocate, &cmd));
        VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
        PHANTOM_VK(vkBeginCommandBuffer(cmd, &begin));
        {
            ScopedDescriptorArena attach(context, cmd, descriptors);
            record(cmd);
        }
        PHANTOM_VK(vkEndCommandBuffer(cmd));
        VkCommandBufferSubmitInfo command{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
        command.commandBuffer = cmd;
        VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
        submit.commandBufferInfoCount = 1;
        submit.pCommandBufferInfos = &command;
        const VkQueue queue = context.queue(family, 0);
        PHANTOM_VK(vkQueueSubmit2(queue, 1, &submit, VK_NULL_HANDLE));
        PHANTOM_VK(vkQueueWaitIdle(queue));
    } catch (...) {
        vkDestroyCommandPool(device, pool, nullptr);
        throw;
    }
    vkDestroyCommandPool(device, pool, nullptr);
}

void uploadImageOnce(const Context& context, const Image& image, std::span<const std::byte> bytes,
                     VkImageLayout finalLayout, VkPipelineStageFlags2 consumerStages) {
    Buffer staging(context, {bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, HostAccess::Upload, {}}, "one_shot_staging");
    std::memcpy(staging.mapped(), bytes.data(), bytes.size());
    submitOnce(context, [&](VkCommandBuffer cmd) {
        const ImageInfo& info = image.info();
        VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
        barrier.dstStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
        barrier.dstAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        barrier.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
        barrier.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
        barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        barrier.image = image.handle();
        barrier.subresourceRange = {image.aspects(), 0, info.mipLevels, 0, info.layers};
        VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        dependency.imageMemoryBarrierCount = 1;
        dependency.pImageMemoryBarriers = &barrier;
        vkCmdPipelineBarrier2(cmd, &dependency);
        VkBufferImageCopy region{};
        region.imageSubresource = {image.aspects(), 0, 0, info.layers};
        region.imageExtent = {info.width, info.height, 1};
        vkCmdCopyBufferToImage(cmd, staging.handle(), image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
        barrier.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
        barrier.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        barrier.dstStageMask = consumerStages;
        barrier.dstAccessMask = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
        barrier.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
        barrier.newLayout = finalLayout;
        vkCmdPipelineBarrier2(cmd, &dependency);
    });
}

}  // namespace phantom::vk
