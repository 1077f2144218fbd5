// One shadow-casting light's stencil count (after ShadowVolumeStencilPass drew its volumes) resolved
// into that light's own bit of the frame's shadow mask (issue 9, point 4): a full-screen draw
// inside the light's scissor, stencil test "count == 0", adds the light's bit where the pixel is
// lit. A pass of its own: drawing the volumes with the mask bound as a colour attachment (writes
// masked off) made lavapipe's volume fill half again as slow.
//
// The mask is RGBA16F with additive blending, which every device must support for that format (no
// logicOp, no storage image, no optional feature): each channel holds 11 lights as the sum of
// distinct powers of two below 2^11, and each light adds its power at most once per pixel, so every
// sum is an integer below 2048 that half floats hold exactly. Slot s (0-based) is bit s % 11 of
// channel s / 11; the shading pass reads uint(channel). Outside the scissor the bit stays 0, which
// is right: the light's range window is exactly 0 there.
//   reads:  the stencil (depth-stencil read only)
//   writes: the mask (loaded; blended)
//   records: one full-screen draw
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"
#include "passes/shadow_volume_choice.h"

#include <string>

namespace phantom::passes {

class ShadowMaskBitsPass {
public:
    static constexpr VkFormat kMaskFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
    static constexpr uint32_t kBitsPerChannel = 11;
    static constexpr uint32_t kSlots = 4 * kBitsPerChannel;

    // `viewMask`: multiview (passes/multiview.h) over per-view attachments; 0 for one view.
    ShadowMaskBitsPass(const vk::Context& context, VkFormat depthStencilFormat, uint32_t viewMask = 0);

    // Throws std::invalid_argument when `slot` is not below kSlots.
    graph::ImageRef add(graph::GraphBuilder& graph, const std::string& name, graph::ImageRef depthStencil,
                           graph::ImageRef mask, const PixelRect& scissor, uint32_t slot);

private:
    vk::PipelineLayout layout_;
    vk::Pipeline resolve_;
};

}  // namespace phantom::passes
