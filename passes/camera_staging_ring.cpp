#include "passes/camera_staging_ring.h"

#include <bit>
#include <cstring>
#include <stdexcept>
#include <string>

namespace phantom::passes {

namespace {

size_t bytesPerPixel(PixelLayout layout) { return layout == PixelLayout::RGBA8 ? 4 : 3; }

const char* layoutName(PixelLayout layout) { return layout == PixelLayout::RGBA8 ? "RGBA8" : "BGR8"; }

// 3-byte pixels to 4-byte texels, channels in place, alpha 255. Each pixel is read as a 4-byte
// word (its 3 bytes and the next pixel's first), so the compiler can vectorise the loop; the
// row's last pixel, whose fourth byte may lie past the row, is read byte by byte.
void widenRow(const uint8_t* in, uint8_t* out, uint32_t width) {
    constexpr uint32_t kAlpha = 0xFF000000u;  // little-endian: the fourth byte
    static_assert(std::endian::native == std::endian::little);
    for (uint32_t x = 0; x + 1 < width; ++x) {
        uint32_t word;
        std::memcpy(&word, in + 3 * size_t{x}, 4);
        word = (word & 0x00FFFFFFu) | kAlpha;
        std::memcpy(out + 4 * size_t{x}, &word, 4);
    }
    const size_t last = width - 1;
    std::memcpy(out + 4 * last, in + 3 * last, 3);
    out[4 * last + 3] = 255;
}

}  // namespace

CameraStagingRing::CameraStagingRing(const vk::Context& context, uint32_t width, uint32_t height, uint32_t slots,
                                     PixelLayout layout, uint32_t bytesPerTexel, uint32_t views)
    : width_(width), height_(height), layout_(layout), bytesPerTexel_(bytesPerTexel), views_(views) {
    if (width == 0 || height == 0) throw std::invalid_argument("camera staging ring: the frame size must not be zero");
    if (views == 0) throw std::invalid_argument("camera staging ring: it needs at least one view");
    if (slots == 0) throw std::invalid_argument("camera staging ring: it needs at least one slot");
    if (bytesPerTexel != 4 && (bytesPerTexel != 3 || layout != PixelLayout::BGR8)) {
        throw std::invalid_argument("camera staging ring: " + std::string(layoutName(layout)) + " frames do not fit " +
                                    std::to_string(bytesPerTexel) + "-byte texels");
    }
    const VkDeviceSize frameBytes = VkDeviceSize{width} * height * bytesPerTexel * views;
    for (uint32_t i = 0; i < slots; ++i) {
        buffers_.emplace_back(context, vk::BufferInfo{frameBytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, vk::HostAccess::Upload, {}},
                              "camera_staging#" + std::to_string(i));
    }
}

graph::BufferRef CameraStagingRing::import(graph::GraphBuilder& graph) {
    graph::ImportDesc staging;
    staging.bufferUsage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
    const graph::BufferRef ref = graph.importBuffer("camera_staging", buffers_[0].size(), staging);
    importId_ = ref.id;
    return ref;
}

void CameraStagingRing::write(uint32_t slot, const uint8_t* pixels, size_t rowBytes, uint32_t view) {
    if (slot >= buffers_.size()) {
        throw std::invalid_argument("camera staging ring: slot " + std::to_string(slot) + " out of range (" +
                                    std::to_string(buffers_.size()) + " slots)");
    }
    if (view >= views_) {
        throw std::invalid_argument("camera staging ring: view " + std::to_string(view) + " out of range (" +
                                    std::to_string(views_) + " views)");
    }
    if (pixels == nullptr) throw std::invalid_argument("camera staging ring: the camera frame has no pixels");
    const size_t sourceRow = size_t{width_} * bytesPerPixel(layout_);
    if (rowBytes < sourceRow) {
        throw std::invalid_argument("camera staging ring: " + std::string(layoutName(layout_)) + " rows of " +
                                    std::to_string(rowBytes) + " bytes are shorter than a " + std::to_string(width_) +
                                    "-pixel row (" + std::to_string(sourceRow) + " bytes)");
    }
    const size_t targetRow = size_t{width_} * bytesPerTexel_;
    auto* target = static_cast<uint8_t*>(buffers_[slot].mapped()) + view * targetRow * height_;
    const bool widen = targetRow != sourceRow;
    for (uint32_t y = 0; y < height_; ++y) {
        const uint8_t* in = pixels + y * rowBytes;
        uint8_t* out = target + y * targetRow;
        if (widen) {
            widenRow(in, out, width_);
        } else {
            std::memcpy(out, in, targetRow);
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
