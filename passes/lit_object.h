// Virtual objects lit by the virtual lights, with each light's stencil shadows (virtual-on-virtual,
// and real-on-virtual when the phantoms' volumes are in the stencil too):
//   C = baseColour x (ambient + sum_i lightIrradiance_i x visibility_i)
// The ambient draw writes the objects' depth over the phantoms' (less-or-equal, so phantoms in
// front hide them) and albedo x ambient with alpha 1; each light then adds albedo x irradiance
// where the object is the nearest surface and that light's stencil count is 0. Base colour only:
// scene::Mesh has no texture coordinates.
//   ambient: reads the light records; writes depth-stencil (loaded) and the object colour (cleared)
//   light:   reads depth and stencil, the light records; adds into the object colour (RGBA16F)
//   records: one draw per object, per call
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"
#include "passes/lit_mesh.h"

#include <string>
#include <vector>

namespace phantom::passes {

class LitObjectPass {
public:
    LitObjectPass(const vk::Context& context, VkFormat colorFormat, VkFormat depthStencilFormat);

    // `ambient`: the irradiance every object gets unshadowed, divided by pi (a constant, or a probe's
    // SH irradiance / pi at the objects).
    ColorDepth addAmbient(graph::GraphBuilder& graph, graph::ResourceRef depthStencil, graph::ResourceRef objectColor,
                          graph::ResourceRef lights, const std::vector<LitMesh>& objects,
                          const glm::mat4& clipFromWorld, const glm::vec3& ambient);

    graph::ResourceRef addLight(graph::GraphBuilder& graph, const std::string& name, graph::ResourceRef depthStencil,
                                graph::ResourceRef objectColor, graph::ResourceRef lights, uint32_t lightIndex,
                                const std::vector<LitMesh>& objects, const glm::mat4& clipFromWorld);

private:
    vk::PipelineLayout layout_;
    vk::Pipeline ambient_;
    vk::Pipeline light_;
};

}  // namespace phantom::passes
