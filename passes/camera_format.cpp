#include "passes/camera_format.h"

#include "engine/vk/context.h"

#include <stdexcept>
#include <string>

namespace phantom::passes {

namespace {

constexpr VkComponentMapping kIdentity{VK_COMPONENT_SWIZZLE_IDENTITY, VK_COMPONENT_SWIZZLE_IDENTITY,
                                       VK_COMPONENT_SWIZZLE_IDENTITY, VK_COMPONENT_SWIZZLE_IDENTITY};
// BGR bytes in an RGB-ordered format: the image's R holds blue, its B red.
constexpr VkComponentMapping kSwapRedBlue{VK_COMPONENT_SWIZZLE_B, VK_COMPONENT_SWIZZLE_G, VK_COMPONENT_SWIZZLE_R,
                                          VK_COMPONENT_SWIZZLE_IDENTITY};
// A 3-byte format has no alpha channel to map; the view reads it as 1.
constexpr VkComponentMapping kSwapRedBlueOpaque{VK_COMPONENT_SWIZZLE_B, VK_COMPONENT_SWIZZLE_G, VK_COMPONENT_SWIZZLE_R,
                                                VK_COMPONENT_SWIZZLE_ONE};

}  // namespace

std::vector<CameraImageFormat> cameraImageFormats(PixelLayout layout) {
    if (layout == PixelLayout::RGBA8) return {{VK_FORMAT_R8G8B8A8_SRGB, kIdentity, 4, "R8G8B8A8_SRGB"}};
    return {{VK_FORMAT_B8G8R8_SRGB, kIdentity, 3, "B8G8R8_SRGB"},
            {VK_FORMAT_R8G8B8_SRGB, kSwapRedBlueOpaque, 3, "R8G8B8_SRGB, red/blue swapped view"},
            {VK_FORMAT_B8G8R8A8_SRGB, kIdentity, 4, "B8G8R8A8_SRGB"},
            {VK_FORMAT_R8G8B8A8_SRGB, kSwapRedBlue, 4, "R8G8B8A8_SRGB, red/blue swapped view"}};
}

CameraImageFormat chooseCameraImageFormat(PixelLayout layout, const std::function<bool(VkFormat)>& samples) {
    for (const CameraImageFormat& candidate : cameraImageFormats(layout)) {
        if (samples(candidate.format)) return candidate;
    }
    throw std::runtime_error(std::string("camera upload: the device samples none of the 8-bit sRGB formats a ") +
                             (layout == PixelLayout::RGBA8 ? "RGBA8" : "BGR8") + " camera frame fits");
}

bool samplesCameraFormat(const vk::Context& context, VkFormat format) {
    VkFormatProperties props{};
    vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), format, &props);
    const VkFormatFeatureFlags needed = VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT |
                                        VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT |
                                        VK_FORMAT_FEATURE_TRANSFER_DST_BIT;
    return (props.optimalTilingFeatures & needed) == needed;
}

CameraImageFormat chooseCameraImageFormat(PixelLayout layout, const vk::Context& context) {
    return chooseCameraImageFormat(layout, [&](VkFormat format) { return samplesCameraFormat(context, format); });
}

}  // namespace phantom::passes
