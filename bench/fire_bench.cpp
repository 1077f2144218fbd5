// The virtual fire's speed/accuracy table: for N = 4096 and 65536 particles and K = 1, 4, 16, 64,
// 256 and N groups, the GPU time of the simulation plus the grouping (executor per-pass timestamps,
// median over the measured frames after warm-up, two frames in flight; particles a transient, lights
// an imported device-local buffer per slot), and the error of the floor's irradiance under the K lights against all N particles
// as lights (K = N, the reference): relative RMS over a 24 x 24 grid under the fire, computed on the
// CPU in double from the read-back particles and lights of one more frame.
// Prints markdown.  Usage: phantom_fire_bench [--device NAME_OR_INDEX]   (PHANTOM_VALIDATE=1: under validation)
#include "bench/gpu_bench_main.h"
#include "bench/median.h"
#include "engine/graph/execute.h"
#include "engine/reference/fire_reference.h"
#include "passes/fire_groups.h"
#include "passes/fire_particles.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

using phantom::bench::median;

using namespace phantom;
using namespace phantom::graph;

constexpr int kWarmupFrames = 3;
constexpr int kMeasuredFrames = 20;
constexpr uint32_t kFramesInFlight = 2;
constexpr double kFrameSeconds = 1.0 / 60.0;

passes::FireParams benchFire(uint32_t particles) {
    passes::FireParams fire;
    fire.emitterPosition = {0.0f, 0.5f, 0.0f};
    fire.particleCount = particles;
    fire.seed = 2026;
    return fire;
}

struct Timing {
    double simulationMs = 0, groupingMs = 0;
};

Timing measureTime(vk::Context& context, const passes::FireParams& fire, uint32_t groups) {
    passes::FireParticlesPass particlesPass(context);
    passes::FireGroupsPass groupsPass(context);
    // The lights stay in device memory, as a lighting pass would read them; one buffer per slot.
    std::vector<vk::Buffer> lightBuffers;
    for (uint32_t slot = 0; slot < kFramesInFlight; ++slot) {
        lightBuffers.emplace_back(context,
                                  vk::BufferInfo{passes::FireGroupsPass::bufferBytes(groups), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                                 vk::HostAccess::None, {}},
                                  "fire_lights#" + std::to_string(slot));
    }
    ImportDesc lightsImport;
    lightsImport.bufferUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    GraphBuilder graph;
    const BufferRef lights = graph.importBuffer("fire_lights", lightBuffers[0].size(), lightsImport);
    const BufferRef particles = particlesPass.add(
        graph, graph.createBuffer("fire_particles", passes::FireParticlesPass::bufferBytes(fire.particleCount)), fire);
    graph.markOutput(groupsPass.add(graph, particles, lights, fire, groups));
    Executor executor(context, kFramesInFlight);
    executor.setGraph(graph.take());
    std::vector<FrameTiming> timings;
    for (int f = 0; f < kWarmupFrames + kMeasuredFrames; ++f) {
        particlesPass.setTime(f * kFrameSeconds);
        const uint32_t slot = executor.beginFrame();
        executor.bindBuffer(lights.id, lightBuffers[slot].handle());
        executor.submitFrame();
        for (FrameTiming& t : executor.takeTimings()) timings.push_back(std::move(t));
    }
    executor.finish();
    for (FrameTiming& t : executor.takeTimings()) timings.push_back(std::move(t));
    std::vector<double> simulation, grouping;
    const auto& compiledPasses = executor.compiled().passes;
    for (const FrameTiming& t : timings) {
        if (t.frameIndex < kWarmupFrames) continue;
        double s = 0, g = 0;
        for (size_t i = 0; i < compiledPasses.size(); ++i) {
            if (!t.passGpuMs[i]) continue;
            (compiledPasses[i].name.starts_with("fire_particles") ? s : g) += *t.passGpuMs[i];
        }
        simulation.push_back(s), grouping.push_back(g);
    }
    return {median(simulation), median(grouping)};
}

struct Readback {
    std::vector<reference::FireParticle> particles;
    std::vector<reference::PointLight> lights;
};

