// The virtual lights' cost per frame and the shadow budget's error (issue 4): a phantom floor and a
// phantom box (real objects) with a virtual sphere on the floor, point lights in a ring above, a
// synthetic linear camera image. Per frame the whole MixedRealityLighting sequence: the surfaces
// drawn once, per shadow-casting light silhouettes + volumes resolved into its shadow-mask bit, the
// light list and the one shading pass (every light, the brighten composite). Occluders: the sphere
// and the phantom box.
// GPU time: the sum of the executor's per-pass timestamps, median over the measured frames after
// warm-up, two frames in flight. Accuracy: the sRGB frame against the Embree reference with every
// light shadowed (engine/reference/light_reference), so a budget below the light count shows the
// error of the unshadowed lights. Prints markdown.
// Usage: phantom_lighting_bench [--device NAME_OR_INDEX]   (PHANTOM_VALIDATE=1: under validation)
#include "bench/gpu_bench_main.h"
#include "bench/median.h"
#include "engine/graph/execute.h"
#include "engine/reference/light_reference.h"
#include "engine/scene/shadow_caster.h"
#include "engine/scene/shapes.h"
#include "engine/track/camera_projection.h"
#include "engine/vk/one_shot.h"
#include "passes/camera_state.h"
#include "passes/mixed_reality_lighting.h"
#include "passes/readback.h"

#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace {

using phantom::bench::median;

using namespace phantom;
using namespace phantom::graph;

constexpr int kWarmupFrames = 3;
constexpr int kMeasuredFrames = 10;
constexpr uint32_t kFramesInFlight = 2;
constexpr VkFormat kDepthStencil = VK_FORMAT_D32_SFLOAT_S8_UINT;
constexpr VkFormat kFrame = VK_FORMAT_R8G8B8A8_SRGB;

