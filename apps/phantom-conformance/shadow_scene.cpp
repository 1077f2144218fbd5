#include "apps/phantom-conformance/shadow_scene.h"

#include "engine/reference/shadow_reference.h"
#include "engine/scene/shadow_caster.h"
#include "engine/track/camera_projection.h"
#include "engine/vk/pipelines.h"
#include "passes/readback.h"
#include "passes/shadow_mask.h"
#include "passes/shadow_silhouette.h"
#include "passes/shadow_volume_stencil.h"

#include <cstring>
#include <memory>
#include <stdexcept>

namespace phantom::conformance {

using namespace phantom::graph;

namespace {

constexpr VkFormat kMaskFormat = VK_FORMAT_R8_UNORM;

struct Push {  // positions.vert's block
    glm::mat4 transform;
    glm::vec4 color;
};

glm::dmat4 cameraFromWorld(const ShadowCamera& camera) {
    const glm::dvec3 forward = glm::normalize(camera.target - camera.eye);
    const glm::dvec3 right = glm::normalize(glm::cross(glm::dvec3(0, -1, 0), forward));
    const glm::dvec3 down = glm::cross(forward, right);
    glm::dmat4 m(1.0);
    for (int column = 0; column < 3; ++column) {
        m[column][0] = right[column];
        m[column][1] = down[column];
        m[column][2] = forward[column];
    }
    m[3] = glm::dvec4(-glm::dmat3(m) * camera.eye, 1.0);
    return m;
}

passes::WorldBounds bounds(const scene::Mesh& mesh) {
    passes::WorldBounds box{glm::dvec3(mesh.positions[0]), glm::dvec3(mesh.positions[0])};
    for (const glm::vec3& p : mesh.positions) {
        box.lo = glm::min(box.lo, glm::dvec3(p));
        box.hi = glm::max(box.hi, glm::dvec3(p));
    }
    return box;
}

}  // namespace

VkFormat depthStencilFormat(const vk::Context& context) {
    for (VkFormat format : {VK_FORMAT_D32_SFLOAT_S8_UINT, VK_FORMAT_D24_UNORM_S8_UINT}) {
        VkFormatProperties props;
        vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), format, &props);
        if (props.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT) return format;
    }
    throw std::runtime_error("no depth-stencil format on this device");
}

namespace {

glm::dmat4 projectionOf(const ShadowCamera& camera) {
    const double c[2] = {(camera.width - 1) / 2.0, (camera.height - 1) / 2.0};
    const cv::Matx33d k(camera.focal, 0, c[0], 0, camera.focal, c[1], 0, 0, 1);
    return track::projectionFromIntrinsics(k, int(camera.width), int(camera.height), camera.nearPlane);
}

}  // namespace

glm::mat4 clipFromWorld(const ShadowCamera& camera) {
    return glm::mat4(projectionOf(camera) * cameraFromWorld(camera));
}

passes::CameraState cameraStateOf(const ShadowCamera& camera) {
    return passes::fixedCamera(cameraFromWorld(camera), projectionOf(camera));
}

passes::ShadowView shadowView(const ShadowCamera& camera) {
    passes::ShadowView view;
    view.fx = view.fy = camera.focal;
    view.cx = (camera.width - 1) / 2.0;
    view.cy = (camera.height - 1) / 2.0;
    view.width = camera.width;
    view.height = camera.height;
    view.nearPlane = camera.nearPlane;
    view.cameraFromWorld = cameraFromWorld(camera);
    return view;
}

