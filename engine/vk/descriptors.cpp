#include "engine/vk/descriptors.h"

#include "engine/vk/debug.h"

#include <stdexcept>
#include <utility>

namespace phantom::vk {
namespace {

// Sized for a frame of the lit demo (about 50 binds of one to four descriptors) in one pool; a
// busier frame adds pools, which stay for the next frames.
constexpr uint32_t kSetsPerPool = 128;
constexpr uint32_t kDescriptorsPerTypePerPool = 256;
constexpr VkDescriptorType kPoolTypes[] = {
    VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,        VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
    VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,         VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE,
    VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_SAMPLER,
};

}  // namespace

VkDescriptorSetLayoutCreateFlags descriptorSetLayoutFlags(const Context& context) {
    return context.descriptorBinding() == DescriptorBinding::Push ? VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR
                                                                  : 0;
}

void bindDescriptors(const Context& context, VkCommandBuffer cmd, VkPipelineBindPoint bindPoint,
                     VkPipelineLayout layout, VkDescriptorSetLayout setLayout,
                     std::span<VkWriteDescriptorSet> writes) {
    if (context.descriptorBinding() == DescriptorBinding::Push) {
        context.cmdPushDescriptorSet(cmd, bindPoint, layout, 0, static_cast<uint32_t>(writes.size()), writes.data());
        return;
    }
    DescriptorArena* arena = context.descriptorArena(cmd);
    if (!arena) {
        throw std::logic_error("descriptors bound into a command buffer with no descriptor arena attached (this device "
                               "binds through " + context.describeDescriptorBinding() +
                               "); record through the frame graph or submitOnce, or attach a ScopedDescriptorArena");
    }
    const VkDescriptorSet set = arena->allocate(setLayout);
    for (VkWriteDescriptorSet& write : writes) write.dstSet = set;
    vkUpdateDescriptorSets(context.device(), static_cast<uint32_t>(writes.size()), writes.data(), 0, nullptr);
    vkCmdBindDescriptorSets(cmd, bindPoint, layout, 0, 1, &set, 0, nullptr);
}

DescriptorArena::DescriptorArena(const Context& context, std::string name)
    : context_(context), name_(std::move(name)) {}

DescriptorArena::~DescriptorArena() {
    for (VkDescriptorPool pool : pools_) vkDestroyDescriptorPool(context_.device(), pool, nullptr);
}

void DescriptorArena::addPool() {
    std::vector<VkDescriptorPoolSize> sizes;
    for (VkDescriptorType type : kPoolTypes) sizes.push_back({type, kDescriptorsPerTypePerPool});
    VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    info.maxSets = kSetsPerPool;
    info.poolSizeCount = static_cast<uint32_t>(sizes.size());
    info.pPoolSizes = sizes.data();
    VkDescriptorPool pool = VK_NULL_HANDLE;
    PHANTOM_VK(vkCreateDescriptorPool(context_.device(), &info, nullptr, &pool));
    setName(context_, VK_OBJECT_TYPE_DESCRIPTOR_POOL, pool, name_ + "." + std::to_string(pools_.size()));
    pools_.push_back(pool);
}

VkDescriptorSet DescriptorArena::allocate(VkDescriptorSetLayout layout) {
    VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    info.descriptorSetCount = 1;
    info.pSetLayouts = &layout;
    VkDescriptorSet set = VK_NULL_HANDLE;
    while (true) {
        // Counted here: some drivers (lavapipe) allocate past maxSets rather than fail.
        if (current_ < pools_.size() && setsInCurrent_ == kSetsPerPool) nextPool();
        const bool fresh = current_ == pools_.size();
        if (fresh) addPool();
        info.descriptorPool = pools_[current_];
        const VkResult result = vkAllocateDescriptorSets(context_.device(), &info, &set);
        if (result == VK_SUCCESS) break;
        const bool full = result == VK_ERROR_OUT_OF_POOL_MEMORY || result == VK_ERROR_FRAGMENTED_POOL;
        // A new pool that cannot hold the set never will: the layout needs more than a pool has.
        if (!full || fresh) check(result, ("vkAllocateDescriptorSets from " + name_).c_str());
        nextPool();
    }
    ++setsInCurrent_;
    ++setsSinceReset_;
    return set;
}

void DescriptorArena::reset() {
    for (VkDescriptorPool pool : pools_) PHANTOM_VK(vkResetDescriptorPool(context_.device(), pool, 0));
    current_ = 0;
    setsInCurrent_ = 0;
    setsSinceReset_ = 0;
}

void DescriptorArena::nextPool() {
    ++current_;
    setsInCurrent_ = 0;
}

ScopedDescriptorArena::ScopedDescriptorArena(const Context& context, VkCommandBuffer cmd, DescriptorArena& arena)
    : context_(context), cmd_(cmd) {
    context_.attachDescriptorArena(cmd_, &arena);
}

ScopedDescriptorArena::~ScopedDescriptorArena() { context_.attachDescriptorArena(cmd_, nullptr); }

}  // namespace phantom::vk
