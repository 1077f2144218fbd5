#include "passes/fire_groups.h"

#include "engine/graph/execute.h"

#include <string>

namespace phantom::passes {

using namespace phantom::graph;

namespace {

constexpr uint32_t kParticlesPerChunk = 256;  // fire_group_partial.comp's workgroup
constexpr uint32_t kThreadsPerGroup = 64;     // fire_particle_lights.comp's workgroup

struct PartialPush {
    uint32_t count, groups;
};
struct ReducePush {
    glm::vec4 emitter;
    uint32_t chunks, groups;
};
struct ParticleLightsPush {
    uint32_t count;
    float range;
};

vk::PipelineLayout twoBufferLayout(const vk::Context& context, uint32_t pushBytes, const std::string& name) {
    return vk::PipelineLayout(context,
                              {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                               {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}},
                              pushBytes, VK_SHADER_STAGE_COMPUTE_BIT, name);
}

void bindTwoBuffers(PassContext& ctx, const vk::PipelineLayout& layout, const vk::Pipeline& pipeline, BufferRef source,
                    BufferRef target) {
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.handle());
    vk::DescriptorPush()
        .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(source))
        .buffer(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(target))
        .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout);
}

}  // namespace

FireGroupsPass::FireGroupsPass(const vk::Context& context)
    : partialLayout_(twoBufferLayout(context, sizeof(PartialPush), "fire_group_partial.layout")),
      partial_(context, partialLayout_, "fire_group_partial.comp", "fire_group_partial"),
      reduceLayout_(twoBufferLayout(context, sizeof(ReducePush), "fire_group_reduce.layout")),
      reduce_(context, reduceLayout_, "fire_group_reduce.comp", "fire_group_reduce"),
      particleLightsLayout_(twoBufferLayout(context, sizeof(ParticleLightsPush), "fire_particle_lights.layout")),
      particleLights_(context, particleLightsLayout_, "fire_particle_lights.comp", "fire_particle_lights") {}

BufferRef FireGroupsPass::add(GraphBuilder& graph, BufferRef particles, BufferRef lights, const FireParams& fire,
                                uint32_t groups, float range) {
    checkFireParams(fire);
    const uint32_t count = fire.particleCount;
    checkFireGroups(groups, count);
    if (groups < count && groups > kMaxGroups) {
        throw std::invalid_argument("fire: group count K = " + std::to_string(groups) + " is above " +
                                    std::to_string(kMaxGroups) + " and below the particle count N = " +
                                    std::to_string(count) + " (use K <= " + std::to_string(kMaxGroups) + " or K = N)");
    }
    if (!(range >= 0.0f) || !std::isfinite(range)) {
        throw std::invalid_argument("fire: light range " + std::to_string(range) + " m (must be finite and >= 0)");
    }

    // Passes and their transients are named after the lights they make: one graph may hold several fires.
    const std::string target = graph.decl().resources.at(lights.id).name;
    if (groups == count) {
        graph.addPass("fire_particle_lights:" + target, QueueClass::Compute, true, [&](PassBuilder& pass) {
            pass.read(particles, Access::StorageReadCompute);
            lights = pass.write(lights, Access::StorageWriteCompute);
            return [this, source = particles, target = lights, count, range](PassContext& ctx) {
                bindTwoBuffers(ctx, particleLightsLayout_, particleLights_, source, target);
                const ParticleLightsPush push{count, range};
                vkCmdPushConstants(ctx.cmd, particleLightsLayout_.handle(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push),
                                   &push);
                vkCmdDispatch(ctx.cmd, (count + kThreadsPerGroup - 1) / kThreadsPerGroup, 1, 1);
            };
        });
        return lights;
    }

    const uint32_t chunks = (count + kParticlesPerChunk - 1) / kParticlesPerChunk;
    BufferRef partials;
    graph.addPass("fire_group_partial:" + target, QueueClass::Compute, true, [&](PassBuilder& pass) {
        pass.read(particles, Access::StorageReadCompute);
        partials = pass.write(pass.createBuffer("fire_group_partials:" + target, VkDeviceSize{chunks} * groups * 2 * sizeof(glm::vec4)),
                              Access::StorageWriteCompute);
        return [this, source = particles, target = partials, count, groups, chunks](PassContext& ctx) {
            bindTwoBuffers(ctx, partialLayout_, partial_, source, target);
            const PartialPush push{count, groups};
            vkCmdPushConstants(ctx.cmd, partialLayout_.handle(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
            vkCmdDispatch(ctx.cmd, chunks, 1, 1);
        };
    });
    graph.addPass("fire_group_reduce:" + target, QueueClass::Compute, true, [&](PassBuilder& pass) {
        pass.read(partials, Access::StorageReadCompute);
        lights = pass.write(lights, Access::StorageWriteCompute);
        return [this, source = partials, target = lights, emitter = glm::vec4(fire.emitterPosition, range), groups,
                chunks](PassContext& ctx) {
            bindTwoBuffers(ctx, reduceLayout_, reduce_, source, target);
            const ReducePush push{emitter, chunks, groups};
            vkCmdPushConstants(ctx.cmd, reduceLayout_.handle(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
            vkCmdDispatch(ctx.cmd, groups, 1, 1);
        };
    });
    return lights;
}

}  // namespace phantom::passes
