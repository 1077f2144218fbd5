// A probe from the live camera (issue 13, point 3): a mirror ball at a known place in the tracked
// world, unwrapped from the camera image into a centred lat-long probe, on the async-compute lane
// (shaders/mirror_ball_unwrap.comp has the geometry). The pose is the frame's camera state, so the
// graph is the same whatever the pose; a frame that does not measure (every N frames, tracking
// lost) records nothing, and its lat-long image is not read (passes/sh_projection.h, FrameOfChange).
//   mirror_ball_unwrap  reads: the camera image (sampled in compute, through its sRGB view),
//                              the camera state          writes: the lat-long probe (rgba32f)
//   records: one dispatch, a thread per lat-long texel
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"
#include "engine/vk/resources.h"

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace phantom::passes {

struct MirrorBall {
    glm::dvec3 centre{0.0};  // world
    double radius = 0.0;     // metres
    glm::dmat3 worldFromProbe{1.0};  // the lat-long's frame (engine/sh/conventions.h) in the world
    double exposure = 1.0;   // radiance = decoded camera value x exposure (the ball's reflectance and
                             // the camera's exposure folded into one factor)
    double maxRimAngleDegrees = 80.0;  // between the normal and the view: beyond, the rim is not read
    uint32_t width = 128;    // the lat-long probe's size
    uint32_t height = 64;
};

class MirrorBallUnwrapPass {
public:
    static constexpr VkFormat kProbeFormat = VK_FORMAT_R32G32B32A32_SFLOAT;

    explicit MirrorBallUnwrapPass(const vk::Context& context);
    // Throws std::invalid_argument naming the bad field of `ball`. `measure`: whether this frame
    // unwraps (the lat-long image is undefined in a frame that does not).
    graph::ImageRef add(graph::GraphBuilder& graph, graph::ImageRef camera, graph::BufferRef cameraState,
                          const MirrorBall& ball, bool measure);

private:
    vk::Sampler sampler_;
    vk::PipelineLayout layout_;
    vk::Pipeline pipeline_;
};

}  // namespace phantom::passes
