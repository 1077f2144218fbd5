#include "passes/mirror_ball_unwrap.h"

#include "engine/graph/execute.h"

#include <glm/vec4.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace phantom::passes {

using namespace phantom::graph;

namespace {

struct Push {  // mirror_ball_unwrap.comp's block
    glm::vec4 ball;
    glm::vec4 worldFromProbe[3];
    uint32_t width, height;
    float exposure, maxRimAngle;
};
static_assert(sizeof(Push) <= 128, "the push-constant minimum");

constexpr uint32_t kTile = 8;

void check(const MirrorBall& ball) {
    const auto fail = [](const std::string& what) { throw std::invalid_argument("mirror ball: " + what); };
    if (!std::isfinite(ball.centre.x) || !std::isfinite(ball.centre.y) || !std::isfinite(ball.centre.z)) fail("centre is not finite");
    if (!(ball.radius > 0) || !std::isfinite(ball.radius)) fail("radius " + std::to_string(ball.radius) + " (must be positive)");
    if (!(ball.exposure > 0) || !std::isfinite(ball.exposure)) fail("exposure " + std::to_string(ball.exposure) + " (must be positive)");
    if (!(ball.maxRimAngleDegrees > 0 && ball.maxRimAngleDegrees < 90)) {
        fail("rim angle " + std::to_string(ball.maxRimAngleDegrees) + " degrees (must be in (0, 90))");
    }
    if (ball.width < 2 || ball.height < 2) fail("probe size " + std::to_string(ball.width) + "x" + std::to_string(ball.height) + " (at least 2x2)");
}

}  // namespace

MirrorBallUnwrapPass::MirrorBallUnwrapPass(const vk::Context& context)
    : sampler_(context, VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, "mirror_ball_unwrap.sampler"),
      layout_(context,
              {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
               {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
               {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}},
              sizeof(Push), VK_SHADER_STAGE_COMPUTE_BIT, "mirror_ball_unwrap.layout"),
      pipeline_(context, layout_, "mirror_ball_unwrap.comp", "mirror_ball_unwrap") {}

ImageRef MirrorBallUnwrapPass::add(GraphBuilder& graph, ImageRef camera, BufferRef cameraState, const MirrorBall& ball,
                                     bool measure) {
    check(ball);
    Push push{glm::vec4(glm::vec3(ball.centre), static_cast<float>(ball.radius)),
              {},
              ball.width,
              ball.height,
              static_cast<float>(ball.exposure),
              static_cast<float>(ball.maxRimAngleDegrees * 3.14159265358979323846 / 180.0)};
    for (int c = 0; c < 3; ++c) push.worldFromProbe[c] = glm::vec4(glm::vec3(ball.worldFromProbe[c]), 0.0f);
    ImageRef probe;
    graph.addPass("mirror_ball_unwrap", QueueClass::Compute, true, [&](PassBuilder& pass) {
        pass.read(camera, Access::SampledCompute);
        pass.read(cameraState, Access::StorageReadCompute);
        probe = pass.write(pass.createImage("live_probe_latlong", {kProbeFormat, ball.width, ball.height, 1, false}),
                           Access::StorageWriteCompute);
        return [this, camera, cameraState, target = probe, push, measure](PassContext& ctx) {
            if (!measure) return;
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.handle());
            vk::DescriptorPush()
                .image(0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, ctx.view(camera), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                       sampler_.handle())
                .buffer(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(cameraState))
                .image(2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, ctx.view(target), VK_IMAGE_LAYOUT_GENERAL)
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_);
            vkCmdPushConstants(ctx.cmd, layout_.handle(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
            vkCmdDispatch(ctx.cmd, (push.width + kTile - 1) / kTile, (push.height + kTile - 1) / kTile, 1);
        };
    });
    return probe;
}

}  // namespace phantom::passes
