#include "engine/vk/resources.h"

#include "engine/vk/debug.h"

#include <utility>

namespace phantom::vk {

VkBufferCreateInfo bufferCreateInfo(const BufferInfo& info) {
    VkBufferCreateInfo create{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    create.size = info.size;
    create.usage = info.usage;
    if (info.concurrentFamilies.size() > 1) {
        create.sharingMode = VK_SHARING_MODE_CONCURRENT;
        create.queueFamilyIndexCount = static_cast<uint32_t>(info.concurrentFamilies.size());
        create.pQueueFamilyIndices = info.concurrentFamilies.data();
    }
    return create;
}

VkImageCreateInfo imageCreateInfo(const ImageInfo& info) {
    VkImageCreateInfo create{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    create.imageType = VK_IMAGE_TYPE_2D;
    create.format = info.format;
    create.extent = {info.width, info.height, 1};
    create.mipLevels = info.mipLevels;
    create.arrayLayers = info.layers;
    create.samples = VK_SAMPLE_COUNT_1_BIT;
    create.tiling = VK_IMAGE_TILING_OPTIMAL;
    create.usage = info.usage;
    create.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    if (info.concurrentFamilies.size() > 1) {
        create.sharingMode = VK_SHARING_MODE_CONCURRENT;
        create.queueFamilyIndexCount = static_cast<uint32_t>(info.concurrentFamilies.size());
        create.pQueueFamilyIndices = info.concurrentFamilies.data();
    }
    return create;
}

VkImageAspectFlags aspectsOf(VkFormat format) {
    switch (format) {
        case VK_FORMAT_D16_UNORM:
        case VK_FORMAT_D32_SFLOAT:
        case VK_FORMAT_X8_D24_UNORM_PACK32: return VK_IMAGE_ASPECT_DEPTH_BIT;
        case VK_FORMAT_S8_UINT: return VK_IMAGE_ASPECT_STENCIL_BIT;
        case VK_FORMAT_D16_UNORM_S8_UINT:
        case VK_FORMAT_D24_UNORM_S8_UINT:
        case VK_FORMAT_D32_SFLOAT_S8_UINT: return VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
        default: return VK_IMAGE_ASPECT_COLOR_BIT;
    }
}

Buffer::Buffer(const Context& context, const BufferInfo& info, const std::string& name) {
    create(context, info, name);
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device_, buffer_, &req);
    VkMemoryPropertyFlags required = 0, preferred = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
    if (info.host == HostAccess::Upload) {
        required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
        preferred = 0;
    } else if (info.host == HostAccess::Readback) {
        required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
        preferred = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
    }
    uint32_t type = findMemoryType(context.memoryProperties(), req.memoryTypeBits, required, preferred);
    memory_ = DeviceMemory(context, req.size, type, name + ".memory", VK_NULL_HANDLE, buffer_);
    PHANTOM_VK(vkBindBufferMemory(device_, buffer_, memory_.handle(), 0));
}

Buffer::Buffer(const Context& context, const BufferInfo& info, const std::string& name, VkDeviceMemory memory,
               VkDeviceSize offset) {
    create(context, info, name);
    PHANTOM_VK(vkBindBufferMemory(device_, buffer_, memory, offset));
}

void Buffer::create(const Context& context, const BufferInfo& info, const std::string& name) {
    device_ = context.device();
    size_ = info.size;
    VkBufferCreateInfo create = bufferCreateInfo(info);
    PHANTOM_VK(vkCreateBuffer(device_, &create, nullptr, &buffer_));
    setName(context, VK_OBJECT_TYPE_BUFFER, buffer_, name);
}

Buffer::~Buffer() {
    if (buffer_) vkDestroyBuffer(device_, buffer_, nullptr);
}

Buffer& Buffer::operator=(Buffer&& other) noexcept {
    if (this != &other) {
        if (buffer_) vkDestroyBuffer(device_, buffer_, nullptr);
        device_ = std::exchange(other.device_, VK_NULL_HANDLE);
        buffer_ = std::exchange(other.buffer_, VK_NULL_HANDLE);
        size_ = std::exchange(other.size_, 0);
        memory_ = std::move(other.memory_);
    }
    return *this;
}

Image::Image(const Context& context, const ImageInfo& info, const std::string& name) : info_(info) {
    create(context, name);
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(device_, image_, &req);
    uint32_t type = findMemoryType(context.memoryProperties(), req.memoryTypeBits, 0,
                                   VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    memory_ = DeviceMemory(context, req.size, type, name + ".memory", image_, VK_NULL_HANDLE);
    PHANTOM_VK(vkBindImageMemory(device_, image_, memory_.handle(), 0));
    createView(context, name);
}

Image::Image(const Context& context, const ImageInfo& info, const std::string& name, VkDeviceMemory memory,
             VkDeviceSize offset)
    : info_(info) {
    create(context, name);
    PHANTOM_VK(vkBindImageMemory(device_, image_, memory, offset));
    createView(context, name);
}

void Image::create(const Context& context, const std::string& name) {
    device_ = context.device();
    VkImageCreateInfo create = imageCreateInfo(info_);
    PHANTOM_VK(vkCreateImage(device_, &create, nullptr, &image_));
    setName(context, VK_OBJECT_TYPE_IMAGE, image_, name);
}

void Image::createView(const Context& context, const std::string& name) {
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = image_;
    view.viewType = info_.layers > 1 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D;
    view.format = info_.format;
    view.subresourceRange = {aspects(), 0, info_.mipLevels, 0, info_.layers};
    PHANTOM_VK(vkCreateImageView(device_, &view, nullptr, &view_));
    setName(context, VK_OBJECT_TYPE_IMAGE_VIEW, view_, name + ".view");
}

Image::~Image() {
    if (view_) vkDestroyImageView(device_, view_, nullptr);
    if (image_) vkDestroyImage(device_, image_, nullptr);
}

Image& Image::operator=(Image&& other) noexcept {
    if (this != &other) {
        if (view_) vkDestroyImageView(device_, view_, nullptr);
        if (image_) vkDestroyImage(device_, image_, nullptr);
        device_ = std::exchange(other.device_, VK_NULL_HANDLE);
        image_ = std::exchange(other.image_, VK_NULL_HANDLE);
        view_ = std::exchange(other.view_, VK_NULL_HANDLE);
        info_ = other.info_;
        memory_ = std::move(other.memory_);
    }
    return *this;
}

Sampler::Sampler(const Context& context, VkFilter filter, VkSamplerAddressMode address, const std::string& name)
    : device_(context.device()) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = filter;
    info.minFilter = filter;
    info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    info.addressModeU = info.addressModeV = info.addressModeW = address;
    info.maxLod = VK_LOD_CLAMP_NONE;
    PHANTOM_VK(vkCreateSampler(device_, &info, nullptr, &sampler_));
    setName(context, VK_OBJECT_TYPE_SAMPLER, sampler_, name);
}

Sampler::~Sampler() {
    if (sampler_) vkDestroySampler(device_, sampler_, nullptr);
}

Sampler& Sampler::operator=(Sampler&& other) noexcept {
    if (this != &other) {
        if (sampler_) vkDestroySampler(device_, sampler_, nullptr);
        device_ = std::exchange(other.device_, VK_NULL_HANDLE);
        sampler_ = std::exchange(other.sampler_, VK_NULL_HANDLE);
    }
    return *this;
}

}  // namespace phantom::vk

