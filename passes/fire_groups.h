// Virtual fire, step 2 (ARCHITECTURE §2 "Virtual fire"): particles grouped by remaining life into
// K groups (group = floor(remaining * K), in single precision), each group one point light at its
// intensity-weighted mean position with the group's summed intensity (type Point, the range given).
// The reduction has a fixed order, no float atomics, so one seed gives bit-identical lights. An
// empty group is a zero-intensity light at the emitter. K = N is the reference: every particle its
// own light. On the async-compute lane; the lights feed lighting passes later in the same frame.
// Passes and the transient are named after the lights buffer LIGHTS, so one graph may hold several fires.
//   K < N:  fire_group_partial:LIGHTS    reads: particles   writes: fire_group_partials:LIGHTS
//                                        (transient, ceil(N / 256) x K x 32 bytes)
//           fire_group_reduce:LIGHTS     reads: partials    writes: lights (K GpuLight records)
//   K = N:  fire_particle_lights:LIGHTS  reads: particles   writes: lights (N GpuLight records)
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"
#include "passes/fire_params.h"
#include "passes/light_types.h"

namespace phantom::passes {

class FireGroupsPass {
public:
    // The largest K below N; the partial sums grow with N x K.
    static constexpr uint32_t kMaxGroups = 4096;

    explicit FireGroupsPass(const vk::Context& context);

    static VkDeviceSize bufferBytes(uint32_t groups) { return VkDeviceSize{groups} * sizeof(GpuLight); }

    // Writes the K lights of `fire`'s particles into `lights` (at least bufferBytes(K)). `range`:
    // the lights' range in metres (0: unbounded). Throws std::invalid_argument for K = 0, K > N,
    // kMaxGroups < K < N, or a bad fire.
    graph::BufferRef add(graph::GraphBuilder& graph, graph::BufferRef particles, graph::BufferRef lights,
                           const FireParams& fire, uint32_t groups, float range = 0.0f);

private:
    vk::PipelineLayout partialLayout_;
    vk::Pipeline partial_;
    vk::PipelineLayout reduceLayout_;
    vk::Pipeline reduce_;
    vk::PipelineLayout particleLightsLayout_;
    vk::Pipeline particleLights_;
};

}  // namespace phantom::passes
