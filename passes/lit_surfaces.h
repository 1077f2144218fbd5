// Phantoms and virtual objects drawn once per frame for the lighting (issue 9, point 4): the depth
// the shadow volumes are tested against, and per pixel what the shading pass needs of the nearest
// surface. Objects are drawn after the phantoms with less-or-equal, so an object wins a depth tie.
//   writes: depth-stencil (cleared to the far plane, stencil 0), and colour attachments, cleared:
//           position (RGBA32F: world xyz, w the kind: 0 nothing, 1 phantom, 2 + k virtual object
//           k), normal (RGBA16F: unit world normal, 0 when undefined), the shadow mask (cleared to
//           0: no light's bit set). The objects' albedos reach the shading pass by index, not per pixel.
//   reads:  the meshes, the camera state (the view's clip-from-world; nothing drawn while virtual
//           content is hidden)
//   records: one draw per phantom, then one per object
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"
#include "passes/lit_mesh.h"

#include <vector>

namespace phantom::passes {

struct LitSurfaceImages {
    graph::ImageRef depthStencil;
    graph::ImageRef position;
    graph::ImageRef normal;
    graph::ImageRef shadowMask;
};

class LitSurfacesPass {
public:
    static constexpr VkFormat kPositionFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
    static constexpr VkFormat kNormalFormat = VK_FORMAT_R16G16B16A16_SFLOAT;

    // `viewMask`: multiview (passes/multiview.h) over per-view attachments; 0 for one view.
    LitSurfacesPass(const vk::Context& context, VkFormat depthStencilFormat, VkFormat shadowMaskFormat, uint32_t viewMask = 0);

    LitSurfaceImages add(graph::GraphBuilder& graph, const LitSurfaceImages& images, const std::vector<LitMesh>& phantoms,
                         const std::vector<LitMesh>& objects, graph::BufferRef cameraState);

private:
    vk::PipelineLayout layout_;
    vk::Pipeline pipeline_;
};

}  // namespace phantom::passes
