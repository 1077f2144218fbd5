#include "passes/camera_staging_ring.h"

#include <cstring>
#include <stdexcept>
#include <string>

namespace phantom::passes {

namespace {

size_t bytesPerPixel(PixelLayout layout) { return layout == PixelLayout::RGBA8 ? 4 : 3; }

const char* layoutName(PixelLayout layout) { return layout == PixelLayout::RGBA8 ? "RGBA8" : "BGR8"; }

}  // namespace

CameraStagingRing::CameraStagingRing(const vk::Context& context, uint32_t width, uint32_t height, uint32_t slots)
    : width_(width), height_(height) {
    if (width == 0 || height == 0) throw std::invalid_argument("camera staging ring: the frame size must not be zero");
    if (slots == 0) throw std::invalid_argument("camera staging ring: it needs at least one slot");
    const VkDeviceSize frameBytes = VkDeviceSize{width} * height * 4;
    for (uint32_t i = 0; i < slots; ++i) {
        buffers_.emplace_back(context, vk::BufferInfo{frameBytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, vk::HostAccess::Upload, {}},
                              "camera_staging#" + std::to_string(i));
    }
}

graph::ResourceRef CameraStagingRing::import(graph::GraphBuilder& graph) {
    graph::ImportDesc staging;
    staging.bufferUsage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
    const graph::ResourceRef ref = graph.importBuffer("camera_staging", buffers_[0].size(), staging);
    importId_ = ref.id;
    return ref;
}

void CameraStagingRing::write(uint32_t slot, const uint8_t* pixels, size_t rowBytes, PixelLayout layout) {
    if (slot >= buffers_.size()) {
        throw std::invalid_argument("camera staging ring: slot " + std::to_string(slot) + " out of range (" +
                                    std::to_string(buffers_.size()) + " slots)");
    }
    if (pixels == nullptr) throw std::invalid_argument("camera staging ring: the camera frame has no pixels");
    const size_t sourceRow = size_t{width_} * bytesPerPixel(layout);
    if (rowBytes < sourceRow) {
        throw std::invalid_argument("camera staging ring: " + std::string(layoutName(layout)) + " rows of " +
                                    std::to_string(rowBytes) + " bytes are shorter than a " + std::to_string(width_) +
                                    "-pixel row (" + std::to_string(sourceRow) + " bytes)");
    }
    auto* target = static_cast<uint8_t*>(buffers_[slot].mapped());
    const size_t targetRow = size_t{width_} * 4;
    for (uint32_t y = 0; y < height_; ++y) {
        const uint8_t* in = pixels + y * rowBytes;
        uint8_t* out = target + y * targetRow;
        if (layout == PixelLayout::RGBA8) {
            std::memcpy(out, in, targetRow);
            continue;
        }
        for (uint32_t x = 0; x < width_; ++x, in += 3, out += 4) {
            out[0] = in[2];
            out[1] = in[1];
            out[2] = in[0];
            out[3] = 255;
        }
    }
}

void CameraStagingRing::bind(graph::Executor& executor, uint32_t slot) const {
    if (importId_ == ~0u) throw std::logic_error("camera staging ring: bind() before import()");
    if (slot >= buffers_.size()) {
        throw std::invalid_argument("camera staging ring: slot " + std::to_string(slot) + " out of range (" +
                                    std::to_string(buffers_.size()) + " slots)");
    }
    executor.bindBuffer(importId_, buffers_[slot].handle());
}

}  // namespace phantom::passes
