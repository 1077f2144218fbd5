// The declared frame graph as plain data, and the description of the device it is compiled for.
//
// Resources are versioned: version 0 is a resource's content when the frame starts (undefined for
// a transient, the external content for an import); a pass that writes version v produces v + 1.
// A read names the version it needs, so order comes from data flow, not from declaration order,
// and mistakes (reading a version nobody writes, two writers of one version, a cycle) are caught.
#pragma once

#include "engine/graph/access.h"

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace phantom::graph {

class PassContext;  // defined by the executor; the compiler never looks inside

enum class ResourceKind : uint8_t { Image, Buffer };

struct ImageDesc {
    VkFormat format = VK_FORMAT_UNDEFINED;
    uint32_t width = 0;
    uint32_t height = 0;
    uint32_t mipLevels = 1;
    bool perView = false;  // one array layer per view (multiview); otherwise one layer
};

struct BufferDesc {
    VkDeviceSize size = 0;
};

// The state an imported resource is in when the frame starts, or must be left in when it ends.
// The importer orders earlier work on it (host wait or same queue); the compiler chains from it.
struct ExternalState {
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE;
};

struct ImportDesc {
    ExternalState initial;
    std::optional<ExternalState> final;  // no value: left as the last pass left it
    VkImageUsageFlags imageUsage = 0;    // what the importer created it with
    VkBufferUsageFlags bufferUsage = 0;
    std::vector<uint32_t> queueFamilies;  // more than one: created with concurrent sharing
};

struct ResourceDecl {
    std::string name;
    ResourceKind kind = ResourceKind::Image;
    ImageDesc image;
    BufferDesc buffer;
    std::optional<ImportDesc> import;  // no value: transient, owned and placed by the graph
    bool output = false;               // its last version is a root for culling
};

enum class LoadOp : uint8_t { Load, Clear, DontCare };

union ClearValue {
    float color[4];
    struct {
        float depth;
        uint32_t stencil;
    } depthStencil;
};

struct ResourceUse {
    uint32_t resource = 0;
    uint32_t version = 0;  // the version read; a write produces version + 1
    Access access = Access::SampledFragment;
    LoadOp load = LoadOp::Load;  // attachments only
    ClearValue clear{};
};

struct PassDecl {
    std::string name;
    QueueClass queue = QueueClass::Graphics;
    bool async = false;        // compute or transfer on its own lane where the device has one
    bool sideEffect = false;   // never culled (writes to the host, counters, ...)
    std::vector<ResourceUse> uses;
    std::function<void(PassContext&)> record;
};

struct GraphDecl {
    std::vector<ResourceDecl> resources;
    std::vector<PassDecl> passes;
    uint32_t viewCount = 1;
};

struct QueueFamilyDesc {
    uint8_t caps = 0;  // QueueCaps bits
    uint32_t queueCount = 1;
    uint32_t timestampValidBits = 64;
};

struct MemoryRequirements {
    VkDeviceSize size = 0;
    VkDeviceSize alignment = 1;
    uint32_t memoryTypeBits = ~0u;
};

// What compile may ask about a transient before placing it: its final usage and sharing are known.
struct TransientQuery {
    const ResourceDecl* decl;
    VkImageUsageFlags imageUsage;
    VkBufferUsageFlags bufferUsage;
    uint32_t layers;
    const std::vector<uint32_t>* concurrentFamilies;  // empty: exclusive
};

struct DeviceDesc {
    std::string name;
    std::vector<QueueFamilyDesc> families;
    std::map<VkFormat, VkFormatFeatureFlags2> optimalFormatFeatures;
    uint32_t maxImageDimension2D = 16384;
    uint32_t maxMultiviewViewCount = 1;
    // Pure: the executor answers from vkGetDevice*MemoryRequirements, fake devices by formula.
    std::function<MemoryRequirements(const TransientQuery&)> memoryRequirements;
};

}  // namespace phantom::graph
