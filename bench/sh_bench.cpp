// Environment-lighting speed (Google Benchmark): the shadowed bake against a raw Embree
// rtcOccluded1 loop over the same rays (the single-ray limit) and against the same rays traced as
// packets, measured back to back in each iteration so that the ratios hold on a shared machine; for
// the bunny of tests/data and any mesh given as `--bake-mesh PATH`, 1, 2, 4, ... threads up to all hardware threads, 1024 samples (the
// bunny also 256 and 4096); projection of a 1024x512 probe on the CPU (double) and on the local
// Vulkan device (lavapipe here).
#include "engine/bake/parallel_for.h"
#include "engine/bake/ray_scene.h"
#include "engine/bake/transfer_bake.h"
#include "engine/graph/execute.h"
#include "engine/sh/probe_io.h"
#include "engine/vk/one_shot.h"
#include "passes/sh_projection.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace phantom;

double processCpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

// Wall time of `work`, and the CPU time of all its threads added to `cpu`: on a machine shared with
// other jobs the wall time measures the share this process got, the CPU time the work itself.
template <typename Work>
double seconds(double& cpu, Work&& work) {
    const double cpuStart = processCpuSeconds();
    const auto start = std::chrono::steady_clock::now();
    work();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    cpu += processCpuSeconds() - cpuStart;
    return wall;
}