Readback readBack(vk::Context& context, const passes::FireParams& fire, uint32_t groups, double seconds) {
    passes::FireParticlesPass particlesPass(context);
    passes::FireGroupsPass groupsPass(context);
    particlesPass.setTime(seconds);
    const auto hostBuffer = [&](VkDeviceSize bytes, const char* name) {
        return vk::Buffer(context, {bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::HostAccess::Readback, {}}, name);
    };
    vk::Buffer particleBuffer = hostBuffer(passes::FireParticlesPass::bufferBytes(fire.particleCount), "fire_particles");
    vk::Buffer lightBuffer = hostBuffer(passes::FireGroupsPass::bufferBytes(groups), "fire_lights");
    ImportDesc import;
    import.bufferUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    import.final = ExternalState{VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
    GraphBuilder graph;
    const BufferRef particlesImport = graph.importBuffer("fire_particles", particleBuffer.size(), import);
    const BufferRef lightsImport = graph.importBuffer("fire_lights", lightBuffer.size(), import);
    const BufferRef particles = particlesPass.add(graph, particlesImport, fire);
    graph.markOutput(particles);
    graph.markOutput(groupsPass.add(graph, particles, lightsImport, fire, groups));
    Executor executor(context, kFramesInFlight);
    executor.setGraph(graph.take());
    executor.beginFrame();
    executor.bindBuffer(particlesImport.id, particleBuffer.handle());
    executor.bindBuffer(lightsImport.id, lightBuffer.handle());
    executor.submitFrame();
    executor.finish();

    Readback result;
    std::vector<passes::GpuParticle> gpuParticles(fire.particleCount);
    std::memcpy(gpuParticles.data(), particleBuffer.mapped(), particleBuffer.size());
    for (const passes::GpuParticle& p : gpuParticles) {
        result.particles.push_back({glm::dvec3(p.position), p.position.w, glm::dvec3(p.intensity), 0});
    }
    std::vector<passes::GpuLight> gpuLights(groups);
    std::memcpy(gpuLights.data(), lightBuffer.mapped(), lightBuffer.size());
    for (const passes::GpuLight& l : gpuLights) result.lights.push_back({glm::dvec3(l.position), glm::dvec3(l.color), l.color.w});
    return result;
}

void table(vk::Context& context, uint32_t particles) {
    const passes::FireParams fire = benchFire(particles);
    const double seconds = (kWarmupFrames + kMeasuredFrames) * kFrameSeconds;
    const std::vector<glm::dvec3> floor =
        reference::planePoints({-0.8, 0.0, -0.8}, {1.6, 0.0, 0.0}, {0.0, 0.0, 1.6}, 24, 24);
    const glm::dvec3 up(0.0, 1.0, 0.0);
    std::printf("\n## N = %u particles\n\n| K | simulation ms | grouping ms | total GPU ms | floor irradiance error "
                "(relative RMS against K = N) |\n|---|---|---|---|---|\n",
                particles);
    std::vector<glm::dvec3> reference;
    for (uint32_t groups : {particles, 1u, 4u, 16u, 64u, 256u}) {
        const Readback frame = readBack(context, fire, groups, seconds);
        if (groups == particles) {
            reference = reference::pointLightIrradiance(
                reference::fireGroupLights(frame.particles, particles, glm::dvec3(fire.emitterPosition)), floor, up);
        }
        const double error = reference::relativeRmsError(reference::pointLightIrradiance(frame.lights, floor, up), reference);
        const Timing t = measureTime(context, fire, groups);
        std::printf("| %s | %.4f | %.4f | %.4f | %.2e |\n", groups == particles ? "N (reference)" : std::to_string(groups).c_str(),
                    t.simulationMs, t.groupingMs, t.simulationMs + t.groupingMs, error);
        std::fflush(stdout);
    }
}

}  // namespace

int main(int argc, char** argv) {
    return phantom::bench::runGpuBench(argc, argv, "phantom_fire_bench", [](vk::Context& context) {
        std::printf("# Virtual fire: groups K against error against time\n\nDevice: %s. Simulation: fire_particles; "
                    "grouping: fire_group_partial + fire_group_reduce (K = N: fire_particle_lights). Median of %d frames "
                    "(%d in flight) after %d warm-up frames, executor per-pass timestamps. Error: the irradiance of a "
                    "1.6 m floor (24 x 24 points) under the fire, K group lights against every particle a light, "
                    "CPU double from the GPU's particles and lights.\n",
                    context.deviceName().c_str(), kMeasuredFrames, kFramesInFlight, kWarmupFrames);
        for (uint32_t particles : {4096u, 65536u}) table(context, particles);
    });
}
