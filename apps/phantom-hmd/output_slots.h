// Where a frame ends: one sRGB output image and one host-visible readback buffer per frame in
// flight, imported into the graph and bound slot by slot (a slot is reused only after the host saw
// its last frame complete, and the imports' initial states chain each frame after the slot's
// previous one). Also the --dump-graph writer both runtimes share.
#pragma once

#include "engine/graph/builder.h"
#include "engine/graph/execute.h"
#include "engine/vk/resources.h"

#include <filesystem>
#include <vector>

namespace phantom::apps {

constexpr VkFormat kOutputFormat = VK_FORMAT_R8G8B8A8_SRGB;

class OutputSlots {
public:
    OutputSlots(const vk::Context& context, uint32_t width, uint32_t height, uint32_t views, uint32_t slots);

    // Declares "output" (the colour target, multiview when views > 1) and "readback".
    graph::ImageRef importOutput(graph::GraphBuilder& graph);
    graph::BufferRef importReadback(graph::GraphBuilder& graph);
    void bind(graph::Executor& executor, uint32_t slot) const;
    // sRGB RGBA8, view after view; valid once the slot's frame completed.
    const uint8_t* readback(uint32_t slot) const;

private:
    struct Slot {
        vk::Image output;
        vk::Buffer readback;
    };
    uint32_t width_, height_, views_;
    std::vector<Slot> slots_;
    uint32_t outputId_ = ~0u, readbackId_ = ~0u;
};

// The compiled graph as Graphviz (.dot, .gv) or text, written whole.
void writeGraphDump(const std::filesystem::path& path, const graph::Executor& executor);

}  // namespace phantom::apps
