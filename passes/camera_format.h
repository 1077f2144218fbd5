// Which 8-bit sRGB image a camera frame is uploaded into, so that sampling it yields linear float:
// the hardware decodes sRGB per texel before filtering, and the image view's component mapping
// puts the channels in RGBA order. The host never reorders channels; at most it widens 3-byte
// pixels to 4 (alpha 255) when the device cannot sample a 3-byte format.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <vector>

namespace phantom::vk {
class Context;
}

namespace phantom::passes {

enum class PixelLayout { RGBA8, BGR8 };  // BGR8: OpenCV's CV_8UC3 order

struct CameraImageFormat {
    VkFormat format = VK_FORMAT_UNDEFINED;  // an _SRGB format: the copy moves the bytes as they are
    VkComponentMapping components{};        // of the sampled view: image channels to R, G, B, A
    uint32_t bytesPerTexel = 4;             // 3: rows are copied as they are; 4: 3-byte rows gain an alpha byte
    const char* name = "";
};

// The formats `layout` can be uploaded into, best first: a 3-byte format before a 4-byte one (no
// widening), the layout's own channel order before a swizzled view.
std::vector<CameraImageFormat> cameraImageFormats(PixelLayout layout);
// The first of cameraImageFormats(layout) for which `samples` (a device's answer: sampled with
// linear filtering and a transfer destination, optimal tiling) is true. Throws std::runtime_error
// when there is none.
CameraImageFormat chooseCameraImageFormat(PixelLayout layout, const std::function<bool(VkFormat)>& samples);
// chooseCameraImageFormat against the device of `context`.
CameraImageFormat chooseCameraImageFormat(PixelLayout layout, const vk::Context& context);
// Whether the device of `context` samples `format` with linear filtering and copies into it.
bool samplesCameraFormat(const vk::Context& context, VkFormat format);

}  // namespace phantom::passes
