// Camera upload, first half (the paper's "real world in"): the camera frame the host wrote into
// this frame slot's staging buffer is copied into a GPU image.
//   reads:  staging (imported buffer, RGBA8 rows, host-written)
//   writes: camera_encoded (transient RGBA8 image, sRGB-encoded values)
//   records: one vkCmdCopyBufferToImage
// It runs on the transfer lane, so on GPUs with a transfer queue the copy overlaps the previous
// frame's rendering.
#pragma once

#include "engine/graph/builder.h"

namespace phantom::passes {

graph::ResourceRef addCameraUpload(graph::GraphBuilder& graph, graph::ResourceRef staging, uint32_t width,
                                   uint32_t height);

}  // namespace phantom::passes
