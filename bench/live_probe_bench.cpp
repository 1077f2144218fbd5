// The live probe (issue 13, points 3 and 4; docs/live-probe.md): the GPU time per frame of each of
// its passes (mirror-ball unwrap of a 640x480 sRGB camera image, the two projection passes, the
// smoothing, one object's placement), median over the measured frames after warm-up, two frames
// in flight, per lat-long size; and the latency, in frames from a step in the probe (a lamp
// switched on) to the object's light within 5% of the step, measured on the GPU's smoothed
// coefficients, for several time constants and measurement intervals, with the step arriving just
// after a measurement (the worst case), next to the documented bound.
// Prints markdown.  Usage: phantom_live_probe_bench [--device NAME_OR_INDEX]   (PHANTOM_VALIDATE=1: under validation)
#include "bench/gpu_bench_main.h"
#include "bench/median.h"
#include "engine/graph/execute.h"
#include "engine/sh/live_placement.h"
#include "engine/track/camera_projection.h"
#include "engine/vk/one_shot.h"
#include "passes/camera_state.h"
#include "passes/mirror_ball_unwrap.h"
#include "passes/sh_placement.h"
#include "passes/sh_projection.h"
#include "passes/sh_smoothing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace {

using phantom::bench::median;

using namespace phantom;
using namespace phantom::graph;

constexpr int kWarmupFrames = 3;
constexpr int kMeasuredFrames = 20;
constexpr uint32_t kFramesInFlight = 2;
constexpr uint32_t kBands = 3;
constexpr uint32_t kCameraWidth = 640, kCameraHeight = 480;

ImportDesc sampledImport() {
    ImportDesc import;
    import.imageUsage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    import.initial = {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE};
    return import;
}

