// Small passes the conformance cases build their graphs from.
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"

#include <glm/glm.hpp>

namespace phantom::conformance {

constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;

// Draws three vec4 vertices from a buffer, flat white on a cleared black target.
class FlatTrianglePass {
public:
    explicit FlatTrianglePass(const vk::Context& context);
    graph::ImageRef add(graph::GraphBuilder& graph, graph::BufferRef vertices, graph::ImageRef target);

private:
    vk::PipelineLayout layout_;
    vk::Pipeline pipeline_;
};

// Fills an RGBA8_UINT storage image with fill_pattern.comp's pattern for `seed`.
class FillPatternPass {
public:
    explicit FillPatternPass(const vk::Context& context);
    graph::ImageRef add(graph::GraphBuilder& graph, const std::string& name, graph::ImageRef target,
                           uint32_t seed);

private:
    vk::PipelineLayout layout_;
    vk::Pipeline pipeline_;
};

// The pattern fill_pattern.comp writes, computed on the CPU.
std::array<uint8_t, 4> expectedPattern(uint32_t x, uint32_t y, uint32_t seed);

}  // namespace phantom::conformance
