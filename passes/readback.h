// Readback: the output image copied into a host-visible buffer of this frame slot, left ready for
// the host to read once the frame completes (final state HOST_READ, declared by the import).
//   reads:  an image (transfer source)
//   writes: the readback buffer (imported, host-visible)
//   records: one vkCmdCopyImageToBuffer of the given aspect
#pragma once

#include "engine/graph/builder.h"

namespace phantom::passes {

graph::BufferRef addReadback(graph::GraphBuilder& graph, const std::string& name, graph::ImageRef image,
                               graph::BufferRef buffer, VkImageAspectFlagBits aspect = VK_IMAGE_ASPECT_COLOR_BIT);

}  // namespace phantom::passes
