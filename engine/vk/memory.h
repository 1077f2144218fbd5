// The allocator the frame graph needs, in place of VMA (not available here):
//  - dedicated allocations for persistent resources (imports, staging rings, readback buffers),
//    one VkDeviceMemory each, with VkMemoryDedicatedAllocateInfo so drivers may optimise them;
//  - transient heaps, one VkDeviceMemory per heap of the compiled memory plan, into which the
//    frame graph binds transients at their planned offsets (aliasing those whose lifetimes do not
//    overlap).
// Allocation counts stay small (tens), far below maxMemoryAllocationCount, so no sub-allocation of
// persistent resources is needed yet.
#pragma once

#include "engine/vk/context.h"

#include <string>

namespace phantom::vk {

// The first memory type allowed by `typeBits` with all `required` flags, preferring those that also
// have `preferred`. Throws when none fits.
uint32_t findMemoryType(const VkPhysicalDeviceMemoryProperties& memory, uint32_t typeBits,
                        VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred = 0);

class DeviceMemory {
public:
    DeviceMemory() = default;
    DeviceMemory(const Context& context, VkDeviceSize size, uint32_t typeIndex, const std::string& name,
                 VkImage dedicatedImage = VK_NULL_HANDLE, VkBuffer dedicatedBuffer = VK_NULL_HANDLE);
    ~DeviceMemory();
    DeviceMemory(DeviceMemory&& other) noexcept { *this = std::move(other); }
    DeviceMemory& operator=(DeviceMemory&& other) noexcept;

    VkDeviceMemory handle() const { return memory_; }
    VkDeviceSize size() const { return size_; }
    // Host-visible memory is mapped once for its whole life; null otherwise.
    void* mapped() const { return mapped_; }

    static VkDeviceSize liveBytes();
    static uint32_t liveAllocations();

private:
    void release();
    VkDevice device_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkDeviceSize size_ = 0;
    void* mapped_ = nullptr;
};

}  // namespace phantom::vk
