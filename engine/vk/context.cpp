#include "engine/vk/context.h"

#include "engine/vk/debug.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace phantom::vk {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL onDebugMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                              VkDebugUtilsMessageTypeFlagsEXT,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    const char* level = severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT     ? "error"
                        : severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT ? "warning"
                                                                                       : "info";
    std::string text = std::string("validation ") + level + ": " + (data->pMessage ? data->pMessage : "");
    static_cast<Context*>(user)->recordMessage(text);
    return VK_FALSE;
}

VkDebugUtilsMessengerCreateInfoEXT messengerInfo(Context* context) {
    VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                           VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    info.pfnUserCallback = onDebugMessage;
    info.pUserData = context;
    return info;
}

bool hasInstanceExtension(const char* name) {
    uint32_t count = 0;
    vkEnumerateInstanceExtensionProperties(nullptr, &count, nullptr);
    std::vector<VkExtensionProperties> extensions(count);
    vkEnumerateInstanceExtensionProperties(nullptr, &count, extensions.data());
    return std::any_of(extensions.begin(), extensions.end(),
                       [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
}

bool hasLayer(const char* name) {
    uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    return std::any_of(layers.begin(), layers.end(),
                       [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

int typeRank(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
        default: return 4;
    }
}

std::string lower(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
    return text;
}

std::vector<VkPhysicalDevice> enumeratePhysicalDevices(VkInstance instance) {
    uint32_t count = 0;
    PHANTOM_VK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
    std::vector<VkPhysicalDevice> devices(count);
    PHANTOM_VK(vkEnumeratePhysicalDevices(instance, &count, devices.data()));
    return devices;
}

}  // namespace

bool validationRequestedByEnvironment() {
    const char* value = std::getenv("PHANTOM_VALIDATE");
    return value && *value && std::strcmp(value, "0") != 0;
}

bool pushDescriptorsDisabledByEnvironment() {
    const char* value = std::getenv("PHANTOM_NO_PUSH_DESCRIPTORS");
    return value && *value && std::strcmp(value, "0") != 0;
}

Context::Context(const ContextOptions& options) : validate_(options.validate), echoMessages_(options.echoMessages) {
    createInstance(options);
    choosePhysicalDevice(options.device);
    createDevice(options.pushDescriptors && !pushDescriptorsDisabledByEnvironment());
}

Context::~Context() {
    if (device_) vkDestroyDevice(device_, nullptr);
    if (messenger_) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        destroy(instance_, messenger_, nullptr);
    }
    if (instance_) vkDestroyInstance(instance_, nullptr);
}

void Context::recordMessage(const std::string& message) {
    if (echoMessages_) std::fprintf(stderr, "%s\n", message.c_str());
    std::lock_guard lock(messagesMutex_);
    messages_.push_back(message);
    ++messageCount_;
}

std::vector<std::string> Context::validationMessages() const {
    std::lock_guard lock(messagesMutex_);
    return messages_;
}

std::string Context::describeDescriptorBinding() const {
    if (descriptorBinding_ == DescriptorBinding::Push) return "push descriptors";
    return hasPushDescriptors_ ? "descriptor sets (push descriptors turned off)"
                               : "descriptor sets (the device lacks " VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME ")";
}

DescriptorArena* Context::descriptorArena(VkCommandBuffer cmd) const {
    std::lock_guard lock(arenasMutex_);
    auto found = arenas_.find(cmd);
    return found == arenas_.end() ? nullptr : found->second;
}

void Context::attachDescriptorArena(VkCommandBuffer cmd, DescriptorArena* arena) const {
    std::lock_guard lock(arenasMutex_);
    if (arena) {
        arenas_[cmd] = arena;
    } else {
        arenas_.erase(cmd);
    }
}

void Context::createInstance(const ContextOptions& options) {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = options.applicationName.c_str();
    app.pEngineName = "phantom";
    app.apiVersion = VK_API_VERSION_1_3;

    std::vector<const char*> layers;
    std::vector<const char*> extensions;
    debugUtils_ = hasInstanceExtension(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    if (debugUtils_) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    if (validate_) {
        if (!hasLayer(kValidationLayer)) {
            throw Error("validation was requested but the layer VK_LAYER_KHRONOS_validation is not installed "
                        "(Debian package vulkan-validationlayers)",
                        VK_ERROR_LAYER_NOT_PRESENT);
        }
        if (!debugUtils_) {
            throw Error("validation was requested but VK_EXT_debug_utils is missing", VK_ERROR_EXTENSION_NOT_PRESENT);
        }
        layers.push_back(kValidationLayer);
    }

    VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = enables;
    VkDebugUtilsMessengerCreateInfoEXT messenger = messengerInfo(this);
    features.pNext = &messenger;  // also catches messages from vkCreateInstance itself

    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    info.enabledLayerCount = static_cast<uint32_t>(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    if (validate_) info.pNext = &features;
    PHANTOM_VK(vkCreateInstance(&info, nullptr, &instance_));

    if (validate_) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
        PHANTOM_VK(create(instance_, &messenger, nullptr, &messenger_));
    }
}

std::vector<PhysicalDeviceInfo> Context::listDevices() {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.apiVersion = VK_API_VERSION_1_3;
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    VkInstance instance = VK_NULL_HANDLE;
    PHANTOM_VK(vkCreateInstance(&info, nullptr, &instance));
    std::vector<PhysicalDeviceInfo> result;
    std::vector<VkPhysicalDevice> devices = enumeratePhysicalDevices(instance);
    for (uint32_t i = 0; i < devices.size(); ++i) {
        VkPhysicalDeviceProperties props;
        vkGetPhysicalDeviceProperties(devices[i], &props);
        result.push_back({i, props.deviceName, props.deviceType, props.apiVersion});
    }
    vkDestroyInstance(instance, nullptr);
    return result;
}

void Context::choosePhysicalDevice(const std::string& selector) {
    std::vector<VkPhysicalDevice> devices = enumeratePhysicalDevices(instance_);
    if (devices.empty()) throw Error("no Vulkan device found (is mesa-vulkan-drivers installed?)", VK_ERROR_INITIALIZATION_FAILED);
    std::vector<VkPhysicalDeviceProperties> props(devices.size());
    for (size_t i = 0; i < devices.size(); ++i) vkGetPhysicalDeviceProperties(devices[i], &props[i]);

    size_t chosen = devices.size();
    if (!selector.empty()) {
        const bool isIndex = std::all_of(selector.begin(), selector.end(), [](unsigned char c) { return std::isdigit(c); });
        for (size_t i = 0; i < devices.size() && chosen == devices.size(); ++i) {
            if (isIndex ? std::to_string(i) == selector
                        : lower(props[i].deviceName).find(lower(selector)) != std::string::npos) {
                chosen = i;
            }
        }
        if (chosen == devices.size()) {
            std::string names;
            for (size_t i = 0; i < devices.size(); ++i) names += " [" + std::to_string(i) + "] " + props[i].deviceName;
            throw Error("--device '" + selector + "' matches no Vulkan device; there are:" + names,
                        VK_ERROR_INITIALIZATION_FAILED);
        }
    } else {
        chosen = 0;
        for (size_t i = 1; i < devices.size(); ++i) {
            if (typeRank(props[i].deviceType) < typeRank(props[chosen].deviceType)) chosen = i;
        }
    }
    physical_ = devices[chosen];
    properties_ = props[chosen];
    if (properties_.apiVersion < VK_API_VERSION_1_3) {
        throw Error(std::string("device '") + properties_.deviceName + "' supports Vulkan " +
                        std::to_string(VK_API_VERSION_MAJOR(properties_.apiVersion)) + "." +
                        std::to_string(VK_API_VERSION_MINOR(properties_.apiVersion)) + ", phantom needs 1.3",
                    VK_ERROR_INCOMPATIBLE_DRIVER);
    }
    vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);
    uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &count, families.data());
    for (const VkQueueFamilyProperties& f : families) {
        families_.push_back({f.queueFlags, f.queueCount, f.timestampValidBits});
    }
}

void Context::createDevice(bool allowPushDescriptors) {
    VkPhysicalDeviceVulkan11Features has11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
    VkPhysicalDeviceVulkan12Features has12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    VkPhysicalDeviceVulkan13Features has13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 has{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    has.pNext = &has11;
    has11.pNext = &has12;
    has12.pNext = &has13;
    vkGetPhysicalDeviceFeatures2(physical_, &has);

    std::string missing;
    auto need = [&](VkBool32 supported, const char* name) {
        if (!supported) missing += std::string(missing.empty() ? "" : ", ") + name;
    };
    need(has11.multiview, "multiview");
    need(has12.timelineSemaphore, "timelineSemaphore");
    need(has12.hostQueryReset, "hostQueryReset");
    need(has13.synchronization2, "synchronization2");
    need(has13.dynamicRendering, "dynamicRendering");
    need(has13.maintenance4, "maintenance4");  // SPIR-V 1.6 compute shaders declare LocalSizeId

    uint32_t extensionCount = 0;
    vkEnumerateDeviceExtensionProperties(physical_, nullptr, &extensionCount, nullptr);
    std::vector<VkExtensionProperties> extensions(extensionCount);
    vkEnumerateDeviceExtensionProperties(physical_, nullptr, &extensionCount, extensions.data());
    hasPushDescriptors_ = std::any_of(extensions.begin(), extensions.end(), [](const VkExtensionProperties& e) {
        return std::strcmp(e.extensionName, VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME) == 0;
    });
    descriptorBinding_ = hasPushDescriptors_ && allowPushDescriptors ? DescriptorBinding::Push : DescriptorBinding::Sets;
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 driverProperties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver, {}};
    vkGetPhysicalDeviceProperties2(physical_, &driverProperties);
    multiviewOneViewAtATime_ = driver.driverID == VK_DRIVER_ID_MESA_LLVMPIPE;
    if (!missing.empty()) {
        throw Error(std::string("device '") + properties_.deviceName + "' lacks what phantom needs: " + missing,
                    VK_ERROR_FEATURE_NOT_PRESENT);
    }

    VkPhysicalDeviceVulkan11Features use11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
    VkPhysicalDeviceVulkan12Features use12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    VkPhysicalDeviceVulkan13Features use13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 use{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    use.pNext = &use11;
    use11.pNext = &use12;
    use12.pNext = &use13;
    use11.multiview = VK_TRUE;
    use12.timelineSemaphore = VK_TRUE;
    use12.hostQueryReset = VK_TRUE;
    use13.synchronization2 = VK_TRUE;
    use13.dynamicRendering = VK_TRUE;
    use13.maintenance4 = VK_TRUE;
    use.features.depthClamp = has.features.depthClamp;
    use.features.fillModeNonSolid = has.features.fillModeNonSolid;

    // Two queues where a family has them: the async-compute lane uses the second graphics queue on
    // devices without a compute-only family.
    const float priorities[2] = {1.0f, 1.0f};
    std::vector<VkDeviceQueueCreateInfo> queueInfos;
    for (uint32_t f = 0; f < families_.size(); ++f) {
        VkDeviceQueueCreateInfo q{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
        q.queueFamilyIndex = f;
        q.queueCount = std::min(families_[f].queueCount, 2u);
        q.pQueuePriorities = priorities;
        queueInfos.push_back(q);
    }
    std::vector<const char*> deviceExtensions;
    if (descriptorBinding_ == DescriptorBinding::Push) deviceExtensions.push_back(VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME);
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.pNext = &use;
    info.queueCreateInfoCount = static_cast<uint32_t>(queueInfos.size());
    info.pQueueCreateInfos = queueInfos.data();
    info.enabledExtensionCount = static_cast<uint32_t>(deviceExtensions.size());
    info.ppEnabledExtensionNames = deviceExtensions.data();
    PHANTOM_VK(vkCreateDevice(physical_, &info, nullptr, &device_));

    queues_.resize(families_.size());
    for (const VkDeviceQueueCreateInfo& q : queueInfos) {
        for (uint32_t i = 0; i < q.queueCount; ++i) {
            VkQueue queue = VK_NULL_HANDLE;
            vkGetDeviceQueue(device_, q.queueFamilyIndex, i, &queue);
            queues_[q.queueFamilyIndex].push_back(queue);
        }
    }
    if (descriptorBinding_ == DescriptorBinding::Push) {
        cmdPushDescriptorSet = reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(
            vkGetDeviceProcAddr(device_, "vkCmdPushDescriptorSetKHR"));
    }
    if (debugUtils_) {
        setObjectName = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
            vkGetInstanceProcAddr(instance_, "vkSetDebugUtilsObjectNameEXT"));
        cmdBeginLabel = reinterpret_cast<PFN_vkCmdBeginDebugUtilsLabelEXT>(
            vkGetInstanceProcAddr(instance_, "vkCmdBeginDebugUtilsLabelEXT"));
        cmdEndLabel = reinterpret_cast<PFN_vkCmdEndDebugUtilsLabelEXT>(
            vkGetInstanceProcAddr(instance_, "vkCmdEndDebugUtilsLabelEXT"));
    }
    setName(*this, VK_OBJECT_TYPE_DEVICE, device_, "phantom.device");
    for (uint32_t f = 0; f < queues_.size(); ++f) {
        for (uint32_t i = 0; i < queues_[f].size(); ++i) {
            setName(*this, VK_OBJECT_TYPE_QUEUE, queues_[f][i], "queue.family" + std::to_string(f) + "." + std::to_string(i));
        }
    }
}

VkQueue Context::queue(uint32_t family, uint32_t index) const {
    const std::vector<VkQueue>& queues = queues_.at(family);
    return queues[index % queues.size()];
}

}  // namespace phantom::vk