double srgbEncode(double c) {
    c = std::clamp(c, 0.0, 1.0);
    return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

std::vector<passes::GpuLight> ringLights(uint32_t count) {
    std::vector<passes::GpuLight> lights;
    for (uint32_t l = 0; l < count; ++l) {
        const double angle = 2 * std::numbers::pi * (l + 0.25) / count;
        passes::GpuLight light{};
        light.position = glm::vec4(float(1.4 * std::cos(angle)), 2.4f, float(1.4 * std::sin(angle)), 1.0f);
        // Intensities fall off along the ring, so the budget has a clear order; the sum stays near 1.
        light.color = glm::vec4(glm::vec3(float(3.0 / count * (1.0 + 0.6 * std::cos(angle)))), 0.0f);
        light.cone.z = float(passes::LightType::Point);
        lights.push_back(light);
    }
    return lights;
}

struct Config {
    uint32_t lights = 1;
    size_t budget = std::numeric_limits<size_t>::max();
    uint32_t width = 640, height = 480;
    bool accuracy = false;
};

struct Figures {
    double frameMs = 0;
    size_t passes = 0;
    int maxLevels = 0;
    double overOneLevel = 0;  // share of pixels more than 1 sRGB level from the reference
};

struct MeshBuffers {
    vk::Buffer vertices, indices;
    BufferRef vertexRef, indexRef;
};

Figures measure(vk::Context& context, const Config& config) {
    const uint32_t width = config.width, height = config.height;
    const size_t pixels = size_t{width} * height;
    // A 12 m floor, a box on it and a UV sphere of radius 0.4 resting on it at x = -0.6.
    const scene::Mesh floor = scene::floorMesh(6.0f), box = scene::flatBoxMesh({0.3f, 0.0f, -0.4f}, {0.9f, 0.7f, 0.2f});
    const scene::Mesh ball = scene::uvSphere({-0.6f, 0.4f, 0.2f}, 0.4f, 24, 48);
    const std::vector<passes::GpuLight> lights = ringLights(config.lights);

    passes::ShadowView view;
    view.fx = view.fy = 0.9 * width;
    view.cx = (width - 1) / 2.0;
    view.cy = (height - 1) / 2.0;
    view.width = width;
    view.height = height;
    view.nearPlane = 0.05;
    const glm::dvec3 eye{0.5, 2.6, 3.6}, forward = glm::normalize(glm::dvec3(0, 0.3, 0) - eye);
    const glm::dvec3 right = glm::normalize(glm::cross(glm::dvec3(0, -1, 0), forward)), down = glm::cross(forward, right);
    for (int c = 0; c < 3; ++c) {
        view.cameraFromWorld[c][0] = right[c];
        view.cameraFromWorld[c][1] = down[c];
        view.cameraFromWorld[c][2] = forward[c];
    }
    view.cameraFromWorld[3] = glm::dvec4(-glm::dmat3(view.cameraFromWorld) * eye, 1.0);
    const cv::Matx33d k(view.fx, 0, view.cx, 0, view.fy, view.cy, 0, 0, 1);

    // A smooth synthetic camera image, linear, in half floats.
    std::vector<uint16_t> halves(pixels * 4);
    std::vector<glm::dvec3> cameraLinear(pixels);
    for (size_t i = 0; i < pixels; ++i) {
        const double x = double(i % width) / width, y = double(i / width) / height;
        const glm::dvec3 c(0.15 + 0.5 * x, 0.2 + 0.4 * y, 0.35 - 0.2 * x * y);
        for (int ch = 0; ch < 3; ++ch) {
            halves[4 * i + size_t(ch)] = glm::packHalf1x16(float(c[ch]));
            cameraLinear[i][ch] = glm::unpackHalf1x16(halves[4 * i + size_t(ch)]);
        }
        halves[4 * i + 3] = glm::packHalf1x16(1.0f);
    }
    vk::Image camera(context, {VK_FORMAT_R16G16B16A16_SFLOAT, width, height, 1, 1,
                               VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, {}},
                     "camera_linear");
    vk::uploadImageOnce(context, camera, std::as_bytes(std::span(halves)), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                        VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT);

    GraphBuilder graph;
    passes::MixedRealityFrame frame;
    frame.lights = lights;
    frame.view = view;
    frame.cameraState = passes::addCameraStateUpload(
        graph, passes::fixedCamera(view.cameraFromWorld, track::projectionFromIntrinsics(k, int(width), int(height), view.nearPlane)));
    frame.shadowBudget = config.budget;
    frame.objectAmbient = glm::vec3(0.05f);
    std::vector<MeshBuffers> meshes;
    std::vector<std::unique_ptr<scene::ShadowCaster>> casters;
    std::vector<std::unique_ptr<passes::ShadowOccluder>> occluders;
    const auto addMesh = [&](const scene::Mesh& mesh, bool phantom, bool occludes, const std::string& name) {
        std::vector<passes::LitVertex> vertices;
        for (size_t v = 0; v < mesh.positions.size(); ++v) vertices.push_back({mesh.positions[v], mesh.normals[v]});
        MeshBuffers b{vk::Buffer(context, {vertices.size() * sizeof(passes::LitVertex), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                           vk::HostAccess::Upload, {}}, name + ".vertices"),
                      vk::Buffer(context, {mesh.indices.size() * 4, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, vk::HostAccess::Upload, {}},
                                 name + ".indices"),
                      {}, {}};
        std::memcpy(b.vertices.mapped(), vertices.data(), vertices.size() * sizeof(passes::LitVertex));
        std::memcpy(b.indices.mapped(), mesh.indices.data(), mesh.indices.size() * 4);
        ImportDesc vertexImport, indexImport, storage;
        vertexImport.bufferUsage = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
        indexImport.bufferUsage = VK_BUFFER_USAGE_INDEX_BUFFER_BIT;
        storage.bufferUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
        b.vertexRef = graph.importBuffer(name + ".vertices", b.vertices.size(), vertexImport);
        b.indexRef = graph.importBuffer(name + ".indices", b.indices.size(), indexImport);
        const passes::LitMesh lit{b.vertexRef, b.indexRef, 0, uint32_t(mesh.indices.size()), glm::mat4(1.0f),
                                  glm::vec3(0.8f, 0.6f, 0.4f)};
        (phantom ? frame.phantoms : frame.objects).push_back(lit);
        meshes.push_back(std::move(b));
        if (!occludes) return;
        casters.push_back(std::make_unique<scene::ShadowCaster>(*scene::buildShadowCaster(mesh)));
        const scene::ShadowCaster& c = *casters.back();
        occluders.push_back(std::make_unique<passes::ShadowOccluder>(
            context, passes::OccluderArrays{c.positions, c.indices, c.edges, c.edgeFaces}, name));
        passes::WorldBounds bounds{glm::dvec3(mesh.positions[0]), glm::dvec3(mesh.positions[0])};
        for (const glm::vec3& p : mesh.positions) bounds.lo = glm::min(bounds.lo, glm::dvec3(p)), bounds.hi = glm::max(bounds.hi, glm::dvec3(p));
        frame.occluders.push_back({graph.importBuffer(name + ".occluder", occluders.back()->buffer().size(), storage),
                                   occluders.back().get(), glm::mat4(1.0f), bounds});
    };
    addMesh(floor, true, false, "floor");
    addMesh(box, true, true, "box");
    addMesh(ball, false, true, "sphere");

    vk::Buffer lightBuffer(context, {lights.size() * sizeof(passes::GpuLight), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                     vk::HostAccess::Upload, {}}, "lights");
    std::memcpy(lightBuffer.mapped(), lights.data(), lights.size() * sizeof(passes::GpuLight));
    ImportDesc storage;
    storage.bufferUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    frame.lightBuffer = graph.importBuffer("lights", lightBuffer.size(), storage);
    ImportDesc cameraImport;
    cameraImport.imageUsage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    cameraImport.initial = {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE};
    frame.cameraLinear = graph.importImage("camera_linear", {VK_FORMAT_R16G16B16A16_SFLOAT, width, height, 1, false}, cameraImport);
    frame.frame = graph.createImage("frame", {kFrame, width, height, 1, false});

    std::vector<vk::Buffer> readbacks;
    for (uint32_t s = 0; s < kFramesInFlight; ++s) {
        readbacks.emplace_back(context, vk::BufferInfo{pixels * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::HostAccess::Readback, {}},
                               "frame_readback" + std::to_string(s));
    }
    ImportDesc readbackImport;
    readbackImport.bufferUsage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    readbackImport.final = ExternalState{VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
    const BufferRef readbackRef = graph.importBuffer("frame_readback", pixels * 4, readbackImport);

    passes::MixedRealityLighting lighting(context, kDepthStencil, kFrame);
    const passes::MixedRealityOutputs out = lighting.add(graph, frame);
    graph.markOutput(passes::addReadback(graph, "copy_frame", out.frame, readbackRef));
    const size_t passCount = graph.decl().passes.size();

    Executor executor(context, kFramesInFlight);
    executor.setGraph(graph.take());
    std::vector<FrameTiming> timings;
    uint32_t lastSlot = 0;
    for (int f = 0; f < kWarmupFrames + kMeasuredFrames; ++f) {
        lastSlot = executor.beginFrame();
        for (const MeshBuffers& m : meshes) {
            executor.bindBuffer(m.vertexRef.id, m.vertices.handle());
            executor.bindBuffer(m.indexRef.id, m.indices.handle());
        }
        for (size_t o = 0; o < occluders.size(); ++o) executor.bindBuffer(frame.occluders[o].buffer.id, occluders[o]->buffer().handle());
        executor.bindBuffer(frame.lightBuffer.id, lightBuffer.handle());
        executor.bindImage(frame.cameraLinear.id, {camera.handle(), camera.view(), camera.info()});
        executor.bindBuffer(readbackRef.id, readbacks[lastSlot].handle());
        executor.submitFrame();
        for (FrameTiming& t : executor.takeTimings()) timings.push_back(std::move(t));
    }
    executor.finish();
    for (FrameTiming& t : executor.takeTimings()) timings.push_back(std::move(t));
    std::vector<double> frameMs;
    for (const FrameTiming& t : timings) {
        if (t.frameIndex < kWarmupFrames) continue;
        double total = 0;
        for (const std::optional<double>& ms : t.passGpuMs) total += ms.value_or(0.0);
        frameMs.push_back(total);
    }
    Figures figures;
    figures.frameMs = median(frameMs);
    figures.passes = passCount;
    if (!config.accuracy) return figures;

    reference::LightingScene scene;
    scene.surfaces = {{&floor, true, glm::dvec3(1.0)}, {&box, true, glm::dvec3(1.0)}, {&ball, false, glm::dvec3(0.8, 0.6, 0.4)}};
    scene.lights = lights;
    scene.objectAmbient = glm::dvec3(0.05);
    const reference::PinholeView pinhole{view.fx, view.fy, view.cx, view.cy, width, height, view.cameraFromWorld};
    const reference::ReferenceLighting lit = reference::referenceLighting(scene, pinhole);
    const std::vector<glm::dvec3> expected =
        reference::referenceComposite(lit, cameraLinear, reference::CompositeKind::Brighten, 1.0);
    const auto* rgba = static_cast<const uint8_t*>(readbacks[lastSlot].mapped());
    size_t over = 0, compared = 0;
    for (size_t i = 0; i < pixels; ++i) {
        if (lit.edge[i]) continue;
        ++compared;
        int levels = 0;
        for (int c = 0; c < 3; ++c) {
            levels = std::max(levels, std::abs(int(std::lround(srgbEncode(expected[i][c]) * 255.0)) - int(rgba[4 * i + size_t(c)])));
        }
        figures.maxLevels = std::max(figures.maxLevels, levels);
        over += levels > 1 ? 1 : 0;
    }
    figures.overOneLevel = compared ? double(over) / double(compared) : 0.0;
    return figures;
}

}  // namespace

int main(int argc, char** argv) {
    return phantom::bench::runGpuBench(argc, argv, "phantom_lighting_bench", [](vk::Context& context) {
        std::printf("# Virtual lights: the mixed-reality lighting sequence\n\nDevice: %s. A phantom floor and box, a "
                    "virtual sphere (2.2k triangles), point lights in a ring; the whole sequence of "
                    "passes/mixed_reality_lighting (surfaces once, shadow volumes into mask bits, one shading pass). GPU frame: the sum of "
                    "the per-pass timestamps, median of %d frames (%d in flight) after %d warm-up frames.\n\n",
                    context.deviceName().c_str(), kMeasuredFrames, kFramesInFlight, kWarmupFrames);
        std::printf("## One shading pass: N lights of which 2 cast shadows (640x480)\n\n"
                    "| lights | GPU frame ms | passes (incl. readback) | ratio to 2 lights |\n|---|---|---|---|\n");
        double twoLights = 0;
        for (uint32_t lights : {2u, 16u, 64u}) {
            const Figures f = measure(context, {lights, 2, 640, 480, false});
            if (lights == 2) twoLights = f.frameMs;
            std::printf("| %u | %.3f | %zu | %.2f |\n", lights, f.frameMs, f.passes, f.frameMs / twoLights);
            std::fflush(stdout);
        }
        std::printf("\n## Shadow-casting lights\n\n| lights (all shadowed) | 640x480 GPU frame ms | 1280x720 GPU frame ms |\n"
                    "|---|---|---|\n");
        for (uint32_t lights : {1u, 2u, 4u, 8u, 16u}) {
            const Figures small = measure(context, {lights, std::numeric_limits<size_t>::max(), 640, 480, false});
            const Figures large = measure(context, {lights, std::numeric_limits<size_t>::max(), 1280, 720, false});
            std::printf("| %u | %.3f | %.3f |\n", lights, small.frameMs, large.frameMs);
            std::fflush(stdout);
        }
        std::printf("\n## Shadow budget: 8 lights, N of them shadowed (320x240), against the Embree reference with all "
                    "8 shadowed\n\nError in 8-bit sRGB levels, shadow-edge pixels of the reference left out.\n\n"
                    "| shadowed N | GPU frame ms | max error (levels) | pixels > 1 level |\n|---|---|---|---|\n");
        for (size_t budget : {size_t{0}, size_t{1}, size_t{2}, size_t{4}, size_t{8}}) {
            const Figures f = measure(context, {8, budget, 320, 240, true});
            std::printf("| %zu | %.3f | %d | %.2f%% |\n", budget, f.frameMs, f.maxLevels, 100.0 * f.overOneLevel);
            std::fflush(stdout);
        }
    });
}
