// A live probe's SH coefficients smoothed in time (issue 13, point 3; docs/live-probe.md): an
// exponential moving average with time constant tau frames, alpha = 1 - exp(-1 / tau) per frame,
// so a step in the measured light is within 5% of its new value ceil(tau ln 20) frames after the
// first frame that measures it. The state (the newest measurement and the average) is one buffer
// that lives across frames and is touched only by this pass, on the compute lane, so consecutive
// frames order on it by the import's state; what the frame's lighting reads is the frame's own copy.
//   sh_smoothing  reads: the frame's measured coefficients (only when `fresh`)
//                 reads and writes: the state (import)    writes: the smoothed coefficients
//                 (vec4 per coefficient)
//   records: one dispatch of 64 invocations
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"
#include "engine/vk/resources.h"

#include <cstdint>

namespace phantom::passes {

class ShSmoothingPass {
public:
    static constexpr uint32_t kMaxCoefficients = 64;
    static constexpr VkDeviceSize kStateBytes = 2 * kMaxCoefficients * 16 + 16;
    static constexpr VkDeviceSize kCoefficientBytes = kMaxCoefficients * 16;

    explicit ShSmoothingPass(const vk::Context& context);

    // 1 - exp(-1 / tau); tau <= 0 is no smoothing (alpha 1). Throws std::invalid_argument for a
    // non-finite tau.
    static double alphaFor(double timeConstantFrames);
    // Frames from the first frame that measures a step to within 5% of it: ceil(tau ln 20), 1 at least.
    static uint32_t framesToWithin5Percent(double timeConstantFrames);

    // The state buffer (kStateBytes, zeroed by its creator: no measurement yet) is imported with
    // stateImport(), one buffer for every frame slot. `fresh`: this frame's `measured` holds a new
    // measurement. Writes `smoothed` (kCoefficientBytes), the frame's own.
    static graph::ImportDesc stateImport();
    graph::BufferRef add(graph::GraphBuilder& graph, graph::BufferRef measured, graph::BufferRef state,
                           graph::BufferRef smoothed, uint32_t bands, double timeConstantFrames, bool fresh);

private:
    vk::PipelineLayout layout_;
    vk::Pipeline pipeline_;
};

}  // namespace phantom::passes
