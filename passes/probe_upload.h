// A lat-long probe frame from the host (issue 13, point 3: probe.input, a 360 camera or a lat-long
// file sequence), into the image the live projection reads: the host writes each frame slot's
// staging buffer (rgba32f texels) before the frame, and this transfer copies it. A frame without a
// new probe frame records nothing (the projection does not read the image then: passes/
// sh_projection.h, FrameOfChange).
//   probe_upload  reads: the slot's staging buffer (host-written import)
//                 writes: the lat-long probe (rgba32f, transient)
//   records: one vkCmdCopyBufferToImage
#pragma once

#include "engine/graph/builder.h"

#include <string>

namespace phantom::passes {

constexpr VkFormat kProbeUploadFormat = VK_FORMAT_R32G32B32A32_SFLOAT;

// Imports the staging buffer (width x height x 16 bytes), rebound to the slot's every frame.
graph::BufferRef importProbeStaging(graph::GraphBuilder& graph, uint32_t width, uint32_t height);

// `upload`: this frame's staging holds a new probe frame.
graph::ImageRef addProbeUpload(graph::GraphBuilder& graph, graph::BufferRef staging, uint32_t width, uint32_t height, bool upload);

}  // namespace phantom::passes
