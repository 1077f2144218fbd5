// Each object's and receiver's SH light from a live probe (issue 13, point 4), on the GPU so that
// the light follows the probe without a CPU round trip: the live coefficients (probe frame) turned
// into the object's model frame and blended with the file probes by the weights at the object's
// position (engine/sh/probe_blend.h). The host writes each frame slot's placement records (the
// rotation, the weight, the file probes' share, all in the model frame) before the frame.
//   sh_placement:NAME  reads: the live coefficients, the slot's placement record (host-written)
//                      writes: the object's lighting (vec4 per coefficient, as sh_vertex_lighting
//                      and receiver_shadow read it)
//   records: one dispatch of 64 invocations per object
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"
#include "engine/vk/resources.h"

#include <glm/vec4.hpp>

#include <array>
#include <cstdint>
#include <string>

namespace phantom::passes {

struct GpuShPlacement {  // sh_placement.comp's block
    std::array<float, 64 * 64> rotation{};  // row-major, count x count used
    std::array<glm::vec4, 64> fixedShare{};
    glm::vec4 weight{0.0f};
};

class ShPlacementPass {
public:
    static constexpr VkDeviceSize kLightingBytes = 64 * 16;

    explicit ShPlacementPass(const vk::Context& context);

    // Imports a host-written placement buffer (sizeof(GpuShPlacement)), rebound every frame.
    static graph::BufferRef importPlacement(graph::GraphBuilder& graph, const std::string& name);
    // Writes `lighting` (kLightingBytes). Throws std::invalid_argument for bands outside 1..8.
    graph::BufferRef add(graph::GraphBuilder& graph, const std::string& name, graph::BufferRef live, graph::BufferRef placement,
                           graph::BufferRef lighting, uint32_t bands);

private:
    vk::PipelineLayout layout_;
    vk::Pipeline pipeline_;
};

}  // namespace phantom::passes
