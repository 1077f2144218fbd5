// The one shading pass of the mixed-reality lighting (issue 9, point 4; docs/lights.md): a
// full-screen draw that, per pixel, lights the surface lit_surfaces left with every light of
// the view's culled list (shadow-casting ones through their bit of the shadow mask) and writes the
// composite: brighten or darken/restore for the real pixels, the lit virtual objects over them. An
// unshadowed light costs a loop iteration, not a pass.
//   light list: a small pass writes the objects' albedos and the list (vkCmdUpdateBuffer) into a
//               buffer of the graph
//   gather:     a compute pass copies the listed lights, in list order with their mask slots, into
//               a uniform buffer (at most kMaxLights), which the shading loop reads at its counter
//   shading:    reads the camera image D (sampled: any format that samples to linear values), the
//               surface position, normal and the shadow mask (texel for pixel), the light
//               records and the list; writes the frame (colour attachment, not read), and S and the
//               object colour when asked (intermediates, for the conformance checks)
//   records: one full-screen draw
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"
#include "engine/vk/resources.h"
#include "passes/light_list.h"
#include "passes/lit_surfaces.h"
#include "passes/real_composite.h"

#include <glm/glm.hpp>

#include <optional>
#include <vector>

namespace phantom::passes {

struct ShadedObject {
    glm::vec3 albedo{1.0f};
    bool environmentInCamera = false;  // LitMesh::environmentInCamera
};

struct LightShadingInputs {
    graph::ImageRef cameraLinear;
    LitSurfaceImages surfaces;  // depth unused
    graph::BufferRef lights;  // storage buffer of GpuLight
    graph::BufferRef cameraState;  // passes/camera_state.h: while virtual content is hidden, the frame is D
    std::vector<ShadingLight> list;
    size_t listCapacity = 0;  // the list buffer's entries (at least the list's): fixed, so culling keeps the graph's structure
    glm::vec3 objectAmbient{0.0f};  // for the objects without their environment in the camera image
    std::vector<ShadedObject> objects;  // by the object index lit_surfaces stored
    RealCompositeMode mode;
};

struct LightShadingOutputs {
    graph::ImageRef frame;
    std::optional<graph::ImageRef> phantomLight;  // RGBA16F S before the clamp, alpha 1 on phantoms
    std::optional<graph::ImageRef> objectColor;   // RGBA16F, alpha 1 on virtual objects
};

class LightShadingPass {
public:
    static constexpr VkFormat kIntermediateFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
    static constexpr size_t kMaxLights = 256;  // light_shading.glsl: 16 KiB, the uniform range every device allows

    // `viewMask`: multiview (passes/multiview.h) over per-view attachments; 0 for one view.
    LightShadingPass(const vk::Context& context, VkFormat frameFormat, uint32_t viewMask = 0);

    // `intermediates`: also write S and the object colour into new images of the frame's size.
    // Throws std::invalid_argument when the list may hold more than kMaxLights lights.
    LightShadingOutputs add(graph::GraphBuilder& graph, const LightShadingInputs& inputs, graph::ImageRef frame,
                            bool intermediates);

private:
    vk::Sampler sampler_;
    vk::PipelineLayout layout_;
    vk::Pipeline frameOnly_;
    vk::Pipeline withIntermediates_;
    vk::PipelineLayout gatherLayout_;
    vk::Pipeline gather_;
};

}  // namespace phantom::passes
