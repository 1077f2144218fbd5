#include "apps/phantom-conformance/fire_scene.h"

#include "passes/fire_groups.h"
#include "passes/fire_particles.h"

#include <cstring>
#include <memory>
#include <stdexcept>

namespace phantom::conformance {

using namespace phantom::graph;

passes::FireParams smallFire(uint32_t particles, uint32_t seed) {
    passes::FireParams fire;
    fire.emitterPosition = {0.0f, 0.5f, 0.0f};
    fire.particleCount = particles;
    fire.seed = seed;
    return fire;
}

passes::PlaneGrid floorUnderFire() {
    passes::PlaneGrid grid;
    grid.origin = {-0.8f, 0.0f, -0.8f};
    grid.axisU = {1.6f, 0.0f, 0.0f};
    grid.axisV = {0.0f, 0.0f, 1.6f};
    grid.normal = {0.0f, 1.0f, 0.0f};
    grid.width = 24;
    grid.height = 24;
    return grid;
}

double safeFireTime(const passes::FireParams& fire, double from) {
    for (double seconds = from; seconds < from + 20.0; seconds += 0.0625) {
        if (reference::fireGenerationMargin(fire, seconds) >= 1e-4) return seconds;
    }
    throw std::runtime_error("no frame time in 20 s from " + std::to_string(from) +
                             " s keeps every particle 1e-4 lives from a birth");
}

namespace {

ImportDesc storageReadback() {
    ImportDesc import;
    import.bufferUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    import.final = ExternalState{VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
    return import;
}

template <typename T>
std::vector<T> readBack(const vk::Buffer& buffer, size_t count) {
    std::vector<T> values(count);
    std::memcpy(values.data(), buffer.mapped(), count * sizeof(T));
    return values;
}

}  // namespace

FireFrame runFireFrame(vk::Context& context, const passes::FireParams& fire, double seconds,
                       const std::vector<uint32_t>& groupCounts, bool measureFloor) {
    const passes::PlaneGrid grid = floorUnderFire();
    const auto hostBuffer = [&](VkDeviceSize bytes, const std::string& name) {
        return std::make_unique<vk::Buffer>(
            context, vk::BufferInfo{bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::HostAccess::Readback, {}}, name);
    };
    const auto particleBuffer = hostBuffer(passes::FireParticlesPass::bufferBytes(fire.particleCount), "fire_particles");
    std::vector<std::unique_ptr<vk::Buffer>> lightBuffers, irradianceBuffers;

    passes::FireParticlesPass particlesPass(context);
    passes::FireGroupsPass groupsPass(context);
    passes::PlaneIrradiancePass irradiancePass(context);
    particlesPass.setTime(seconds);

    GraphBuilder graph;
    std::vector<std::pair<uint32_t, const vk::Buffer*>> bindings;
    const BufferRef particlesImport =
        graph.importBuffer("fire_particles", particleBuffer->size(), storageReadback());
    bindings.emplace_back(particlesImport.id, particleBuffer.get());
    const BufferRef particles = particlesPass.add(graph, particlesImport, fire);
    graph.markOutput(particles);
    for (uint32_t groups : groupCounts) {
        const std::string suffix = "_k" + std::to_string(groups);
        lightBuffers.push_back(hostBuffer(passes::FireGroupsPass::bufferBytes(groups), "fire_lights" + suffix));
        const BufferRef lightsImport = graph.importBuffer("fire_lights" + suffix, lightBuffers.back()->size(), storageReadback());
        bindings.emplace_back(lightsImport.id, lightBuffers.back().get());
        const BufferRef lights = groupsPass.add(graph, particles, lightsImport, fire, groups);
        graph.markOutput(lights);
        if (!measureFloor) continue;
        irradianceBuffers.push_back(hostBuffer(passes::PlaneIrradiancePass::bufferBytes(grid), "floor_irradiance" + suffix));
        const BufferRef irradianceImport =
            graph.importBuffer("floor_irradiance" + suffix, irradianceBuffers.back()->size(), storageReadback());
        bindings.emplace_back(irradianceImport.id, irradianceBuffers.back().get());
        graph.markOutput(irradiancePass.add(graph, lights, groups, irradianceImport, grid));
    }
    runOneFrame(context, graph.take(), [&](Executor& executor) {
        for (const auto& [resource, buffer] : bindings) executor.bindBuffer(resource, buffer->handle());
    });

    FireFrame frame;
    frame.particles = readBack<passes::GpuParticle>(*particleBuffer, fire.particleCount);
    for (size_t i = 0; i < groupCounts.size(); ++i) {
        frame.lights.push_back(readBack<passes::GpuLight>(*lightBuffers[i], groupCounts[i]));
        if (measureFloor) frame.irradiance.push_back(readBack<glm::vec4>(*irradianceBuffers[i], size_t{grid.width} * grid.height));
    }
    return frame;
}

std::vector<reference::FireParticle> toReference(const std::vector<passes::GpuParticle>& particles) {
    std::vector<reference::FireParticle> result(particles.size());
    for (size_t i = 0; i < particles.size(); ++i) {
        result[i].position = glm::dvec3(particles[i].position);
        result[i].remaining = particles[i].position.w;
        result[i].intensity = glm::dvec3(particles[i].intensity);
        result[i].generation = static_cast<uint32_t>(particles[i].intensity.w);
    }
    return result;
}

std::vector<glm::dvec3> toDouble(const std::vector<glm::vec4>& irradiance) {
    std::vector<glm::dvec3> result(irradiance.size());
    for (size_t i = 0; i < irradiance.size(); ++i) result[i] = glm::dvec3(irradiance[i]);
    return result;
}

std::vector<glm::dvec3> floorPoints(const passes::PlaneGrid& grid) {
    return reference::planePoints(glm::dvec3(grid.origin), glm::dvec3(grid.axisU), glm::dvec3(grid.axisV), grid.width,
                                  grid.height);
}

}  // namespace phantom::conformance
