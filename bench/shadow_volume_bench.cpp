// The stencil shadow volumes' cost per frame: a tessellated sphere over a floor, lit by point lights
// around it. Per frame: the scene depth, then per light the silhouette compute pass (async lane),
// the stencil pass and the mask pass. GPU times from the executor's per-pass timestamps, medians over
// the measured frames after warm-up, two frames in flight. Tables: occluder triangles x z-pass/z-fail,
// number of lights, the light scissor off/on (lights with a finite range), and resolution.
// Prints markdown.
// Usage: phantom_shadow_volume_bench [--device NAME_OR_INDEX]   (PHANTOM_VALIDATE=1: under validation)
#include "bench/gpu_bench_main.h"
#include "bench/median.h"
#include "engine/graph/execute.h"
#include "engine/scene/shadow_caster.h"
#include "engine/scene/shapes.h"
#include "engine/track/camera_projection.h"
#include "passes/camera_state.h"
#include "passes/shadow_mask.h"
#include "passes/shadow_silhouette.h"
#include "passes/shadow_volume_stencil.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace {

using phantom::bench::median;

using namespace phantom;
using namespace phantom::graph;

constexpr int kWarmupFrames = 3;
constexpr int kMeasuredFrames = 12;
constexpr uint32_t kFramesInFlight = 2;
constexpr VkFormat kDepthStencil = VK_FORMAT_D32_SFLOAT_S8_UINT;
constexpr VkFormat kMask = VK_FORMAT_R8_UNORM;

struct Push {  // positions.vert's block
    glm::mat4 transform;
    glm::vec4 color;
};

struct Config {
    int rings = 16, segments = 32;
    uint32_t lights = 1;
    passes::StencilMode mode = passes::StencilMode::ZPass;
    float range = 0.0f;  // 0: unbounded (full-screen scissor)
    uint32_t width = 640, height = 480;
};

struct Figures {
    size_t triangles = 0;
    double silhouetteMs = 0, stencilMs = 0, maskMs = 0, frameMs = 0;
    double scissorFraction = 1.0;
};

