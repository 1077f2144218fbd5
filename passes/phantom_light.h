// The virtual lights on the real surfaces (ARCHITECTURE §2, "Illumination of real pixels"): the
// phantoms are drawn once into the depth-stencil buffer and marked in S's alpha, then once per light,
// depth-tested against themselves and stencil-tested against that light's shadow count, adding the
// light's irradiance at the interpolated world position and normal into S (RGBA16F, never 8-bit).
//   coverage: writes depth (cleared to the far plane, stencil to 0) and S (cleared to 0, alpha 1
//             where a phantom is nearest)
//   light:    reads depth and stencil (count 0 only) and the light records; adds into S
//   records:  one draw per phantom, per call
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"
#include "passes/lit_mesh.h"

#include <string>
#include <vector>

namespace phantom::passes {

class PhantomLightPass {
public:
    PhantomLightPass(const vk::Context& context, VkFormat lightFormat, VkFormat depthStencilFormat);

    ColorDepth addCoverage(graph::GraphBuilder& graph, graph::ResourceRef depthStencil, graph::ResourceRef phantomLight,
                           graph::ResourceRef lights, const std::vector<LitMesh>& phantoms,
                           const glm::mat4& clipFromWorld);

    graph::ResourceRef addLight(graph::GraphBuilder& graph, const std::string& name, graph::ResourceRef depthStencil,
                                graph::ResourceRef phantomLight, graph::ResourceRef lights, uint32_t lightIndex,
                                const std::vector<LitMesh>& phantoms, const glm::mat4& clipFromWorld);

private:
    vk::PipelineLayout layout_;
    vk::Pipeline coverage_;
    vk::Pipeline light_;
};

}  // namespace phantom::passes