// Rays per second over the bake's own shadow rays: the bake itself (directions, visibility as one
// Embree stream per vertex, the SH sum, and the scene build), those rays one by one through
// rtcOccluded1 and nothing else, the same rays as the bake's stream and nothing else, and as
// packets of each native width and nothing else.
void bakeAgainstRaw(benchmark::State& state, const scene::Mesh& mesh, uint32_t samples, unsigned threads) {
    bake::BakeOptions options;
    options.samples = samples;
    options.threads = threads;
    const bake::RayScene scene({&mesh});
    std::vector<bake::VertexRays> rays(mesh.positions.size());
    uint64_t rayCount = 0;
    for (size_t v = 0; v < rays.size(); ++v) {
        rays[v] = bake::shadowRays(mesh, v, scene.sceneScale(), options);
        rayCount += rays[v].directions.size();
    }
    const float far = std::numeric_limits<float>::infinity();
    const std::vector<unsigned> widths(scene.packetWidths().begin() + 1, scene.packetWidths().end());
    std::vector<uint64_t> blockedSingle(rays.size());
    std::vector<std::vector<uint64_t>> blockedPacket(widths.size(), std::vector<uint64_t>(rays.size()));
    std::vector<uint64_t> blockedStream(rays.size());
    double bakeTime = 0, singleTime = 0, streamTime = 0, bakeCpu = 0, singleCpu = 0, streamCpu = 0;
    std::vector<double> packetTime(widths.size(), 0.0), packetCpu(widths.size(), 0.0);
    uint64_t bakeRays = 0;
    for (auto _ : state) {
        const double bakeSeconds = seconds(bakeCpu, [&] {
            bake::BakeProgress progress;
            benchmark::DoNotOptimize(bake::bakeTransfer(mesh, {&mesh}, options, 0, mesh.positions.size(), &progress));
            bakeRays += progress.rays.load();
        });
        const double singleSeconds = seconds(singleCpu, [&] {
            bake::parallelFor(rays.size(), threads, [&](size_t v) {
                uint64_t blocked = 0;
                for (const glm::vec3& d : rays[v].directions) blocked += scene.occluded(rays[v].origin, d, 0.0f, far) ? 1 : 0;
                blockedSingle[v] = blocked;
            });
        });
        const double streamSeconds = seconds(streamCpu, [&] {
            bake::parallelFor(rays.size(), threads, [&](size_t v) {
                thread_local std::vector<uint8_t> blocked;
                blocked.resize(rays[v].directions.size());
                scene.occludedStream(rays[v].origin, rays[v].directions, 0.0f, far, blocked);
                uint64_t sum = 0;
                for (uint8_t b : blocked) sum += b;
                blockedStream[v] = sum;
            });
        });
        streamTime += streamSeconds;
        double iterationSeconds = bakeSeconds + singleSeconds + streamSeconds;
        for (size_t w = 0; w < widths.size(); ++w) {
            const double packetSeconds = seconds(packetCpu[w], [&] {
                bake::parallelFor(rays.size(), threads, [&](size_t v) {
                    std::vector<uint8_t> blocked(rays[v].directions.size());
                    scene.occludedFrom(rays[v].origin, rays[v].directions, 0.0f, far, blocked, widths[w]);
                    uint64_t sum = 0;
                    for (uint8_t b : blocked) sum += b;
                    blockedPacket[w][v] = sum;
                });
            });
            packetTime[w] += packetSeconds;
            iterationSeconds += packetSeconds;
        }
        bakeTime += bakeSeconds;
        singleTime += singleSeconds;
        state.SetIterationTime(iterationSeconds);
    }
    if (blockedStream != blockedSingle) state.SkipWithError("the stream and single rays disagree on the blocked rays");
    for (const std::vector<uint64_t>& blocked : blockedPacket) {
        if (blocked != blockedSingle) state.SkipWithError("packets and single rays disagree on the blocked rays");
    }
    const auto traced = static_cast<double>(rayCount) * static_cast<double>(state.iterations());
    const double raw = traced / singleTime;
    state.counters["raw1_Mrays_s"] = raw * 1e-6;
    state.counters["bake_Mrays_s"] = static_cast<double>(bakeRays) / bakeTime * 1e-6;
    state.counters["bake_vs_raw1"] = static_cast<double>(bakeRays) / bakeTime / raw;
    state.counters["raw1_Mrays_cpu_s"] = traced / singleCpu * 1e-6;
    state.counters["bake_Mrays_cpu_s"] = static_cast<double>(bakeRays) / bakeCpu * 1e-6;
    state.counters["stream_Mrays_s"] = traced / streamTime * 1e-6;
    state.counters["stream_vs_raw1"] = traced / streamTime / raw;
    state.counters["stream_Mrays_cpu_s"] = traced / streamCpu * 1e-6;
    state.counters["threads"] = threads;
    for (size_t w = 0; w < widths.size(); ++w) {
        const std::string packet = "packet" + std::to_string(widths[w]);
        state.counters[packet + "_Mrays_s"] = traced / packetTime[w] * 1e-6;
        state.counters[packet + "_vs_raw1"] = traced / packetTime[w] / raw;
        state.counters[packet + "_Mrays_cpu_s"] = traced / packetCpu[w] * 1e-6;
    }
}

