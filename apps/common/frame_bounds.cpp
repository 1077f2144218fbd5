#include "apps/common/frame_bounds.h"

#include <algorithm>
#include <stdexcept>

namespace phantom::apps {
namespace {

std::string sizeText(uint64_t width, uint64_t height, uint32_t views) {
    return std::to_string(width) + "x" + std::to_string(height) + (views > 1 ? " x " + std::to_string(views) + " views" : "");
}

std::string mib(uint64_t bytes) { return std::to_string((bytes + (1 << 20) - 1) >> 20) + " MiB"; }

}  // namespace

void checkFramePixels(const std::string& what, uint64_t width, uint64_t height, uint32_t views) {
    if (width * height * views > kMaxFramePixels) {
        throw std::invalid_argument(what + ": a frame of " + sizeText(width, height, views) + " is " +
                                    std::to_string(width * height * views) + " pixels, more than the " +
                                    std::to_string(kMaxFramePixels) + " (4096x4096) phantom-hmd renders");
    }
}

void checkFrameFitsDevice(const vk::Context& context, const std::string& what, uint32_t width, uint32_t height,
                          uint32_t views, uint32_t framesInFlight) {
    const uint32_t maxSide = context.properties().limits.maxImageDimension2D;
    if (width > maxSide || height > maxSide) {
        throw std::invalid_argument(what + ": a frame of " + sizeText(width, height, views) + " has a side past " +
                                    context.deviceName() + "'s maxImageDimension2D of " + std::to_string(maxSide));
    }
    const VkPhysicalDeviceMemoryProperties& memory = context.memoryProperties();
    VkDeviceSize heap = 0;
    for (uint32_t i = 0; i < memory.memoryHeapCount; ++i) {
        if (memory.memoryHeaps[i].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT) heap = std::max(heap, memory.memoryHeaps[i].size);
    }
    const uint64_t needed = kDeviceBytesPerPixel * width * height * views * framesInFlight;
    if (heap > 0 && needed > heap) {
        throw std::invalid_argument(what + ": a frame of " + sizeText(width, height, views) + " with " +
                                    std::to_string(framesInFlight) + " frames in flight needs about " + mib(needed) +
                                    " of device memory (" + std::to_string(kDeviceBytesPerPixel) + " bytes a pixel), more than " +
                                    context.deviceName() + "'s largest device-local heap of " + mib(heap));
    }
}

}  // namespace phantom::apps
