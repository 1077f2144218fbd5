// Virtual fire, step 1 (ARCHITECTURE §2 "Virtual fire"): the particle system, on the async-compute
// lane. Each particle's state is a closed form of (seed, index, spawn generation, frame time), so
// the simulation carries no state from frame to frame: the particle buffer is an ordinary
// per-frame resource (a transient, or an import to read back), with no cross-frame dependency for
// the executor to order, and a seed fixes every frame (docs/fire.md).
//   fire_particles:PARTICLES (named after the buffer it writes)
//                    reads: nothing      writes: particles (N GpuParticle records)
//   records: one dispatch of fire_particles.comp, N threads
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"
#include "passes/fire_params.h"

namespace phantom::passes {

class FireParticlesPass {
public:
    explicit FireParticlesPass(const vk::Context& context);

    static VkDeviceSize bufferBytes(uint32_t particleCount) { return VkDeviceSize{particleCount} * sizeof(GpuParticle); }

    // Writes the particles of `fire` into `particles` (at least bufferBytes(N)) every frame, at
    // the time last given to setTime. Throws std::invalid_argument for bad parameters.
    graph::BufferRef add(graph::GraphBuilder& graph, graph::BufferRef particles, const FireParams& fire);
    // The frame time in seconds (>= 0) the next recorded frames simulate.
    void setTime(double seconds);

private:
    vk::PipelineLayout layout_;
    vk::Pipeline pipeline_;
    double time_ = 0.0;
};

}  // namespace phantom::passes
