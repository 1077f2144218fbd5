// Live light probes: a lat-long probe image projected onto SH on the async-compute lane, in two
// passes separating rows from columns as engine/sh/latlong_projection.h does (each row reduced to
// 2 bands - 1 column sums by 8 invocations; one workgroup weighs the rows and turns the result into
// the probe frame); engine/sh's CPU projection is the reference. A probe that did not change is
// not projected again: each frame slot's coefficient buffer remembers the probe version it holds,
// and both passes record nothing while it is current.
//   sh_project_partial  reads: the probe (sampled in compute)      writes: sh_rows (transient)
//   sh_project_reduce   reads: sh_rows                             writes: the coefficients (import,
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
    // Where the lat-long pixels sit (engine/sh/probe.h's LatLongPixels; docs/sh-conventions.md).
    enum class Pixels { OpenExr, Centred };

    // Which frames project after probeChanged(). EverySlot: the probe image lives across frames, so
    // each frame slot projects it once into its own coefficients. FrameOfChange: the probe image is
    // written by the frame that uses it (a live probe's unwrap, a transient), so only the next frame
    // projects, and the other slots' coefficients are left as they were (not to be read).
    enum class Refresh { EverySlot, FrameOfChange };

    ShProjectionPass(const vk::Context& context, uint32_t framesInFlight, Refresh refresh = Refresh::EverySlot);
    graph::BufferRef add(graph::GraphBuilder& graph, graph::ImageRef probe, graph::BufferRef coefficients,
                           uint32_t width, uint32_t height, uint32_t bands, Pixels pixels);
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
    Refresh refresh_;
    uint64_t probeVersion_ = 1;
    std::vector<uint64_t> slotVersion_;
    bool projectingThisFrame_ = false;
    uint64_t projections_ = 0;
};

}  // namespace phantom::passes