// The interreflected bake (one bounce) against a raw single-ray loop over its rays: rtcOccluded1 over
// the direct pass's rays, rtcIntersect1 over the bounce's, nothing else.
void interreflectedAgainstRaw(benchmark::State& state, const scene::Mesh& mesh, uint32_t samples, unsigned threads) {
    bake::BakeOptions options;
    options.transfer = bake::TransferKind::Interreflected;
    options.bounces = 1;
    options.samples = samples;
    options.threads = threads;
    const bake::RayScene scene({&mesh});
    std::vector<bake::VertexRays> direct(mesh.positions.size()), bounce(mesh.positions.size());
    uint64_t rayCount = 0;
    for (size_t v = 0; v < direct.size(); ++v) {
        direct[v] = bake::shadowRays(mesh, v, scene.sceneScale(), options, 0);
        bounce[v] = bake::shadowRays(mesh, v, scene.sceneScale(), options, 1);
        rayCount += direct[v].directions.size() + bounce[v].directions.size();
    }
    const float far = std::numeric_limits<float>::infinity();
    std::vector<uint64_t> found(direct.size());
    double bakeTime = 0, singleTime = 0, bakeCpu = 0, singleCpu = 0;
    for (auto _ : state) {
        const double bakeSeconds = seconds(bakeCpu, [&] {
            benchmark::DoNotOptimize(bake::bakeTransfer(mesh, {&mesh}, options, 0, mesh.positions.size()));
        });
        const double singleSeconds = seconds(singleCpu, [&] {
            bake::parallelFor(direct.size(), threads, [&](size_t v) {
                uint64_t count = 0;
                for (const glm::vec3& d : direct[v].directions) count += scene.occluded(direct[v].origin, d, 0.0f, far) ? 1 : 0;
                for (const glm::vec3& d : bounce[v].directions) count += scene.intersect(bounce[v].origin, d, 0.0f) ? 1 : 0;
                found[v] = count;
            });
        });
        bakeTime += bakeSeconds;
        singleTime += singleSeconds;
        state.SetIterationTime(bakeSeconds + singleSeconds);
    }
    const auto traced = static_cast<double>(rayCount) * static_cast<double>(state.iterations());
    state.counters["raw1_Mrays_s"] = traced / singleTime * 1e-6;
    state.counters["bake_Mrays_s"] = traced / bakeTime * 1e-6;
    state.counters["bake_vs_raw1"] = singleTime / bakeTime;
    state.counters["raw1_Mrays_cpu_s"] = traced / singleCpu * 1e-6;
    state.counters["bake_Mrays_cpu_s"] = traced / bakeCpu * 1e-6;
    state.counters["threads"] = threads;
}

// 1, 2, 4, ... and every hardware thread: how the bake and its peers scale from one core to all.
std::vector<unsigned> threadCounts() {
    const unsigned all = std::max(1u, std::thread::hardware_concurrency());
    std::vector<unsigned> counts;
    for (unsigned n = 1; n < all; n *= 2) counts.push_back(n);
    counts.push_back(all);
    if (counts.size() == 1) counts.push_back(2);  // 2 threads even on one core, as the issue asks
    return counts;
}

void registerBakeBenchmarks(const std::string& path, const std::vector<uint32_t>& sampleCounts) {
    auto mesh = std::make_shared<scene::Mesh>(scene::loadMesh(path));
    const std::string name = std::filesystem::path(path).stem().string();
    for (uint32_t samples : sampleCounts) {
        for (unsigned threads : threadCounts()) {
            const std::string label = "BM_BakeAgainstRaw/" + name + "/samples:" + std::to_string(samples) +
                                      "/threads:" + std::to_string(threads);
            benchmark::RegisterBenchmark(label.c_str(), [mesh, samples, threads](benchmark::State& state) {
                bakeAgainstRaw(state, *mesh, samples, threads);
            })->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);
            if (samples != 1024) continue;
            const std::string interreflected = "BM_InterreflectedAgainstRaw/" + name + "/samples:" + std::to_string(samples) +
                                               "/threads:" + std::to_string(threads);
            benchmark::RegisterBenchmark(interreflected.c_str(), [mesh, samples, threads](benchmark::State& state) {
                interreflectedAgainstRaw(state, *mesh, samples, threads);
            })->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);
        }
    }
}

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

int main(int argc, char** argv) {
    std::vector<char*> rest{argv[0]};
    std::vector<std::string> meshes;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--bake-mesh") == 0 && i + 1 < argc) {
            meshes.emplace_back(argv[++i]);
        } else {
            rest.push_back(argv[i]);
        }
    }
    registerBakeBenchmarks(PHANTOM_BENCH_DATA "/meshes/probulator_bunny.obj", {256, 1024, 4096});
    for (const std::string& mesh : meshes) registerBakeBenchmarks(mesh, {1024});
    int restCount = static_cast<int>(rest.size());
    benchmark::Initialize(&restCount, rest.data());
    if (benchmark::ReportUnrecognizedArguments(restCount, rest.data())) return 2;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
