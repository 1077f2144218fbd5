// The camera frames' way onto the GPU: one host-visible staging buffer per frame in flight, each
// holding one frame as the tightly packed RGBA8 rows the camera upload pass copies into an image.
// The host writes a slot only after the executor handed that slot back (beginFrame), so a frame
// being copied is never overwritten. Cameras and OpenCV deliver 3-channel BGR rows with padding;
// write() converts them on the way in, so an app hands over cv::Mat data as it is.
#pragma once

#include "engine/graph/builder.h"
#include "engine/graph/execute.h"
#include "engine/vk/resources.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace phantom::passes {

enum class PixelLayout { RGBA8, BGR8 };  // BGR8: OpenCV's CV_8UC3 order, written with alpha 255

class CameraStagingRing {
public:
    CameraStagingRing(const vk::Context& context, uint32_t width, uint32_t height, uint32_t slots);

    // Declares the staging buffer as an import of `graph` ("camera_staging"); call once per graph.
    graph::ResourceRef import(graph::GraphBuilder& graph);
    // Fills `slot` with one frame of `height` rows, `rowBytes` apart. Throws std::invalid_argument
    // for a slot out of range, a null image or rows shorter than the frame's width.
    void write(uint32_t slot, const uint8_t* pixels, size_t rowBytes, PixelLayout layout);
    // Binds `slot`'s buffer to the import of the graph last declared with import().
    void bind(graph::Executor& executor, uint32_t slot) const;

    uint32_t width() const { return width_; }
    uint32_t height() const { return height_; }
    uint32_t slots() const { return static_cast<uint32_t>(buffers_.size()); }

private:
    uint32_t width_;
    uint32_t height_;
    std::vector<vk::Buffer> buffers_;
    uint32_t importId_ = ~0u;
};

}  // namespace phantom::passes