vk::Image uploadedImage(vk::Context& context, VkFormat format, uint32_t width, uint32_t height, std::span<const std::byte> bytes,
                        const std::string& name) {
    vk::Image image(context, {format, width, height, 1, 1, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, {}}, name);
    vk::uploadImageOnce(context, image, bytes, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    return image;
}

void passTimes(vk::Context& context, uint32_t latLongWidth) {
    std::vector<uint8_t> pixels(size_t{kCameraWidth} * kCameraHeight * 4);
    for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<uint8_t>((i * 37) % 251);
    const vk::Image camera = uploadedImage(context, VK_FORMAT_R8G8B8A8_SRGB, kCameraWidth, kCameraHeight, std::as_bytes(std::span(pixels)),
                                           "camera");
    passes::MirrorBall ball;
    ball.centre = {0.0, 0.0, 0.5};
    ball.radius = 0.05;
    ball.width = latLongWidth;
    ball.height = latLongWidth / 2;
    const cv::Matx33d k(600, 0, kCameraWidth / 2.0, 0, 600, kCameraHeight / 2.0, 0, 0, 1);
    const passes::CameraState cameraState =
        passes::fixedCamera(glm::dmat4(1.0), track::projectionFromIntrinsics(k, kCameraWidth, kCameraHeight, 0.01));

    passes::MirrorBallUnwrapPass unwrap(context);
    passes::ShProjectionPass projection(context, kFramesInFlight, passes::ShProjectionPass::Refresh::FrameOfChange);
    passes::ShSmoothingPass smoothing(context);
    passes::ShPlacementPass placement(context);
    vk::Buffer state(context, {passes::ShSmoothingPass::kStateBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::HostAccess::Upload, {}}, "state");
    std::memset(state.mapped(), 0, passes::ShSmoothingPass::kStateBytes);
    vk::Buffer record(context, {sizeof(passes::GpuShPlacement), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::HostAccess::Upload, {}}, "share");
    std::memset(record.mapped(), 0, sizeof(passes::GpuShPlacement));
    // The object's lighting stays in device memory, as the vertex lighting would read it.
    vk::Buffer lighting(context, {passes::ShPlacementPass::kLightingBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::HostAccess::None, {}},
                        "object.lighting");
    Executor executor(context, kFramesInFlight);
    ImageRef cameraRef;
    BufferRef stateRef, recordRef, lightingRef;
    auto build = [&] {
        GraphBuilder graph;
        cameraRef = graph.importImage("camera", {VK_FORMAT_R8G8B8A8_SRGB, kCameraWidth, kCameraHeight, 1, false}, sampledImport());
        stateRef = graph.importBuffer("live_sh_state", passes::ShSmoothingPass::kStateBytes, passes::ShSmoothingPass::stateImport());
        recordRef = passes::ShPlacementPass::importPlacement(graph, "object.live_share");
        const BufferRef cameraBuffer = passes::addCameraStateUpload(graph, cameraState);
        const ImageRef latLong = unwrap.add(graph, cameraRef, cameraBuffer, ball, true);
        const BufferRef measured = projection.add(graph, latLong, graph.createBuffer("measured", passes::ShSmoothingPass::kCoefficientBytes),
                                                  ball.width, ball.height, kBands, passes::ShProjectionPass::Pixels::Centred);
        const BufferRef smoothed = smoothing.add(graph, measured, stateRef, graph.createBuffer("live_sh", passes::ShSmoothingPass::kCoefficientBytes),
                                                 kBands, 4.0, true);
        ImportDesc lightingImport;
        lightingImport.bufferUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
        lightingRef = graph.importBuffer("object.lighting", passes::ShPlacementPass::kLightingBytes, lightingImport);
        graph.markOutput(placement.add(graph, "object", smoothed, recordRef, lightingRef, kBands));
        return graph.take();
    };
    executor.setGraph(build());
    std::vector<FrameTiming> timings;
    for (int f = 0; f < kWarmupFrames + kMeasuredFrames; ++f) {
        projection.probeChanged();
        executor.updateGraph(build());
        executor.beginFrame();
        executor.bindImage(cameraRef.id, {camera.handle(), camera.view(), camera.info()});
        executor.bindBuffer(stateRef.id, state.handle());
        executor.bindBuffer(recordRef.id, record.handle());
        executor.bindBuffer(lightingRef.id, lighting.handle());
        executor.submitFrame();
        for (FrameTiming& t : executor.takeTimings()) timings.push_back(std::move(t));
    }
    executor.finish();
    for (FrameTiming& t : executor.takeTimings()) timings.push_back(std::move(t));
    std::map<std::string, std::vector<double>> byPass;
    std::vector<double> totals;
    const auto& compiled = executor.compiled().passes;
    for (const FrameTiming& t : timings) {
        if (t.frameIndex < kWarmupFrames) continue;
        double total = 0;
        for (size_t i = 0; i < compiled.size(); ++i) {
            if (!t.passGpuMs[i] || compiled[i].name == "camera_state") continue;
            byPass[compiled[i].name].push_back(*t.passGpuMs[i]);
            total += *t.passGpuMs[i];
        }
        totals.push_back(total);
    }
    std::printf("| %ux%u |", ball.width, ball.height);
    for (const char* name : {"mirror_ball_unwrap", "sh_project_partial", "sh_project_reduce", "sh_smoothing", "sh_placement:object"}) {
        std::printf(" %.3f |", median(byPass[name]));
    }
    std::printf(" %.3f |\n", median(totals));
}

// Frames from the step to the smoothed L00 within 5% of the step, the step arriving in the frame
// after a measurement.
uint32_t measuredLatency(vk::Context& context, const vk::Image& dim, const vk::Image& lit, uint32_t width, double litL00, double dimL00,
                         double tau, uint32_t every) {
    passes::ShProjectionPass projection(context, kFramesInFlight, passes::ShProjectionPass::Refresh::FrameOfChange);
    passes::ShSmoothingPass smoothing(context);
    vk::Buffer state(context, {passes::ShSmoothingPass::kStateBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::HostAccess::Upload, {}}, "state");
    std::memset(state.mapped(), 0, passes::ShSmoothingPass::kStateBytes);
    vk::Buffer out(context, {passes::ShSmoothingPass::kCoefficientBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::HostAccess::Readback, {}}, "out");
    Executor executor(context, kFramesInFlight);
    ImageRef probeRef;
    BufferRef stateRef, outRef;
    auto build = [&](bool measure) {
        GraphBuilder graph;
        probeRef = graph.importImage("probe", {VK_FORMAT_R32G32B32A32_SFLOAT, width, width / 2, 1, false}, sampledImport());
        stateRef = graph.importBuffer("live_sh_state", passes::ShSmoothingPass::kStateBytes, passes::ShSmoothingPass::stateImport());
        ImportDesc readback;
        readback.bufferUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
        readback.initial = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
        readback.final = ExternalState{VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
        outRef = graph.importBuffer("live_sh", passes::ShSmoothingPass::kCoefficientBytes, readback);
        const BufferRef measured = projection.add(graph, probeRef, graph.createBuffer("measured", passes::ShSmoothingPass::kCoefficientBytes),
                                                  width, width / 2, kBands, passes::ShProjectionPass::Pixels::Centred);
        graph.markOutput(smoothing.add(graph, measured, stateRef, outRef, kBands, tau, measure));
        return graph.take();
    };
    executor.setGraph(build(true));
    const uint32_t stepFrame = every + 1;  // measurements at 0, every, 2 every, ...: just after one
    for (uint32_t frame = 0; frame < 2000; ++frame) {
        const bool measure = frame % every == 0;
        if (measure) projection.probeChanged();
        executor.updateGraph(build(measure));
        executor.beginFrame();
        const vk::Image& image = frame < stepFrame ? dim : lit;
        executor.bindImage(probeRef.id, {image.handle(), image.view(), image.info()});
        executor.bindBuffer(stateRef.id, state.handle());
        executor.bindBuffer(outRef.id, out.handle());
        executor.submitFrame();
        executor.finish();
        const float l00 = static_cast<const float*>(out.mapped())[1];
        if (frame >= stepFrame && std::abs((litL00 - l00) / (litL00 - dimL00)) <= 0.05) return frame - stepFrame + 1;
    }
    return 0;
}

void latencies(vk::Context& context) {
    constexpr uint32_t kWidth = 64;
    std::vector<float> dimPixels(size_t{kWidth} * kWidth / 2 * 4, 0.25f), litPixels(dimPixels.size(), 1.0f);
    const vk::Image dim = uploadedImage(context, VK_FORMAT_R32G32B32A32_SFLOAT, kWidth, kWidth / 2, std::as_bytes(std::span(dimPixels)), "dim");
    const vk::Image lit = uploadedImage(context, VK_FORMAT_R32G32B32A32_SFLOAT, kWidth, kWidth / 2, std::as_bytes(std::span(litPixels)), "lit");
    // A constant radiance L has L00 = L sqrt(4 pi).
    const double litL00 = std::sqrt(4.0 * 3.14159265358979323846), dimL00 = 0.25 * litL00;
    std::printf("\n## Latency: frames from a step in the probe to the light within 5%% of the step\n\n"
                "| tau (frames) | measured every | measured latency | documented: ceil(tau ln 20) + every - 1 |\n|---|---|---|---|\n");
    for (double tau : {0.0, 2.0, 4.0, 8.0}) {
        for (uint32_t every : {1u, 4u}) {
            const uint32_t measured = measuredLatency(context, dim, lit, kWidth, litL00, dimL00, tau, every);
            std::printf("| %.0f | %u | %u | %u |\n", tau, every, measured,
                        passes::ShSmoothingPass::framesToWithin5Percent(tau) + every - 1);
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    return phantom::bench::runGpuBench(argc, argv, "phantom_live_probe_bench", [](vk::Context& context) {
        std::printf("# Live probe on %s\n\n## GPU ms per frame (median of %d frames, 3 bands)\n\n"
                    "| lat-long | mirror_ball_unwrap | sh_project_partial | sh_project_reduce | sh_smoothing | sh_placement | total |\n"
                    "|---|---|---|---|---|---|---|\n",
                    context.deviceName().c_str(), kMeasuredFrames);
        for (uint32_t width : {128u, 256u}) passTimes(context, width);
        latencies(context);
    });
}
