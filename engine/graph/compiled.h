// The schedule that compile() produces: everything the executor needs, and nothing it must work out.
#pragma once

#include "engine/graph/desc.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace phantom::graph {

// Lanes are the logical queues of a frame. The async-compute and transfer lanes map onto their own
// queue families where the device has them, and onto the graphics queue otherwise: their passes are
// then still separate submissions ordered by semaphores, so the schedule has one shape everywhere.
enum class Lane : uint8_t { Graphics, AsyncCompute, Transfer };
constexpr size_t kLaneCount = 3;
std::string_view laneName(Lane lane);

struct LaneQueue {
    uint32_t family = 0;
    uint32_t queueIndex = 0;
    bool timestamps = true;
};

struct ImageBarrier {
    uint32_t resource = 0;
    VkPipelineStageFlags2 srcStages = 0;
    VkAccessFlags2 srcAccess = 0;
    VkPipelineStageFlags2 dstStages = 0;
    VkAccessFlags2 dstAccess = 0;
    VkImageLayout oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImageLayout newLayout = VK_IMAGE_LAYOUT_UNDEFINED;
};

// Buffers are synchronized with one global memory barrier per pass: buffer ranges buy nothing on
// current drivers and the global form cannot miss a resource.
struct MemoryBarrier {
    VkPipelineStageFlags2 srcStages = 0;
    VkAccessFlags2 srcAccess = 0;
    VkPipelineStageFlags2 dstStages = 0;
    VkAccessFlags2 dstAccess = 0;
    bool empty() const { return srcStages == 0 && dstStages == 0; }
};

struct Barriers {
    std::vector<ImageBarrier> images;
    MemoryBarrier memory;
    bool empty() const { return images.empty() && memory.empty(); }
};

struct CompiledPass {
    uint32_t decl = 0;  // index into GraphDecl::passes
    std::string name;
    Lane lane = Lane::Graphics;
    uint32_t batch = 0;
    Barriers before;
    Barriers after;  // export of imported resources to their declared final state
};

struct SemaphoreWait {
    Lane lane = Lane::Graphics;
    uint32_t value = 0;  // the batch number on that lane, counted from 1 within the frame
    VkPipelineStageFlags2 stages = 0;
};

// A run of consecutive passes on one lane: one submission, signalling the lane's timeline.
struct Batch {
    Lane lane = Lane::Graphics;
    uint32_t value = 0;  // this batch's number on its lane, counted from 1
    std::vector<uint32_t> passes;  // indices into CompiledGraph::passes
    std::vector<SemaphoreWait> waits;
};

enum class Sharing : uint8_t { Exclusive, Concurrent };

struct CompiledResource {
    uint32_t decl = 0;
    std::string name;
    bool transient = true;
    bool used = false;
    uint32_t firstPass = 0;  // order indices of its first and last use
    uint32_t lastPass = 0;
    uint32_t layers = 1;
    VkImageUsageFlags imageUsage = 0;
    VkBufferUsageFlags bufferUsage = 0;
    Sharing sharing = Sharing::Exclusive;
    std::vector<uint32_t> families;  // with concurrent sharing
    uint32_t heap = 0;               // transients: where the memory plan put it
    VkDeviceSize offset = 0;
    VkDeviceSize size = 0;
    std::vector<uint32_t> aliases;  // earlier transients whose memory this one reuses
};

struct Heap {
    VkDeviceSize size = 0;
    uint32_t memoryTypeBits = ~0u;
};

struct CompiledGraph {
    std::string deviceName;
    uint32_t viewCount = 1;
    std::array<LaneQueue, kLaneCount> lanes{};
    std::vector<CompiledPass> passes;    // in execution order
    std::vector<std::string> culled;     // declared passes nothing needed
    std::vector<Batch> batches;          // in submission order
    std::vector<CompiledResource> resources;  // one per declared resource
    std::vector<Heap> heaps;
    VkDeviceSize unaliasedBytes = 0;     // what the transients would take without aliasing
};

}  // namespace phantom::graph
