#include "apps/phantom-conformance/lighting_scene.h"

#include "engine/reference/light_reference.h"
#include "engine/scene/shadow_caster.h"
#include "engine/vk/one_shot.h"
#include "passes/mixed_reality_lighting.h"
#include "passes/readback.h"

#include <glm/gtc/packing.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace phantom::conformance {

using namespace phantom::graph;

namespace {

constexpr VkFormat kFrameFormat = VK_FORMAT_R8G8B8A8_SRGB;

double srgbDecode(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
double srgbEncode(double c) {
    c = std::clamp(c, 0.0, 1.0);
    return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

bool finiteHalf(uint16_t bits) { return (bits & 0x7c00u) != 0x7c00u; }

passes::WorldBounds boundsOf(const scene::Mesh& mesh) {
    passes::WorldBounds box{glm::dvec3(mesh.positions.at(0)), glm::dvec3(mesh.positions.at(0))};
    for (const glm::vec3& p : mesh.positions) {
        box.lo = glm::min(box.lo, glm::dvec3(p));
        box.hi = glm::max(box.hi, glm::dvec3(p));
    }
    return box;
}

// left01.jpg resized to the view, decoded to linear and rounded to half floats as uploaded.
std::vector<uint16_t> cameraImage(uint32_t width, uint32_t height, std::vector<glm::dvec3>& decoded) {
    const std::filesystem::path path = caseDataDirectory() / "calib" / "left01.jpg";
    const cv::Mat photo = cv::imread(path.string(), cv::IMREAD_COLOR);
    if (photo.empty()) throw std::runtime_error("lighting case: cannot read " + path.string());
    cv::Mat small;
    cv::resize(photo, small, cv::Size(int(width), int(height)), 0, 0, cv::INTER_AREA);
    std::vector<uint16_t> halves(size_t{width} * height * 4);
    decoded.resize(size_t{width} * height);
    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t x = 0; x < width; ++x) {
            const cv::Vec3b bgr = small.at<cv::Vec3b>(int(y), int(x));
            const size_t i = size_t{y} * width + x;
            for (int c = 0; c < 3; ++c) {
                const uint16_t half = glm::packHalf1x16(float(srgbDecode(bgr[2 - c] / 255.0)));
                halves[4 * i + size_t(c)] = half;
                decoded[i][c] = glm::unpackHalf1x16(half);
            }
            halves[4 * i + 3] = glm::packHalf1x16(1.0f);
        }
    }
    return halves;
}

struct MeshBuffers {
    vk::Buffer vertices, indices;
    BufferRef vertexRef, indexRef;
};

MeshBuffers uploadMesh(vk::Context& context, GraphBuilder& graph, const scene::Mesh& mesh, const std::string& name) {
    std::vector<passes::LitVertex> vertices;
    for (size_t v = 0; v < mesh.positions.size(); ++v) vertices.push_back({mesh.positions[v], mesh.normals.at(v)});
    MeshBuffers b{vk::Buffer(context, {vertices.size() * sizeof(passes::LitVertex), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                       vk::HostAccess::Upload, {}}, name + ".vertices"),
                  vk::Buffer(context, {mesh.indices.size() * sizeof(uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                                       vk::HostAccess::Upload, {}}, name + ".indices"),
                  {}, {}};
    std::memcpy(b.vertices.mapped(), vertices.data(), vertices.size() * sizeof(passes::LitVertex));
    std::memcpy(b.indices.mapped(), mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t));
    ImportDesc vertexImport, indexImport;
    vertexImport.bufferUsage = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
    indexImport.bufferUsage = VK_BUFFER_USAGE_INDEX_BUFFER_BIT;
    b.vertexRef = graph.importBuffer(name + ".vertices", b.vertices.size(), vertexImport);
    b.indexRef = graph.importBuffer(name + ".indices", b.indices.size(), indexImport);
    return b;
}

}  // namespace

