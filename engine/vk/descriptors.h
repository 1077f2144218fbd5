// How a pass's descriptors reach the GPU, on any Vulkan 1.3 device.
//
// Where the device has VK_KHR_push_descriptor (and it is not turned off, see ContextOptions), set
// layouts carry the push flag and bindings are pushed while recording: no pools, no set lifetimes.
// Vulkan 1.3 leaves that extension optional (SwiftShader lacks it); there, every bind allocates a
// set from the descriptor arena attached to the command buffer being recorded, writes and binds it.
// An arena belongs to whoever knows when the GPU is done with the command buffer: a frame slot
// (reset once the executor has waited for the slot) or submitOnce (destroyed after its wait).
// This file is the only place that acts on Context::descriptorBinding().
#pragma once

#include "engine/vk/context.h"

#include <span>
#include <string>
#include <vector>

namespace phantom::vk {

// The flags every descriptor set layout is created with on this context.
VkDescriptorSetLayoutCreateFlags descriptorSetLayoutFlags(const Context& context);

// Binds `writes` (dstSet is ignored) as set 0 of `layout` in `cmd`: pushed, or through a set from
// the arena attached to `cmd`. Throws std::logic_error on the set path when `cmd` has no arena.
void bindDescriptors(const Context& context, VkCommandBuffer cmd, VkPipelineBindPoint bindPoint,
                     VkPipelineLayout layout, VkDescriptorSetLayout setLayout,
                     std::span<VkWriteDescriptorSet> writes);

// Descriptor pools that grow on demand and are all reset at once.
class DescriptorArena {
public:
    DescriptorArena(const Context& context, std::string name);
    ~DescriptorArena();
    DescriptorArena(const DescriptorArena&) = delete;
    DescriptorArena& operator=(const DescriptorArena&) = delete;

    VkDescriptorSet allocate(VkDescriptorSetLayout layout);
    // Frees every set; only once the GPU has finished every command buffer that bound one.
    void reset();

    size_t poolCount() const { return pools_.size(); }
    size_t setsSinceReset() const { return setsSinceReset_; }

private:
    void addPool();
    void nextPool();

    const Context& context_;
    std::string name_;
    std::vector<VkDescriptorPool> pools_;
    size_t current_ = 0;
    uint32_t setsInCurrent_ = 0;
    size_t setsSinceReset_ = 0;
};

// While alive, descriptor sets recorded into `cmd` come from `arena` (on the set path; on the push
// path it costs a map insert and nothing is allocated).
class ScopedDescriptorArena {
public:
    ScopedDescriptorArena(const Context& context, VkCommandBuffer cmd, DescriptorArena& arena);
    ~ScopedDescriptorArena();
    ScopedDescriptorArena(const ScopedDescriptorArena&) = delete;
    ScopedDescriptorArena& operator=(const ScopedDescriptorArena&) = delete;

private:
    const Context& context_;
    VkCommandBuffer cmd_;
};

}  // namespace phantom::vk
