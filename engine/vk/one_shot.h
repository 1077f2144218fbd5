// One-off uploads outside the frame graph (textures and probes loaded once at start-up): record,
// submit, wait. Not for per-frame data, which goes through the graph's passes.
#pragma once

#include "engine/vk/resources.h"

#include <functional>
#include <span>

namespace phantom::vk {

// Records `record` into a fresh command buffer on the graphics queue, submits it and waits.
void submitOnce(const Context& context, const std::function<void(VkCommandBuffer)>& record);

// Copies `bytes` (tightly packed rows of the image's format, mip 0, its layers one after another)
// into `image` and leaves it in `finalLayout`, visible to `consumerStages`. Blocks until the copy
// has completed.
void uploadImageOnce(const Context& context, const Image& image, std::span<const std::byte> bytes,
                     VkImageLayout finalLayout, VkPipelineStageFlags2 consumerStages);

}  // namespace phantom::vk