Figures measure(vk::Context& context, const Config& config) {
    // A UV sphere of radius 0.5 at height 1 over a 16 m floor.
    const scene::Mesh ball = scene::uvSphere({0.0f, 1.0f, 0.0f}, 0.5f, config.rings, config.segments);
    const scene::Mesh floor = scene::floorMesh(8.0f);
    std::vector<std::unique_ptr<scene::ShadowCaster>> casters;
    std::vector<std::unique_ptr<passes::ShadowOccluder>> occluders;
    std::vector<glm::vec4> triangles;
    for (const scene::Mesh* mesh : {&floor, &ball}) {
        for (uint32_t index : mesh->indices) triangles.emplace_back(mesh->positions[index], 1.0f);
        casters.push_back(std::make_unique<scene::ShadowCaster>(*scene::buildShadowCaster(*mesh)));
        const scene::ShadowCaster& c = *casters.back();
        occluders.push_back(std::make_unique<passes::ShadowOccluder>(
            context, passes::OccluderArrays{c.positions, c.indices, c.edges, c.edgeFaces},
            "occluder" + std::to_string(occluders.size())));
    }
    vk::Buffer triangleBuffer(context, {triangles.size() * sizeof(glm::vec4), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                        vk::HostAccess::Upload, {}},
                              "scene_triangles");
    std::memcpy(triangleBuffer.mapped(), triangles.data(), triangles.size() * sizeof(glm::vec4));

    passes::ShadowView view;
    view.fx = view.fy = 0.9 * config.width;
    view.cx = (config.width - 1) / 2.0;
    view.cy = (config.height - 1) / 2.0;
    view.width = config.width;
    view.height = config.height;
    view.nearPlane = 0.05;
    const glm::dvec3 eye{3.0, 3.5, 4.5}, forward = glm::normalize(glm::dvec3(0, 0.6, 0) - eye);
    const glm::dvec3 right = glm::normalize(glm::cross(glm::dvec3(0, -1, 0), forward)), down = glm::cross(forward, right);
    for (int c = 0; c < 3; ++c) {
        view.cameraFromWorld[c][0] = right[c];
        view.cameraFromWorld[c][1] = down[c];
        view.cameraFromWorld[c][2] = forward[c];
    }
    view.cameraFromWorld[3] = glm::dvec4(-glm::dmat3(view.cameraFromWorld) * eye, 1.0);
    const cv::Matx33d k(view.fx, 0, view.cx, 0, view.fy, view.cy, 0, 0, 1);
    const glm::mat4 clip(track::projectionFromIntrinsics(k, int(config.width), int(config.height), view.nearPlane) *
                         view.cameraFromWorld);

    vk::PipelineLayout depthLayout(context, {}, sizeof(Push), VK_SHADER_STAGE_VERTEX_BIT, "scene_depth.layout");
    vk::GraphicsPipelineDesc depthDesc;
    depthDesc.vertexShader = "positions.vert";
    depthDesc.vertexInput = {sizeof(glm::vec4), {VK_FORMAT_R32G32B32A32_SFLOAT}};
    depthDesc.depthTest = depthDesc.depthWrite = true;
    depthDesc.depthFormat = depthDesc.stencilFormat = kDepthStencil;
    vk::Pipeline depthPipeline(context, depthLayout, depthDesc, "scene_depth");
    passes::ShadowSilhouettePass silhouettes(context);
    passes::ShadowVolumeStencilPass stencil(context, kDepthStencil);
    passes::ShadowMaskPass maskPass(context, kDepthStencil, kMask);

    GraphBuilder graph;
    const BufferRef cameraState = passes::addCameraStateUpload(
        graph, passes::fixedCamera(view.cameraFromWorld,
                                   track::projectionFromIntrinsics(k, int(config.width), int(config.height), view.nearPlane)));
    ImportDesc storage;
    storage.bufferUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    std::vector<BufferRef> occluderRefs;
    for (const auto& o : occluders) occluderRefs.push_back(graph.importBuffer(o->name(), o->buffer().size(), storage));
    ImportDesc vertexImport;
    vertexImport.bufferUsage = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
    const BufferRef triangleRef = graph.importBuffer("scene_triangles", triangleBuffer.size(), vertexImport);
    ImageRef depth = graph.createImage("scene_depth_stencil", {kDepthStencil, config.width, config.height, 1, false});
    graph.addPass("scene_depth", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        pass.read(triangleRef, Access::VertexBuffer);
        ClearValue clear{};
        clear.depthStencil = {1.0f, 0};
        depth = pass.write(depth, Access::DepthStencilAttachment, LoadOp::Clear, clear);
        return [&, count = uint32_t(triangles.size())](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, depthPipeline.handle());
            const Push push{clip, glm::vec4(1.0f)};
            vkCmdPushConstants(ctx.cmd, depthLayout.handle(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);
            const VkBuffer buffer = ctx.buffer(triangleRef);
            const VkDeviceSize offset = 0;
            vkCmdBindVertexBuffers(ctx.cmd, 0, 1, &buffer, &offset);
            vkCmdDraw(ctx.cmd, count, 1, 0, 0);
        };
    });
    Figures figures;
    figures.triangles = ball.triangleCount();
    std::vector<ImageRef> masks;
    double scissorPixels = 0;
    for (uint32_t l = 0; l < config.lights; ++l) {
        const double angle = 2 * std::numbers::pi * l / config.lights;
        const passes::ShadowLight light{passes::ShadowLight::Kind::Point,
                                        {float(1.2 * std::cos(angle)), 2.6f, float(1.2 * std::sin(angle))}, config.range};
        std::vector<passes::ShadowVolume> volumes;
        for (size_t o = 0; o < occluders.size(); ++o) {
            volumes.push_back(silhouettes.add(graph, "light" + std::to_string(l) + "." + occluders[o]->name(), occluderRefs[o],
                                              *occluders[o], light, glm::mat4(1.0f), config.mode == passes::StencilMode::ZFail));
        }
        const passes::PixelRect scissor = passes::lightScissor(view, light);
        scissorPixels += double(scissor.width) * scissor.height;
        const std::string name = "light" + std::to_string(l);
        depth = stencil.add(graph, name, depth, volumes, cameraState, config.mode, scissor, true);
        masks.push_back(maskPass.add(graph, name, depth,
                                     graph.createImage("shadow_mask." + name, {kMask, config.width, config.height, 1, false})));
    }
    figures.scissorFraction = scissorPixels / (double(config.width) * config.height * config.lights);
    // Stands in for the lighting passes that read the masks, so nothing is culled.
    graph.addPass("mask_consumer", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        for (const ImageRef& mask : masks) pass.read(mask, Access::SampledFragment);
        pass.sideEffect();
    });

    Executor executor(context, kFramesInFlight);
    executor.setGraph(graph.take());
    std::vector<FrameTiming> timings;
    for (int f = 0; f < kWarmupFrames + kMeasuredFrames; ++f) {
        executor.beginFrame();
        for (size_t o = 0; o < occluders.size(); ++o) executor.bindBuffer(occluderRefs[o].id, occluders[o]->buffer().handle());
        executor.bindBuffer(triangleRef.id, triangleBuffer.handle());
        executor.submitFrame();
        for (FrameTiming& t : executor.takeTimings()) timings.push_back(std::move(t));
    }
    executor.finish();
    for (FrameTiming& t : executor.takeTimings()) timings.push_back(std::move(t));
    std::vector<double> silhouette, volume, mask, frame;
    const auto& passes = executor.compiled().passes;
    for (const FrameTiming& t : timings) {
        if (t.frameIndex < kWarmupFrames) continue;
        double s = 0, v = 0, m = 0, total = 0;
        for (size_t i = 0; i < passes.size(); ++i) {
            if (!t.passGpuMs[i]) continue;
            const double ms = *t.passGpuMs[i];
            total += ms;
            if (passes[i].name.starts_with("shadow_silhouette") || passes[i].name.starts_with("shadow_volume_reset")) s += ms;
            if (passes[i].name.starts_with("shadow_volume_stencil")) v += ms;
            if (passes[i].name.starts_with("shadow_mask")) m += ms;
        }
        silhouette.push_back(s), volume.push_back(v), mask.push_back(m), frame.push_back(total);
    }
    figures.silhouetteMs = median(silhouette);
    figures.stencilMs = median(volume);
    figures.maskMs = median(mask);
    figures.frameMs = median(frame);
    return figures;
}

