// The paper's compositing of the real pixels under virtual light (docs/lights.md): full screen, the
// linear camera image D, the phantom light S (alpha: phantom coverage) and the lit virtual objects
// (alpha: coverage) into the frame. An sRGB target encodes on store; every input is 16-bit float.
//   brighten:        C = D + D clamp(S, 0, 1) on phantoms, D elsewhere
//   darken/restore:  C = D (F + (1 - F) clamp(S, 0, 1)) on phantoms, F D elsewhere
//   virtual objects: their lit colour, over everything
//   reads:  camera_linear, S, object colour (sampled in fragment, texel for pixel)
//   writes: the frame (colour attachment; its earlier content is not read)
//   records: one full-screen triangle
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"
#include "engine/vk/resources.h"

namespace phantom::passes {

struct RealCompositeMode {
    enum class Kind { Brighten, DarkenRestore } kind = Kind::Brighten;
    float ambient = 1.0f;  // F, darken/restore only: the pre-darkening the real image is given

    // Throws std::invalid_argument when F is not in [0, 1].
    void validate() const;
};

class RealCompositePass {
public:
    RealCompositePass(const vk::Context& context, VkFormat frameFormat);
    graph::ResourceRef add(graph::GraphBuilder& graph, graph::ResourceRef cameraLinear, graph::ResourceRef phantomLight,
                           graph::ResourceRef objectColor, graph::ResourceRef frame, const RealCompositeMode& mode);

private:
    vk::Sampler sampler_;
    vk::PipelineLayout layout_;
    vk::Pipeline pipeline_;
};

}  // namespace phantom::passes