ShadowMaskRun renderShadowMasks(vk::Context& context, const ShadowScene& sceneDesc,
                                std::optional<passes::StencilMode> forced) {
    const uint32_t width = sceneDesc.camera.width, height = sceneDesc.camera.height;
    const VkFormat format = depthStencilFormat(context);
    const glm::mat4 clip = clipFromWorld(sceneDesc.camera);
    const passes::ShadowView view = shadowView(sceneDesc.camera);

    ShadowMaskRun run;
    std::vector<scene::ShadowCaster> casters;
    std::vector<std::unique_ptr<passes::ShadowOccluder>> occluders;
    std::vector<passes::WorldBounds> occluderBounds;
    std::vector<glm::vec4> triangles;  // every mesh, for the depth pass
    for (size_t m = 0; m < sceneDesc.meshes.size(); ++m) {
        const scene::Mesh& mesh = sceneDesc.meshes[m];
        for (uint32_t index : mesh.indices) triangles.emplace_back(mesh.positions[index], 1.0f);
        scene::ShadowCasterReport report;
        auto caster = scene::buildShadowCaster(mesh, &report);
        run.casterReports.push_back(report.summary("mesh " + std::to_string(m)));
        if (!caster) continue;
        casters.push_back(std::move(*caster));
        const scene::ShadowCaster& c = casters.back();
        occluders.push_back(std::make_unique<passes::ShadowOccluder>(
            context, passes::OccluderArrays{c.positions, c.indices, c.edges, c.edgeFaces}, "occluder" + std::to_string(m)));
        occluderBounds.push_back(bounds(mesh));
    }
    vk::Buffer triangleBuffer(context, {triangles.size() * sizeof(glm::vec4), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                        vk::HostAccess::Upload, {}},
                              "scene_triangles");
    std::memcpy(triangleBuffer.mapped(), triangles.data(), triangles.size() * sizeof(glm::vec4));
    std::vector<vk::Buffer> readbacks;
    for (size_t l = 0; l < sceneDesc.lights.size(); ++l) {
        readbacks.emplace_back(context, vk::BufferInfo{VkDeviceSize{width} * height, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                       vk::HostAccess::Readback, {}},
                               "shadow_mask_readback" + std::to_string(l));
    }

    vk::PipelineLayout depthLayout(context, {}, sizeof(Push), VK_SHADER_STAGE_VERTEX_BIT, "scene_depth.layout");
    vk::GraphicsPipelineDesc depthDesc;
    depthDesc.vertexShader = "positions.vert";
    depthDesc.vertexInput = {sizeof(glm::vec4), {VK_FORMAT_R32G32B32A32_SFLOAT}};
    depthDesc.depthTest = depthDesc.depthWrite = true;
    depthDesc.depthFormat = depthDesc.stencilFormat = format;
    vk::Pipeline depthPipeline(context, depthLayout, depthDesc, "scene_depth");
    passes::ShadowSilhouettePass silhouettes(context);
    passes::ShadowVolumeStencilPass stencil(context, format);
    passes::ShadowMaskPass maskPass(context, format, kMaskFormat);

    GraphBuilder graph;
    ImportDesc storage;
    storage.bufferUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    std::vector<BufferRef> occluderRefs;
    for (const auto& occluder : occluders) {
        occluderRefs.push_back(graph.importBuffer(occluder->name(), occluder->buffer().size(), storage));
    }
    ImportDesc vertexImport;
    vertexImport.bufferUsage = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
    const BufferRef triangleRef = graph.importBuffer("scene_triangles", triangleBuffer.size(), vertexImport);
    std::vector<BufferRef> readbackRefs;
    for (size_t l = 0; l < readbacks.size(); ++l) {
        readbackRefs.push_back(graph.importBuffer("shadow_mask_readback" + std::to_string(l), readbacks[l].size(), readbackImport()));
    }
    const BufferRef cameraState = passes::addCameraStateUpload(graph, cameraStateOf(sceneDesc.camera));
    ImageRef depth = graph.createImage("scene_depth_stencil", {format, width, height, 1, false});
    graph.addPass("scene_depth", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        pass.read(triangleRef, Access::VertexBuffer);
        ClearValue clear{};
        clear.depthStencil = {1.0f, 0};
        depth = pass.write(depth, Access::DepthStencilAttachment, LoadOp::Clear, clear);
        return [&, count = static_cast<uint32_t>(triangles.size())](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, depthPipeline.handle());
            const Push push{clip, glm::vec4(1.0f)};
            vkCmdPushConstants(ctx.cmd, depthLayout.handle(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);
            const VkBuffer buffer = ctx.buffer(triangleRef);
            const VkDeviceSize offset = 0;
            vkCmdBindVertexBuffers(ctx.cmd, 0, 1, &buffer, &offset);
            vkCmdDraw(ctx.cmd, count, 1, 0, 0);
        };
    });
    for (size_t l = 0; l < sceneDesc.lights.size(); ++l) {
        const passes::ShadowLight& light = sceneDesc.lights[l];
        const passes::StencilMode mode = passes::chooseStencilMode(view, light, occluderBounds, forced);
        run.modes.push_back(mode);
        std::vector<passes::ShadowVolume> volumes;
        for (size_t o = 0; o < occluders.size(); ++o) {
            volumes.push_back(silhouettes.add(graph, "light" + std::to_string(l) + "." + occluders[o]->name(),
                                              occluderRefs[o], *occluders[o], light, glm::mat4(1.0f),
                                              mode == passes::StencilMode::ZFail));
        }
        const std::string name = "light" + std::to_string(l);
        run.scissors.push_back(passes::lightScissor(view, light));
        depth = stencil.add(graph, name, depth, volumes, cameraState, mode, run.scissors.back(), true);
        ImageRef mask = graph.createImage("shadow_mask." + name, {kMaskFormat, width, height, 1, false});
        mask = maskPass.add(graph, name, depth, mask);
        graph.markOutput(passes::addReadback(graph, "copy_shadow_mask." + name, mask, readbackRefs[l]));
    }
    runOneFrame(context, graph.take(), [&](Executor& executor) {
        for (size_t o = 0; o < occluders.size(); ++o) executor.bindBuffer(occluderRefs[o].id, occluders[o]->buffer().handle());
        executor.bindBuffer(triangleRef.id, triangleBuffer.handle());
        for (size_t l = 0; l < readbacks.size(); ++l) executor.bindBuffer(readbackRefs[l].id, readbacks[l].handle());
    });
    for (const vk::Buffer& readback : readbacks) {
        const auto* bytes = static_cast<const uint8_t*>(readback.mapped());
        run.masks.emplace_back(bytes, bytes + size_t{width} * height);
    }
    return run;
}

