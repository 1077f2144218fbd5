#include "engine/vk/memory.h"

#include "engine/vk/debug.h"

#include <atomic>
#include <utility>

namespace phantom::vk {
namespace {

std::atomic<VkDeviceSize> gLiveBytes{0};
std::atomic<uint32_t> gLiveAllocations{0};

}  // namespace

uint32_t findMemoryType(const VkPhysicalDeviceMemoryProperties& memory, uint32_t typeBits,
                        VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred) {
    for (VkMemoryPropertyFlags want : {required | preferred, required}) {
        for (uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
            if ((typeBits & (1u << i)) && (memory.memoryTypes[i].propertyFlags & want) == want) return i;
        }
    }
    throw Error("no memory type with properties " + std::to_string(required) + " among type bits " +
                    std::to_string(typeBits),
                VK_ERROR_OUT_OF_DEVICE_MEMORY);
}

DeviceMemory::DeviceMemory(const Context& context, VkDeviceSize size, uint32_t typeIndex,
                           const std::string& name, VkImage dedicatedImage, VkBuffer dedicatedBuffer)
    : device_(context.device()), size_(size) {
    VkMemoryDedicatedAllocateInfo dedicated{VK_STRUCTURE_TYPE_MEMORY_DEDICATED_ALLOCATE_INFO};
    dedicated.image = dedicatedImage;
    dedicated.buffer = dedicatedBuffer;
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = size;
    info.memoryTypeIndex = typeIndex;
    if (dedicatedImage || dedicatedBuffer) info.pNext = &dedicated;
    check(vkAllocateMemory(device_, &info, nullptr, &memory_),
          ("vkAllocateMemory of " + std::to_string(size) + " bytes for '" + name + "'").c_str());
    setName(context, VK_OBJECT_TYPE_DEVICE_MEMORY, memory_, name);
    gLiveBytes += size;
    ++gLiveAllocations;
    if (context.memoryProperties().memoryTypes[typeIndex].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) {
        PHANTOM_VK(vkMapMemory(device_, memory_, 0, VK_WHOLE_SIZE, 0, &mapped_));
    }
}

DeviceMemory::~DeviceMemory() { release(); }

DeviceMemory& DeviceMemory::operator=(DeviceMemory&& other) noexcept {
    if (this != &other) {
        release();
        device_ = std::exchange(other.device_, VK_NULL_HANDLE);
        memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
        size_ = std::exchange(other.size_, 0);
        mapped_ = std::exchange(other.mapped_, nullptr);
    }
    return *this;
}

void DeviceMemory::release() {
    if (!memory_) return;
    vkFreeMemory(device_, memory_, nullptr);  // unmaps implicitly
    gLiveBytes -= size_;
    --gLiveAllocations;
    memory_ = VK_NULL_HANDLE;
}

VkDeviceSize DeviceMemory::liveBytes() { return gLiveBytes.load(); }
uint32_t DeviceMemory::liveAllocations() { return gLiveAllocations.load(); }

}  // namespace phantom::vk