passes::GpuLight pointLight(const glm::vec3& position, const glm::vec3& intensity, float range) {
    passes::GpuLight light{};
    light.position = glm::vec4(position, 1.0f);
    light.color = glm::vec4(intensity, range);
    light.cone.z = float(passes::LightType::Point);
    return light;
}

passes::GpuLight spotLight(const glm::vec3& position, const glm::vec3& target, const glm::vec3& intensity,
                           float innerDegrees, float outerDegrees) {
    passes::GpuLight light = pointLight(position, intensity);
    light.direction = glm::vec4(glm::normalize(target - position), 0.0f);
    light.cone = {std::cos(glm::radians(innerDegrees)), std::cos(glm::radians(outerDegrees)),
                  float(passes::LightType::Spot), 0.0f};
    return light;
}

LightingRun renderLighting(vk::Context& context, const LightingCaseScene& s) {
    const uint32_t width = s.camera.width, height = s.camera.height;
    const size_t pixels = size_t{width} * height;
    const VkFormat depthFormat = depthStencilFormat(context);
    LightingRun run;
    const std::vector<uint16_t> halves = cameraImage(width, height, run.camera);
    vk::Image camera(context, {VK_FORMAT_R16G16B16A16_SFLOAT, width, height, 1, 1,
                               VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, {}},
                     "camera_linear");
    vk::uploadImageOnce(context, camera, std::as_bytes(std::span(halves)), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                        VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT);

    passes::MixedRealityLighting lighting(context, depthFormat, kFrameFormat);
    GraphBuilder graph;
    passes::MixedRealityFrame frame;
    frame.lights = s.lights;
    frame.view = shadowView(s.camera);
    frame.cameraState = passes::addCameraStateUpload(graph, cameraStateOf(s.camera));
    frame.shadowBudget = s.shadowBudget;
    frame.objectAmbient = s.objectAmbient;
    frame.mode = s.mode;
    frame.intermediates = true;

    std::vector<MeshBuffers> meshes;
    std::vector<std::unique_ptr<passes::ShadowOccluder>> occluders;
    std::vector<scene::ShadowCaster> casters;
    std::vector<BufferRef> occluderRefs;
    const auto addMesh = [&](const scene::Mesh& mesh, const glm::vec3& color, bool phantom, const std::string& name) {
        meshes.push_back(uploadMesh(context, graph, mesh, name));
        const passes::LitMesh lit{meshes.back().vertexRef, meshes.back().indexRef, 0,
                                  static_cast<uint32_t>(mesh.indices.size()), glm::mat4(1.0f), color};
        (phantom ? frame.phantoms : frame.objects).push_back(lit);
        scene::ShadowCasterReport report;
        auto caster = scene::buildShadowCaster(mesh, &report);
        run.casterReports.push_back(report.summary(name));
        if (!caster) return;
        casters.push_back(std::move(*caster));
        const scene::ShadowCaster& c = casters.back();
        occluders.push_back(std::make_unique<passes::ShadowOccluder>(
            context, passes::OccluderArrays{c.positions, c.indices, c.edges, c.edgeFaces}, name));
        ImportDesc storage;
        storage.bufferUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
        occluderRefs.push_back(graph.importBuffer(name + ".occluder", occluders.back()->buffer().size(), storage));
        frame.occluders.push_back({occluderRefs.back(), occluders.back().get(), glm::mat4(1.0f), boundsOf(mesh)});
    };
    for (size_t o = 0; o < s.objects.size(); ++o) addMesh(s.objects[o].mesh, s.objects[o].baseColor, false, "object" + std::to_string(o));
    for (size_t p = 0; p < s.phantoms.size(); ++p) addMesh(s.phantoms[p], glm::vec3(1.0f), true, "phantom" + std::to_string(p));
    passes::WorldBounds focusBox = boundsOf(s.phantoms.empty() ? s.objects.at(0).mesh : s.phantoms[0]);
    frame.focus = glm::vec3((focusBox.lo + focusBox.hi) * 0.5);

    const size_t lightBytes = std::max<size_t>(1, s.lights.size()) * sizeof(passes::GpuLight);
    vk::Buffer lightBuffer(context, {lightBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::HostAccess::Upload, {}}, "lights");
    if (!s.lights.empty()) std::memcpy(lightBuffer.mapped(), s.lights.data(), s.lights.size() * sizeof(passes::GpuLight));
    ImportDesc storage;
    storage.bufferUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    frame.lightBuffer = graph.importBuffer("lights", lightBytes, storage);
    ImportDesc cameraImport;
    cameraImport.imageUsage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    cameraImport.initial = {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE};
    frame.cameraLinear = graph.importImage("camera_linear", {VK_FORMAT_R16G16B16A16_SFLOAT, width, height, 1, false},
                                           cameraImport);
    frame.frame = graph.createImage("frame", {kFrameFormat, width, height, 1, false});

    vk::Buffer frameReadback(context, {pixels * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::HostAccess::Readback, {}}, "frame_readback");
    vk::Buffer lightReadback(context, {pixels * 8, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::HostAccess::Readback, {}}, "s_readback");
    vk::Buffer objectReadback(context, {pixels * 8, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::HostAccess::Readback, {}}, "object_readback");
    const BufferRef frameRef = graph.importBuffer("frame_readback", frameReadback.size(), readbackImport());
    const BufferRef lightRef = graph.importBuffer("s_readback", lightReadback.size(), readbackImport());
    const BufferRef objectRef = graph.importBuffer("object_readback", objectReadback.size(), readbackImport());

    const passes::MixedRealityOutputs out = lighting.add(graph, frame);
    run.shadowed = out.shadowed;
    run.culled = out.culled;
    graph.markOutput(passes::addReadback(graph, "copy_frame", out.frame, frameRef));
    graph.markOutput(passes::addReadback(graph, "copy_phantom_light", *out.phantomLight, lightRef));
    graph.markOutput(passes::addReadback(graph, "copy_object_color", *out.objectColor, objectRef));

    runOneFrame(context, graph.take(), [&](Executor& executor) {
        for (const MeshBuffers& m : meshes) {
            executor.bindBuffer(m.vertexRef.id, m.vertices.handle());
            executor.bindBuffer(m.indexRef.id, m.indices.handle());
        }
        for (size_t o = 0; o < occluders.size(); ++o) executor.bindBuffer(occluderRefs[o].id, occluders[o]->buffer().handle());
        executor.bindBuffer(frame.lightBuffer.id, lightBuffer.handle());
        executor.bindImage(frame.cameraLinear.id, {camera.handle(), camera.view(), camera.info()});
        executor.bindBuffer(frameRef.id, frameReadback.handle());
        executor.bindBuffer(lightRef.id, lightReadback.handle());
        executor.bindBuffer(objectRef.id, objectReadback.handle());
    });
    const auto* rgba = static_cast<const uint8_t*>(frameReadback.mapped());
    run.rgba.assign(rgba, rgba + pixels * 4);
    const auto* sBits = static_cast<const uint16_t*>(lightReadback.mapped());
    run.phantomLight.assign(sBits, sBits + pixels * 4);
    const auto* oBits = static_cast<const uint16_t*>(objectReadback.mapped());
    run.objectColor.assign(oBits, oBits + pixels * 4);
    return run;
}

