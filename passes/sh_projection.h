// Live light probes: a lat-long probe image projected onto SH on the async-compute lane, in two
// passes (per-workgroup partial sums, then their sum); engine/sh's CPU projection is the
// reference. A probe that did not change is not projected again: each frame slot's coefficient
// buffer remembers the probe version it holds, and both passes record nothing while it is current.
//   sh_project_partial  reads: the probe (sampled in compute)      writes: sh_partials (transient)
//   sh_project_reduce   reads: sh_partials                         writes: the coefficients (import,
//                                                                  vec4 per coefficient)
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"
#include "engine/vk/resources.h"

#include <cstdint>
#include <vector>

namespace phantom::passes {

class ShProjectionPass {
public:
    static constexpr uint32_t kMaxBands = 8;

    ShProjectionPass(const vk::Context& context, uint32_t framesInFlight);
    graph::BufferRef add(graph::GraphBuilder& graph, graph::ImageRef probe, graph::BufferRef coefficients,
                           uint32_t width, uint32_t height, uint32_t bands);
    // Call when the probe image's content changed (before the frame that uses it).
    void probeChanged() { ++probeVersion_; }
    // How many projections were recorded: one per slot per probe version at most.
    uint64_t projections() const { return projections_; }

private:
    vk::Sampler sampler_;
    vk::PipelineLayout partialLayout_;
    vk::Pipeline partial_;
    vk::PipelineLayout reduceLayout_;
    vk::Pipeline reduce_;
    uint64_t probeVersion_ = 1;
    std::vector<uint64_t> slotVersion_;
    bool projectingThisFrame_ = false;
    uint64_t projections_ = 0;
};

}  // namespace phantom::passes
