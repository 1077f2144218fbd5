#include "passes/fire_particles.h"

#include "engine/graph/execute.h"

#include <cmath>

namespace phantom::passes {

using namespace phantom::graph;

namespace {

struct Push {  // fire_particles.comp's block
    glm::vec4 emitter;
    uint32_t livesElapsed;
    float lifeFraction, lifetime, riseSpeed, buoyancy, turbulence, power;
    uint32_t count, seed;
};

constexpr uint32_t kThreadsPerGroup = 64;

}  // namespace

FireParticlesPass::FireParticlesPass(const vk::Context& context)
    : layout_(context, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}}, sizeof(Push),
              VK_SHADER_STAGE_COMPUTE_BIT, "fire_particles.layout"),
      pipeline_(context, layout_, "fire_particles.comp", "fire_particles") {}

void FireParticlesPass::setTime(double seconds) {
    checkFireTime(seconds);
    time_ = seconds;
}

BufferRef FireParticlesPass::add(GraphBuilder& graph, BufferRef particles, const FireParams& fire) {
    checkFireParams(fire);
    graph.addPass("fire_particles:" + graph.decl().resources.at(particles.id).name, QueueClass::Compute, true, [&](PassBuilder& pass) {
        particles = pass.write(particles, Access::StorageWriteCompute);
        return [this, target = particles, fire](PassContext& ctx) {
            const double lives = time_ / fire.lifetime;
            const Push push{glm::vec4(fire.emitterPosition, fire.emitterRadius),
                            fireLivesElapsed(lives),
                            static_cast<float>(lives - std::floor(lives)),
                            fire.lifetime,
                            fire.riseSpeed,
                            fire.buoyancy,
                            fire.turbulence,
                            fire.power,
                            fire.particleCount,
                            fire.seed};
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.handle());
            vk::DescriptorPush()
                .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(target))
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_);
            vkCmdPushConstants(ctx.cmd, layout_.handle(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
            vkCmdDispatch(ctx.cmd, (fire.particleCount + kThreadsPerGroup - 1) / kThreadsPerGroup, 1, 1);
        };
    });
    return particles;
}

}  // namespace phantom::passes
