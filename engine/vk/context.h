// The Vulkan instance, the chosen physical device, the logical device and its queues.
//
// Validation (--validate or PHANTOM_VALIDATE=1) loads the Khronos layer with synchronization
// validation on; every message it sends is recorded and counts as an error.
#pragma once

#include "engine/vk/check.h"

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

namespace phantom::vk {

struct ContextOptions {
    bool validate = false;
    std::string device;  // name substring or index; empty: discrete, else integrated, else any
    std::string applicationName = "phantom";
    bool echoMessages = true;  // print each validation message to stderr as it arrives
    // false: bind through descriptor sets even where the device has VK_KHR_push_descriptor, so the
    // set path is tested on every device. PHANTOM_NO_PUSH_DESCRIPTORS=1 does the same.
    bool pushDescriptors = true;
};

// True when PHANTOM_VALIDATE is set to something other than 0 or empty.
bool validationRequestedByEnvironment();
// True when PHANTOM_NO_PUSH_DESCRIPTORS is set to something other than 0 or empty.
bool pushDescriptorsDisabledByEnvironment();

// How descriptors are bound on a context (engine/vk/descriptors.h acts on it).
enum class DescriptorBinding { Push, Sets };

class DescriptorArena;

struct QueueFamily {
    VkQueueFlags flags = 0;
    uint32_t queueCount = 0;
    uint32_t timestampValidBits = 0;
};

struct PhysicalDeviceInfo {
    uint32_t index = 0;
    std::string name;
    VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
    uint32_t apiVersion = 0;
};

class Context {
public:
    explicit Context(const ContextOptions& options);
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    static std::vector<PhysicalDeviceInfo> listDevices();

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physicalDevice() const { return physical_; }
    VkDevice device() const { return device_; }
    const VkPhysicalDeviceProperties& properties() const { return properties_; }
    const VkPhysicalDeviceMemoryProperties& memoryProperties() const { return memory_; }
    const std::vector<QueueFamily>& queueFamilies() const { return families_; }
    std::string deviceName() const { return properties_.deviceName; }
    bool validating() const { return validate_; }
    DescriptorBinding descriptorBinding() const { return descriptorBinding_; }
    bool hasPushDescriptorExtension() const { return hasPushDescriptors_; }
    // Lavapipe (Mesa 22.3, Debian 12's) mixes the views of one multiview draw: a primitive it has to
    // clip in a later view lands in the first view's layer, or nowhere. On this driver a multiview
    // rendering pass is recorded one view at a time (a one-bit view mask each; graph::Executor), and
    // each multiview pipeline has a variant per view (Pipeline::handle).
    bool multiviewOneViewAtATime() const { return multiviewOneViewAtATime_; }
    // "push descriptors", or "descriptor sets" and why.
    std::string describeDescriptorBinding() const;

    // The arena descriptor sets recorded into `cmd` come from; nullptr when none is attached.
    // Attached and detached by ScopedDescriptorArena (descriptors.h), from any thread.
    DescriptorArena* descriptorArena(VkCommandBuffer cmd) const;
    void attachDescriptorArena(VkCommandBuffer cmd, DescriptorArena* arena) const;

    // A queue created for (family, index); index wraps to the queues the family has.
    VkQueue queue(uint32_t family, uint32_t index) const;

    // Validation messages received so far (each also printed to stderr).
    size_t validationMessageCount() const { return messageCount_.load(); }
    std::vector<std::string> validationMessages() const;

    // Extension entry points, loaded once.
    PFN_vkCmdPushDescriptorSetKHR cmdPushDescriptorSet = nullptr;
    PFN_vkSetDebugUtilsObjectNameEXT setObjectName = nullptr;
    PFN_vkCmdBeginDebugUtilsLabelEXT cmdBeginLabel = nullptr;
    PFN_vkCmdEndDebugUtilsLabelEXT cmdEndLabel = nullptr;

    void recordMessage(const std::string& message);

private:
    void createInstance(const ContextOptions& options);
    void choosePhysicalDevice(const std::string& selector);
    void createDevice(bool allowPushDescriptors);

    bool validate_ = false;
    bool hasPushDescriptors_ = false;
    bool multiviewOneViewAtATime_ = false;
    DescriptorBinding descriptorBinding_ = DescriptorBinding::Sets;
    bool echoMessages_ = true;
    bool debugUtils_ = false;
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties_{};
    VkPhysicalDeviceMemoryProperties memory_{};
    std::vector<QueueFamily> families_;
    std::vector<std::vector<VkQueue>> queues_;
    std::atomic<size_t> messageCount_{0};
    mutable std::mutex messagesMutex_;
    std::vector<std::string> messages_;
    mutable std::mutex arenasMutex_;
    mutable std::unordered_map<VkCommandBuffer, DescriptorArena*> arenas_;
};

}  // namespace phantom::vk