std::string LightingComparison::describe() const {
    return std::to_string(pixels) + " px (" + std::to_string(phantomPixels) + " phantom, " +
           std::to_string(objectPixels) + " object; shadowed off edges: " + std::to_string(shadowedPhantom) +
           " phantom, " + std::to_string(shadowedObject) + " object), max " + std::to_string(maxLevels) +
           " sRGB levels off edges, " + std::to_string(edgeExcluded) + " edge px excluded, " +
           std::to_string(nonFinite) + " non-finite values";
}

LightingComparison compareLighting(const LightingCaseScene& s, const LightingRun& run) {
    const passes::ShadowView view = shadowView(s.camera);
    const reference::PinholeView pinhole{view.fx, view.fy, view.cx, view.cy, view.width, view.height, view.cameraFromWorld};
    reference::LightingScene scene;
    for (const LightingObject& o : s.objects) scene.surfaces.push_back({&o.mesh, false, glm::dvec3(o.baseColor)});
    for (const scene::Mesh& p : s.phantoms) scene.surfaces.push_back({&p, true, glm::dvec3(1.0)});
    scene.lights = s.lights;
    scene.shadowed = run.shadowed;
    scene.objectAmbient = glm::dvec3(s.objectAmbient);
    const reference::ReferenceLighting lit = reference::referenceLighting(scene, pinhole);
    const auto kind = s.mode.kind == passes::RealCompositeMode::Kind::Brighten ? reference::CompositeKind::Brighten
                                                                                : reference::CompositeKind::DarkenRestore;
    const std::vector<glm::dvec3> expected = reference::referenceComposite(lit, run.camera, kind, s.mode.ambient);

    LightingComparison c;
    c.pixels = expected.size();
    for (size_t i = 0; i < expected.size(); ++i) {
        for (int k = 0; k < 4; ++k) {
            c.nonFinite += finiteHalf(run.phantomLight[4 * i + size_t(k)]) ? 0 : 1;
            c.nonFinite += finiteHalf(run.objectColor[4 * i + size_t(k)]) ? 0 : 1;
        }
        const bool phantom = lit.kind[i] == reference::SurfaceKind::Phantom;
        const bool object = lit.kind[i] == reference::SurfaceKind::Object;
        c.phantomPixels += phantom ? 1 : 0;
        c.objectPixels += object ? 1 : 0;
        if (!lit.edge[i] && lit.anyShadow[i]) (phantom ? c.shadowedPhantom : c.shadowedObject) += (phantom || object) ? 1 : 0;
        int levels = 0, fromCamera = 0;
        for (int k = 0; k < 3; ++k) {
            const int got = int(run.rgba[4 * i + size_t(k)]);
            levels = std::max(levels, std::abs(int(std::lround(srgbEncode(expected[i][k]) * 255.0)) - got));
            fromCamera = std::max(fromCamera, std::abs(int(std::lround(srgbEncode(run.camera[i][k]) * 255.0)) - got));
        }
        if (!object && !lit.edge[i]) c.maxLevelsFromCamera = std::max(c.maxLevelsFromCamera, fromCamera);
        if (levels <= 1) {
            c.maxLevels = std::max(c.maxLevels, levels);
        } else if (lit.edge[i]) {
            ++c.edgeExcluded;
        } else {
            c.maxLevels = std::max(c.maxLevels, levels);
        }
    }
    return c;
}

