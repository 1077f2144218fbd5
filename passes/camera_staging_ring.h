// The camera frames' way onto the GPU: one host-visible staging buffer per frame in flight, each
// holding one frame as tightly packed rows of the camera image's texels (passes/camera_format.h).
// The host writes a slot only after the executor handed that slot back (beginFrame), so a frame
// being copied is never overwritten. Cameras and OpenCV deliver rows with padding; write() drops
// it, and widens 3-byte pixels with an alpha byte where the image has 4-byte texels. It never
// reorders channels: the image view does that on the GPU. A stereo ring holds both eyes per slot,
// one image layer after the other.
#pragma once

#include "engine/graph/builder.h"
#include "engine/graph/execute.h"
#include "engine/vk/resources.h"
#include "passes/camera_format.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace phantom::passes {

class CameraStagingRing {
public:
    // Throws std::invalid_argument for a zero size, no slots or views, or RGBA8 frames into 3-byte texels.
    CameraStagingRing(const vk::Context& context, uint32_t width, uint32_t height, uint32_t slots, PixelLayout layout,
                      uint32_t bytesPerTexel, uint32_t views = 1);

    // Declares the staging buffer as an import of `graph` ("camera_staging"); call once per graph.
    graph::BufferRef import(graph::GraphBuilder& graph);
    // Fills `view`'s layer of `slot` with one frame of `height` rows in the ring's layout, `rowBytes`
    // apart. Throws std::invalid_argument for a slot or view out of range, a null image or rows
    // shorter than the frame's width.
    void write(uint32_t slot, const uint8_t* pixels, size_t rowBytes, uint32_t view = 0);
    // Binds `slot`'s buffer to the import of the graph last declared with import().
    void bind(graph::Executor& executor, uint32_t slot) const;

    uint32_t width() const { return width_; }
    uint32_t height() const { return height_; }
    uint32_t slots() const { return static_cast<uint32_t>(buffers_.size()); }
    uint32_t views() const { return views_; }

private:
    uint32_t width_;
    uint32_t height_;
    PixelLayout layout_;
    uint32_t bytesPerTexel_;
    uint32_t views_;
    std::vector<vk::Buffer> buffers_;
    uint32_t importId_ = ~0u;
};

}  // namespace phantom::passes
