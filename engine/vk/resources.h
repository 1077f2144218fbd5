// Buffers, images with their default view, and samplers. A resource either owns a dedicated
// allocation or is bound into memory it does not own (a frame-graph transient heap).
#pragma once

#include "engine/vk/memory.h"

#include <optional>
#include <string>
#include <vector>

namespace phantom::vk {

enum class HostAccess { None, Upload, Readback };

struct BufferInfo {
    VkDeviceSize size = 0;
    VkBufferUsageFlags usage = 0;
    HostAccess host = HostAccess::None;
    std::vector<uint32_t> concurrentFamilies;  // two or more: concurrent sharing
};

class Buffer {
public:
    Buffer() = default;
    // Creates the buffer with its own dedicated allocation.
    Buffer(const Context& context, const BufferInfo& info, const std::string& name);
    // Creates the buffer bound at `offset` in memory owned elsewhere.
    Buffer(const Context& context, const BufferInfo& info, const std::string& name, VkDeviceMemory memory,
           VkDeviceSize offset);
    ~Buffer();
    Buffer(Buffer&& other) noexcept { *this = std::move(other); }
    Buffer& operator=(Buffer&& other) noexcept;

    VkBuffer handle() const { return buffer_; }
    VkDeviceSize size() const { return size_; }
    void* mapped() const { return memory_.mapped(); }

private:
    void create(const Context& context, const BufferInfo& info, const std::string& name);
    VkDevice device_ = VK_NULL_HANDLE;
    VkBuffer buffer_ = VK_NULL_HANDLE;
    VkDeviceSize size_ = 0;
    DeviceMemory memory_;
};

struct ImageInfo {
    VkFormat format = VK_FORMAT_UNDEFINED;
    uint32_t width = 0;
    uint32_t height = 0;
    uint32_t layers = 1;
    uint32_t mipLevels = 1;
    VkImageUsageFlags usage = 0;
    std::vector<uint32_t> concurrentFamilies;
};

VkImageCreateInfo imageCreateInfo(const ImageInfo& info);
VkBufferCreateInfo bufferCreateInfo(const BufferInfo& info);
VkImageAspectFlags aspectsOf(VkFormat format);

class Image {
public:
    Image() = default;
    Image(const Context& context, const ImageInfo& info, const std::string& name);
    Image(const Context& context, const ImageInfo& info, const std::string& name, VkDeviceMemory memory,
          VkDeviceSize offset);
    ~Image();
    Image(Image&& other) noexcept { *this = std::move(other); }
    Image& operator=(Image&& other) noexcept;

    VkImage handle() const { return image_; }
    VkImageView view() const { return view_; }  // all aspects, all layers
    const ImageInfo& info() const { return info_; }
    VkImageAspectFlags aspects() const { return aspectsOf(info_.format); }

private:
    void create(const Context& context, const std::string& name);
    void createView(const Context& context, const std::string& name);
    VkDevice device_ = VK_NULL_HANDLE;
    VkImage image_ = VK_NULL_HANDLE;
    VkImageView view_ = VK_NULL_HANDLE;
    ImageInfo info_;
    DeviceMemory memory_;
};

class Sampler {
public:
    Sampler() = default;
    Sampler(const Context& context, VkFilter filter, VkSamplerAddressMode address, const std::string& name);
    ~Sampler();
    Sampler(Sampler&& other) noexcept { *this = std::move(other); }
    Sampler& operator=(Sampler&& other) noexcept;
    VkSampler handle() const { return sampler_; }

private:
    VkDevice device_ = VK_NULL_HANDLE;
    VkSampler sampler_ = VK_NULL_HANDLE;
};

}  // namespace phantom::vk