CaseResult lightingResult(const LightingCaseScene& scene, const LightingRun& run, bool needPhantomShadow,
                          bool needObjectShadow) {
    const LightingComparison c = compareLighting(scene, run);
    CaseResult result;
    result.tolerance = 1.0 / 255.0;
    result.error = c.maxLevels / 255.0;
    result.passed = c.maxLevels <= 1 && c.nonFinite == 0 && (!needPhantomShadow || c.shadowedPhantom > 0) &&
                    (!needObjectShadow || c.shadowedObject > 0);
    result.detail = c.describe();
    return result;
}

LightingCaseScene phantomPlaneScene() {
    LightingCaseScene s;
    s.phantoms = {floorMesh(3.0f)};
    s.objects = {{flatBoxMesh({-0.3f, 0.0f, -0.3f}, {0.3f, 0.6f, 0.3f}), {0.8f, 0.5f, 0.3f}}};
    s.lights = {spotLight({-0.8f, 2.0f, 2.2f}, {0.0f, 0.0f, 0.0f}, {5.0f, 4.6f, 4.0f}, 18.0f, 30.0f),
                pointLight({1.2f, 2.0f, -0.6f}, {2.5f, 2.5f, 3.0f})};
    s.camera.eye = {0.0, 2.2, 3.2};
    s.camera.target = {0.0, 0.2, 0.0};
    return s;
}

}  // namespace phantom::conformance
