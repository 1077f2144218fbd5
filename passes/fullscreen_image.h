// One image drawn over a whole colour target by a full-screen draw. Two of the frame's steps
// are this: the real world behind everything (the camera image, which its sRGB view decodes to
// linear as it is sampled, into the linear frame, or straight into the output when nothing is
// drawn over it) and the output encode (the linear frame into the sRGB output, which the hardware
// encodes on store, so no 8-bit step sits inside the lighting math).
//   reads:  the source image (sampled in fragment, same size as the target)
//   writes: the target (colour attachment; its earlier content is not read)
//   records: one full-screen draw (passes/fullscreen_draw.h)
// With a view mask (stereo) the source and target have a layer per view and each view draws its own.
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"
#include "engine/vk/resources.h"

#include <string>

namespace phantom::passes {

class FullscreenImagePass {
public:
    FullscreenImagePass(const vk::Context& context, VkFormat targetFormat, uint32_t viewMask, const std::string& name);
    graph::ImageRef add(graph::GraphBuilder& graph, graph::ImageRef source, graph::ImageRef target);

private:
    std::string name_;
    vk::Sampler sampler_;
    vk::PipelineLayout layout_;
    vk::Pipeline pipeline_;
};

}  // namespace phantom::passes