const char* modeName(passes::StencilMode mode) { return mode == passes::StencilMode::ZPass ? "z-pass" : "z-fail"; }

void header() {
    std::printf("| occluder triangles | lights | mode | scissor (share of screen) | size | silhouettes ms | stencil ms | "
                "masks ms | GPU frame ms |\n|---|---|---|---|---|---|---|---|---|\n");
}

void row(vk::Context& context, const Config& config) {
    const Figures f = measure(context, config);
    std::printf("| %zu | %u | %s | %s (%.2f) | %ux%u | %.3f | %.3f | %.3f | %.3f |\n", f.triangles, config.lights,
                modeName(config.mode), config.range > 0 ? "range" : "full", f.scissorFraction, config.width, config.height,
                f.silhouetteMs, f.stencilMs, f.maskMs, f.frameMs);
    std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
    return phantom::bench::runGpuBench(argc, argv, "phantom_shadow_volume_bench", [](vk::Context& context) {
        std::printf("# Stencil shadow volumes\n\nDevice: %s. A UV sphere over a floor (both cast), point lights in a "
                    "ring above it. Median of %d frames (%d in flight) after %d warm-up frames; GPU times from the "
                    "executor's per-pass timestamps (silhouettes: reset + compute per light and occluder).\n\n",
                    context.deviceName().c_str(), kMeasuredFrames, kFramesInFlight, kWarmupFrames);
        std::printf("## Occluder triangles, z-pass against z-fail (1 light, 640x480)\n\n");
        header();
        for (const auto& [rings, segments] : {std::pair{16, 32}, std::pair{50, 100}, std::pair{160, 320}, std::pair{500, 1000}}) {
            for (passes::StencilMode mode : {passes::StencilMode::ZPass, passes::StencilMode::ZFail}) {
                row(context, {rings, segments, 1, mode, 0.0f, 640, 480});
            }
        }
        std::printf("\n## Shadow-casting lights (10k triangles, z-pass, 640x480)\n\n");
        header();
        for (uint32_t lights : {1u, 2u, 4u, 8u, 16u}) row(context, {50, 100, lights, passes::StencilMode::ZPass, 0.0f, 640, 480});
        std::printf("\n## Light scissor (4 lights, 10k triangles, z-fail, 640x480; range 2.2 m)\n\n");
        header();
        for (float range : {0.0f, 2.2f}) row(context, {50, 100, 4, passes::StencilMode::ZFail, range, 640, 480});
        std::printf("\n## Resolution (1 light, 10k triangles)\n\n");
        header();
        for (const auto& [w, h] : {std::pair{640u, 480u}, std::pair{1280u, 720u}}) {
            for (passes::StencilMode mode : {passes::StencilMode::ZPass, passes::StencilMode::ZFail}) {
                row(context, {50, 100, 1, mode, 0.0f, w, h});
            }
        }
    });
}
