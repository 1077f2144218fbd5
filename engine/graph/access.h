// How a pass touches a resource, and what that means for synchronization.
//
// The graph speaks in Vulkan's own vocabulary (synchronization2 stage and access masks, image
// layouts) so that the compiled schedule is executed as is; only the headers are used here, never a
// Vulkan call, so the compiler links and runs on a machine without any Vulkan driver.
#pragma once

#include <vulkan/vulkan_core.h>

#include <cstdint>
#include <string_view>

namespace phantom::graph {

enum class Access : uint8_t {
    ColorAttachment,         // written as a colour attachment (the load op says if it is also read)
    DepthStencilAttachment,  // depth and stencil tested and written
    DepthReadStencilWrite,   // depth tested read-only, stencil written: the shadow-volume pass
    DepthRead,               // depth tested, nothing written
    SampledFragment,
    SampledVertex,
    SampledCompute,
    StorageReadCompute,
    StorageWriteCompute,
    StorageReadWriteCompute,
    StorageReadGraphics,     // storage buffer or image read in the vertex or fragment stage
    UniformGraphics,
    UniformCompute,
    VertexBuffer,
    IndexBuffer,
    IndirectBuffer,
    TransferSrc,
    TransferDst,
};

enum class QueueClass : uint8_t { Graphics, Compute, Transfer };

// What a pass needs from the queue it runs on.
enum QueueCaps : uint8_t {
    kQueueGraphics = 1,
    kQueueCompute = 2,
    kQueueTransfer = 4,
};

struct AccessInfo {
    VkPipelineStageFlags2 stages;
    VkAccessFlags2 access;
    VkImageLayout layout;   // for images; buffers ignore it
    bool writes;            // a write for hazard tracking (a layout change is handled separately)
    uint8_t queueCaps;      // every bit must be supported by the queue family
    VkImageUsageFlags imageUsage;
    VkBufferUsageFlags bufferUsage;
    bool imageAllowed;
    bool bufferAllowed;
};

const AccessInfo& accessInfo(Access access);
std::string_view accessName(Access access);
std::string_view queueClassName(QueueClass queue);

}  // namespace phantom::graph
