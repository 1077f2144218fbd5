// Environment-lighting speed (Google Benchmark): bake throughput in rays per second against
// Embree's raw occlusion throughput on the same rays (the limit on this machine), for the bunny at
// 256, 1024 and 4096 samples per vertex; projection of a 1024x512 probe on the CPU (double) and on
// the local Vulkan device (lavapipe here).
#include "engine/bake/ray_scene.h"
#include "engine/bake/transfer_bake.h"
#include "engine/graph/execute.h"
#include "engine/sh/probe_io.h"
#include "engine/vk/one_shot.h"
#include "passes/sh_projection.h"

#include <benchmark/benchmark.h>
#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>
#include <thread>

namespace {

using namespace phantom;

const scene::Mesh& bunny() {
    static const scene::Mesh mesh = scene::loadMesh(PHANTOM_BENCH_DATA "/meshes/probulator_bunny.obj");
    return mesh;
}

void BM_BakeShadowed(benchmark::State& state) {
    bake::BakeOptions options;
    options.samples = static_cast<uint32_t>(state.range(0));
    options.threads = 1;
    uint64_t rays = 0;
    for (auto _ : state) {
        bake::BakeProgress progress;
        benchmark::DoNotOptimize(bake::bakeTransfer(bunny(), {&bunny()}, options, 0, bunny().positions.size(), &progress));
        rays += progress.rays.load();
    }
    state.counters["rays_per_s"] = benchmark::Counter(static_cast<double>(rays), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BakeShadowed)->Arg(256)->Arg(1024)->Arg(4096)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same rays as the bake (origin offset along the normal, directions over the hemisphere),
// cast with nothing else: no SH evaluation, no accumulation.
void BM_EmbreeRawOcclusion(benchmark::State& state) {
    const scene::Mesh& mesh = bunny();
    const bake::RayScene scene({&mesh});
    const auto samples = static_cast<uint32_t>(state.range(0));
    const auto side = static_cast<uint32_t>(std::ceil(std::sqrt(samples)));
    std::vector<glm::vec3> origins, directions;
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        origins.push_back(mesh.positions[v] + mesh.normals[v] * bake::rayOffset(mesh.positions[v], scene.sceneScale()));
    }
    for (uint32_t i = 0; i < side; ++i) {
        for (uint32_t j = 0; j < side; ++j) {
            const float z = (static_cast<float>(i) + 0.5f) / static_cast<float>(side), r = std::sqrt(1 - z * z);
            const float phi = 2 * std::numbers::pi_v<float> * (static_cast<float>(j) + 0.5f) / static_cast<float>(side);
            directions.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
        }
    }
    uint64_t rays = 0, blocked = 0;
    for (auto _ : state) {
        for (size_t v = 0; v < mesh.positions.size(); ++v) {
            const glm::vec3 n = mesh.normals[v];
            const glm::vec3 helper = std::abs(n.x) < 0.6f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
            const glm::vec3 t = glm::normalize(glm::cross(helper, n)), b = glm::cross(n, t);
            for (const glm::vec3& d : directions) {
                blocked += scene.occluded(origins[v], t * d.x + b * d.y + n * d.z, 0.0f, 1e30f) ? 1 : 0;
            }
            rays += directions.size();
        }
    }
    benchmark::DoNotOptimize(blocked);
    state.counters["rays_per_s"] = benchmark::Counter(static_cast<double>(rays), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EmbreeRawOcclusion)->Arg(256)->Arg(1024)->Arg(4096)->Unit(benchmark::kMillisecond)->UseRealTime();

const sh::Probe& kerner() {
    static const sh::Probe probe = sh::loadProbe(PHANTOM_BENCH_DATA "/hdr/openexr_KernerEnvLatLong.exr");
    return probe;
}

void BM_ProjectProbeCpu(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(sh::project(kerner(), static_cast<int>(state.range(0))));
}
BENCHMARK(BM_ProjectProbeCpu)->Arg(3)->Arg(8)->Unit(benchmark::kMillisecond);

// One projection per frame (the probe changes every frame), timed on the GPU by timestamps.
void BM_ProjectProbeGpu(benchmark::State& state) {
    static vk::Context context(vk::ContextOptions{});
    const sh::Probe& probe = kerner();
    std::vector<float> rgba(size_t{probe.width} * probe.height * 4, 1.0f);
    for (size_t i = 0; i < size_t{probe.width} * probe.height; ++i) std::copy_n(&probe.rgb[3 * i], 3, &rgba[4 * i]);
    vk::Image image(context, {VK_FORMAT_R32G32B32A32_SFLOAT, probe.width, probe.height, 1, 1,
                              VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, {}},
                    "probe");
    vk::uploadImageOnce(context, image, std::as_bytes(std::span(rgba)), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    vk::Buffer output(context, {16 * 64, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::HostAccess::None, {}}, "coefficients");
    passes::ShProjectionPass projection(context, 2);
    graph::GraphBuilder graph;
    graph::ImportDesc probeImport, outputImport;
    probeImport.imageUsage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    probeImport.initial = {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE};
    outputImport.bufferUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    outputImport.initial = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};
    const auto probeRef = graph.importImage("probe", {VK_FORMAT_R32G32B32A32_SFLOAT, probe.width, probe.height, 1, false}, probeImport);
    const auto outputRef = graph.importBuffer("coefficients", output.size(), outputImport);
    graph.markOutput(projection.add(graph, probeRef, outputRef, probe.width, probe.height, static_cast<uint32_t>(state.range(0))));
    graph::Executor executor(context, 2);
    executor.setGraph(graph.take());
    double gpuMs = 0;
    size_t timed = 0;
    auto collect = [&] {
        for (const graph::FrameTiming& t : executor.takeTimings()) {
            for (const auto& pass : t.passGpuMs) gpuMs += pass.value_or(0.0);
            ++timed;
        }
    };
    for (auto _ : state) {
        projection.probeChanged();
        executor.beginFrame();
        collect();
        executor.bindImage(probeRef.id, {image.handle(), image.view(), image.info()});
        executor.bindBuffer(outputRef.id, output.handle());
        executor.submitFrame();
    }
    executor.finish();
    collect();
    state.counters["gpu_ms"] = timed ? gpuMs / static_cast<double>(timed) : 0.0;
}
BENCHMARK(BM_ProjectProbeGpu)->Arg(3)->Arg(8)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
