// Execute: records and submits a compiled graph, frame after frame.
//
// Each frame slot (at least two frames in flight) owns its command pools, timestamp queries and a
// copy of every transient, bound into that slot's heaps at the planned offsets. Each lane has one
// timeline semaphore; a batch waits on other lanes' values and signals its own. A slot is reused
// only once the host has seen every lane reach the values its last frame signalled.
#pragma once

#include "engine/graph/compiled.h"
#include "engine/graph/desc.h"
#include "engine/graph/pass_context.h"
#include "engine/vk/context.h"
#include "engine/vk/resources.h"
#include "engine/vk/timestamps.h"

#include <chrono>
#include <condition_variable>
#include <array>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace phantom::graph {

struct ImportedImage {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    vk::ImageInfo info;
};

struct FrameTiming {
    uint64_t frameIndex = 0;
    std::vector<std::optional<double>> passGpuMs;  // per compiled pass; none where the lane has no timestamps
    std::chrono::steady_clock::time_point submitted;
    std::chrono::steady_clock::time_point completed;  // when a watcher thread saw the GPU finish it
};

// The device description compile() needs, read from a live Vulkan device.
DeviceDesc describeDevice(const vk::Context& context, const GraphDecl& graph);

class Executor {
public:
    Executor(vk::Context& context, uint32_t framesInFlight);
    ~Executor();
    Executor(const Executor&) = delete;
    Executor& operator=(const Executor&) = delete;

    // Compiles the graph for this device and creates every slot's transients. Throws CompileError.
    void setGraph(GraphDecl graph);
    // The next frames' graph: when it has the structure of the current one (graph/structure.h) only
    // its record functions are taken, with no recompile; otherwise it is set as by setGraph, after
    // the frames in flight complete. Returns whether it recompiled.
    bool updateGraph(GraphDecl graph);
    const CompiledGraph& compiled() const { return compiled_; }
    const GraphDecl& graph() const { return graph_; }
    uint32_t framesInFlight() const { return static_cast<uint32_t>(slots_.size()); }

    // Waits until the next frame's slot is free; returns that slot. Timings of the frame that last
    // used the slot become available from takeTimings().
    uint32_t beginFrame();
    // Imports are bound per frame (the same resource may be a different image in every slot).
    void bindImage(uint32_t resource, const ImportedImage& image);
    void bindBuffer(uint32_t resource, VkBuffer buffer);
    // Records every batch of the frame begun last, then calls `beforeSubmit` (the late latch: host
    // writes to the frame's imports made there are seen by the GPU), then submits them.
    void submitFrame(const std::function<void()>& beforeSubmit = {});
    // Waits for every submitted frame to complete.
    void finish();

    std::vector<FrameTiming> takeTimings();
    uint64_t frameIndex() const { return frameIndex_; }
    VkDeviceSize transientBytesPerSlot() const;
    // How often a graph was compiled, and frame slots (pools, command buffers, transients) created.
    uint64_t compileCount() const { return compileCount_; }
    uint64_t slotAllocations() const { return slotAllocations_; }

private:
    struct Slot;
    void createSlot(Slot& slot, uint32_t index);
    void retire(Slot& slot);
    void recordPass(Slot& slot, VkCommandBuffer cmd, uint32_t passIndex);
    void watch();

    vk::Context& context_;
    GraphDecl graph_;
    CompiledGraph compiled_;
    std::vector<std::unique_ptr<Slot>> slots_;
    std::array<VkSemaphore, kLaneCount> timelines_{};
    std::array<uint64_t, kLaneCount> laneValue_{};
    uint64_t frameIndex_ = 0;
    uint64_t compileCount_ = 0;
    uint64_t slotAllocations_ = 0;
    uint32_t currentSlot_ = 0;
    bool frameOpen_ = false;
    std::vector<FrameTiming> timings_;

    // A thread that waits for each submitted frame and stamps when it completed.
    struct Pending {
        uint64_t frameIndex;
        std::array<uint64_t, kLaneCount> values;
    };
    std::mutex watchMutex_;
    std::condition_variable watchWake_;
    std::deque<Pending> watchQueue_;
    std::map<uint64_t, std::chrono::steady_clock::time_point> completedAt_;
    bool stopWatching_ = false;
    std::thread watcher_;
};

}  // namespace phantom::graph
