// Stencil shadow volumes, step 3 of the paper's virtual-shadow sequence (ARCHITECTURE §2): the
// volumes of one light counted into the stencil of the scene depth buffer, depth tested against
// the scene, depth and colour never written, both faces in one draw with wrapping counters.
//   z-pass: front faces +1, back faces -1 where the depth test passes (the volumes in front of the
//           surface); right while no volume reaches the visible near plane.
//   z-fail (Carmack's reverse): back faces +1, front faces -1 where it fails (the volumes behind
//           the surface); always right with capped volumes, and the far cap at w = 0 survives
//           because the projection's far plane is at infinity (depth clamp too, where supported).
// A non-zero count is shadow. The light's scissor keeps the fill inside the screen rectangle of its range.
//   reads:  each volume's vertices (vertex buffer) and draw command (indirect buffer)
//   writes: the stencil of the depth-stencil image (depth read only); cleared first when asked
//   records: one vkCmdDrawIndirect per volume
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"
#include "passes/shadow_silhouette.h"
#include "passes/shadow_volume_choice.h"

#include <glm/glm.hpp>

#include <span>
#include <string>

namespace phantom::passes {

class ShadowVolumeStencilPass {
public:
    // `viewMask`: multiview (passes/multiview.h) over per-view attachments; 0 for one view.
    ShadowVolumeStencilPass(const vk::Context& context, VkFormat depthStencilFormat, uint32_t viewMask = 0);

    // `cameraState` (passes/camera_state.h): the view's clip-from-world (infinite far plane), the
    // same the scene depth was drawn with; nothing drawn while virtual content is hidden. An empty
    // scissor draws nothing.
    graph::ImageRef add(graph::GraphBuilder& graph, const std::string& name, graph::ImageRef depthStencil,
                           std::span<const ShadowVolume> volumes, graph::BufferRef cameraState, StencilMode mode,
                           const PixelRect& scissor, bool clearStencil);

    bool depthClamped() const { return depthClamp_; }

private:
    bool depthClamp_ = false;
    vk::PipelineLayout layout_;
    vk::Pipeline zPass_;
    vk::Pipeline zFail_;
};

}  // namespace phantom::passes
