// The frame sizes phantom-hmd accepts, checked before anything is allocated: a frame too large for
// the device would otherwise end in a raw VK_ERROR_OUT_OF_DEVICE_MEMORY or a crash in the driver.
#pragma once

#include "engine/vk/context.h"

#include <cstdint>
#include <string>

namespace phantom::apps {

// At most 4096x4096 pixels a frame, all views together: an HMD's eyes or a 4K camera fit easily.
constexpr uint64_t kMaxFramePixels = uint64_t{1} << 24;
// Device memory a frame takes per pixel and frame in flight, with margin: on lavapipe the stats'
// device_bytes grew by 48 bytes a pixel for the demo and 88 for a lit scene between 320x240 and
// 1280x960 at 2 frames in flight, i.e. 24 and 44 per frame in flight.
constexpr uint64_t kDeviceBytesPerPixel = 64;

// Throws std::invalid_argument naming `what` when the frame has more than kMaxFramePixels.
void checkFramePixels(const std::string& what, uint64_t width, uint64_t height, uint32_t views);
// Throws std::invalid_argument naming `what` when a side passes the device's maxImageDimension2D,
// or the frame's estimated memory (kDeviceBytesPerPixel x pixels x frames in flight) its largest
// device-local heap.
void checkFrameFitsDevice(const vk::Context& context, const std::string& what, uint32_t width, uint32_t height,
                          uint32_t views, uint32_t framesInFlight);

}  // namespace phantom::apps
