// Camera upload (the paper's "real world in"): the camera frame the host wrote into this frame
// slot's staging buffer is copied, bytes as they are, into an 8-bit sRGB image whose view maps its
// channels to RGBA (passes/camera_format.h). Whatever samples that view reads linear float, decoded
// by the hardware per texel before filtering: no conversion pass and no 8-bit step after it.
//   reads:  camera_staging (imported buffer, host-written)
//   writes: camera_image (imported, one per frame slot: sampled views need the slot's own image;
//           in stereo one layer per eye, layer 0 the left)
//   records: one vkCmdCopyBufferToImage (every layer)
// It runs on the transfer lane, so on GPUs with a transfer queue the copy overlaps the previous
// frame's rendering.
#pragma once

#include "engine/graph/builder.h"
#include "engine/graph/execute.h"
#include "engine/vk/resources.h"
#include "passes/camera_format.h"
#include "passes/camera_staging_ring.h"

#include <vector>

namespace phantom::passes {

class CameraUpload {
public:
    // `views` > 1: a stereo camera, the image a per-view import with a layer per eye.
    CameraUpload(const vk::Context& context, uint32_t width, uint32_t height, uint32_t slots, PixelLayout layout,
                 const CameraImageFormat& format, uint32_t views = 1);
    // The format chooseCameraImageFormat picks for `layout` on this device.
    CameraUpload(const vk::Context& context, uint32_t width, uint32_t height, uint32_t slots, PixelLayout layout,
                 uint32_t views = 1);
    ~CameraUpload();
    CameraUpload(const CameraUpload&) = delete;
    CameraUpload& operator=(const CameraUpload&) = delete;

    // Declares the staging buffer and the camera image as imports of `graph` and the copy between
    // them; returns the camera image (sample it for linear RGBA). Call once per graph.
    graph::ImageRef add(graph::GraphBuilder& graph);
    // The frame (of eye `view`) into `slot`'s staging buffer (CameraStagingRing::write).
    void write(uint32_t slot, const uint8_t* pixels, size_t rowBytes, uint32_t view = 0) {
        staging_.write(slot, pixels, rowBytes, view);
    }
    // Binds `slot`'s staging buffer and camera image to the imports of the graph last given to add().
    void bind(graph::Executor& executor, uint32_t slot) const;

    const CameraImageFormat& format() const { return format_; }
    uint32_t width() const { return staging_.width(); }
    uint32_t height() const { return staging_.height(); }

private:
    VkDevice device_;
    CameraImageFormat format_;
    CameraStagingRing staging_;
    std::vector<uint32_t> families_;  // concurrent sharing across the lanes' families, where there are several
    std::vector<vk::Image> images_;
    std::vector<VkImageView> views_;  // with the format's component mapping
    uint32_t imageId_ = ~0u;
};

}  // namespace phantom::passes
