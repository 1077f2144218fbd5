#include "tests/graph/fake_devices.h"

namespace phantom::graph::testing {
namespace {

uint32_t bytesPerPixel(VkFormat format) {
    switch (format) {
        case VK_FORMAT_R8_UNORM: return 1;
        case VK_FORMAT_R16G16B16A16_SFLOAT:
        case VK_FORMAT_D32_SFLOAT_S8_UINT: return 8;
        default: return 4;
    }
}

void addFormats(DeviceDesc& device) {
    const VkFormatFeatureFlags2 color =
        VK_FORMAT_FEATURE_2_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_BIT |
        VK_FORMAT_FEATURE_2_TRANSFER_SRC_BIT | VK_FORMAT_FEATURE_2_TRANSFER_DST_BIT;
    device.optimalFormatFeatures[VK_FORMAT_R8G8B8A8_UNORM] = color | VK_FORMAT_FEATURE_2_STORAGE_IMAGE_BIT;
    device.optimalFormatFeatures[VK_FORMAT_R16G16B16A16_SFLOAT] = color | VK_FORMAT_FEATURE_2_STORAGE_IMAGE_BIT;
    device.optimalFormatFeatures[VK_FORMAT_R8G8B8A8_SRGB] = color;  // sRGB cannot be a storage image
    device.optimalFormatFeatures[VK_FORMAT_D32_SFLOAT_S8_UINT] =
        VK_FORMAT_FEATURE_2_DEPTH_STENCIL_ATTACHMENT_BIT | VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_BIT |
        VK_FORMAT_FEATURE_2_TRANSFER_SRC_BIT;
}

MemoryRequirements formulaRequirements(const TransientQuery& query) {
    if (query.decl->kind == ResourceKind::Buffer) return {query.decl->buffer.size, 256, 1};
    const ImageDesc& image = query.decl->image;
    return {VkDeviceSize{image.width} * image.height * query.layers * bytesPerPixel(image.format), 65536, 1};
}

}  // namespace

DeviceDesc fakeLavapipe() {
    DeviceDesc device;
    device.name = "fake-lavapipe";
    device.families = {{kQueueGraphics | kQueueCompute | kQueueTransfer, 1, 64}};
    device.maxMultiviewViewCount = 6;
    addFormats(device);
    device.memoryRequirements = formulaRequirements;
    return device;
}

DeviceDesc fakeDiscrete() {
    DeviceDesc device;
    device.name = "fake-discrete";
    device.families = {{kQueueGraphics | kQueueCompute | kQueueTransfer, 16, 64},
                       {kQueueCompute | kQueueTransfer, 8, 64},
                       {kQueueTransfer, 2, 0}};
    device.maxMultiviewViewCount = 6;
    addFormats(device);
    device.memoryRequirements = formulaRequirements;
    return device;
}

}  // namespace phantom::graph::testing