std::string MaskComparison::describe() const {
    std::string text = std::to_string(surface) + " surface px (" + std::to_string(shadowed) + " shadowed), " +
                       std::to_string(differ) + " differ (" + std::to_string(offEdge) + " off a shadow edge)";
    if (outsideScissor > 0) {
        text += ", " + std::to_string(outsideScissor) + " outside the scissor (" +
                std::to_string(referenceShadowedOutsideScissor) + " shadowed if the range were ignored, " +
                std::to_string(shadowedOutsideScissor) + " touched)";
    }
    return text;
}

MaskComparison compareWithReference(const ShadowScene& scene, size_t light, const std::vector<uint8_t>& mask,
                                    const passes::PixelRect& scissor) {
    const passes::ShadowView view = shadowView(scene.camera);
    const reference::PinholeView pinhole{view.fx, view.fy, view.cx, view.cy, view.width, view.height, view.cameraFromWorld};
    const passes::ShadowLight& l = scene.lights[light];
    const reference::ReferenceLight referenceLight{glm::dvec3(l.vector), l.kind == passes::ShadowLight::Kind::Directional};
    std::vector<const scene::Mesh*> meshes;
    for (const scene::Mesh& m : scene.meshes) meshes.push_back(&m);
    const reference::ReferenceShadowMask expected = reference::referenceShadowMask(meshes, pinhole, referenceLight);
    const std::vector<uint8_t> edge = reference::shadowEdgePixels(expected);
    MaskComparison result;
    for (size_t i = 0; i < expected.state.size(); ++i) {
        if (expected.state[i] == reference::PixelState::NoSurface) continue;
        const auto x = static_cast<int64_t>(i % view.width), y = static_cast<int64_t>(i / view.width);
        if (x < scissor.x || y < scissor.y || x >= scissor.x + int64_t{scissor.width} ||
            y >= scissor.y + int64_t{scissor.height}) {
            ++result.outsideScissor;
            result.shadowedOutsideScissor += mask[i] < 128 ? 1 : 0;
            result.referenceShadowedOutsideScissor += expected.state[i] == reference::PixelState::Shadowed ? 1 : 0;
            continue;
        }
        ++result.surface;
        const bool shadowed = expected.state[i] == reference::PixelState::Shadowed;
        result.shadowed += shadowed ? 1 : 0;
        if ((mask[i] < 128) == shadowed) continue;
        ++result.differ;
        result.offEdge += edge[i] ? 0 : 1;
    }
    return result;
}

CaseResult shadowMaskResult(const ShadowScene& scene, const ShadowMaskRun& run,
                            std::optional<passes::StencilMode> expectedMode) {
    CaseResult result;
    result.tolerance = 0.005;
    result.passed = true;
    for (size_t l = 0; l < scene.lights.size(); ++l) {
        const MaskComparison c = compareWithReference(scene, l, run.masks[l], run.scissors[l]);
        const bool modeOk = !expectedMode || run.modes[l] == *expectedMode;
        const bool ok = modeOk && c.shadowed > 0 && c.shadowed < c.surface && c.offEdge == 0 &&
                        c.shadowedOutsideScissor == 0 &&
                        c.equalFraction() >= 1.0 - result.tolerance;
        result.passed = result.passed && ok;
        result.error = std::max(result.error, 1.0 - c.equalFraction());
        if (!result.detail.empty()) result.detail += "; ";
        result.detail += "light " + std::to_string(l) +
                         (run.modes[l] == passes::StencilMode::ZPass ? " z-pass: " : " z-fail: ") + c.describe();
        if (!modeOk) result.detail += " (the wrong mode was chosen)";
    }
    return result;
}

}  // namespace phantom::conformance
