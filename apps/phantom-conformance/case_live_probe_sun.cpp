// The sun of a live probe (issue 13, point 5): a sky with a hard sun 2.5 degrees in radius,
// reflected by an Embree-rendered mirror ball (HDR camera image, so the sun is not clipped),
// unwrapped on the GPU and read back; the sun extraction (engine/sh/irradiance.h) on the unwrapped
// probe must find the sun's direction within 1 degree, and the directional light it becomes must
// cast, through the stencil shadow volumes, the shadow that the Embree reference casts with the
// known direction (the directional shadow case's box and floor, same tolerance).
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/shadow_scene.h"
#include "engine/reference/mirror_ball_reference.h"
#include "engine/sh/irradiance.h"
#include "engine/track/camera_projection.h"
#include "engine/vk/one_shot.h"
#include "passes/camera_state.h"
#include "passes/mirror_ball_unwrap.h"
#include "passes/readback.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace phantom::conformance {

using namespace phantom::graph;

namespace {

constexpr uint32_t kCameraSize = 400;
constexpr double kSunRadiusDegrees = 2.5;
constexpr double kSunThreshold = 20.0;  // times the median luminance

const glm::dvec3 kTowardsSun = glm::normalize(glm::dvec3(-0.4, 1.0, -0.25));

sh::Probe sunnySky() {
    sh::Probe sky;
    sky.source = "sunny sky";
    sky.width = 512;
    sky.height = 256;
    sky.latLongPixels = sh::LatLongPixels::Centred;
    sky.rgb.resize(size_t{sky.width} * sky.height * 3);
    const double cosSun = std::cos(kSunRadiusDegrees * std::numbers::pi / 180.0);
    for (uint32_t y = 0; y < sky.height; ++y) {
        for (uint32_t x = 0; x < sky.width; ++x) {
            const glm::dvec3 d = sh::latLongDirection(x, y, sky.width, sky.height, sky.latLongPixels);
            const glm::dvec3 colour = glm::dot(d, kTowardsSun) >= cosSun ? glm::dvec3(4000.0, 3800.0, 3500.0)
                                                                         : glm::dvec3(0.3, 0.4, 0.6) * (1.2 + 0.6 * d.y);
            for (int c = 0; c < 3; ++c) sky.rgb[3 * (size_t{y} * sky.width + x) + c] = static_cast<float>(colour[c]);
        }
    }
    return sky;
}

}  // namespace

CaseResult runLiveProbeSunCastsShadow(vk::Context& context) {
    const sh::Probe sky = sunnySky();
    reference::ReferenceMirrorBall ball;
    ball.centre = {0.0, 0.5, 2.0};
    ball.radius = 0.07;
    reference::PinholeView view;
    view.width = view.height = kCameraSize;
    view.fx = view.fy = 900.0;
    view.cx = view.cy = (kCameraSize - 1) / 2.0;
    {
        const glm::dvec3 eye = ball.centre + 0.45 * glm::normalize(glm::dvec3(0.2, 0.5, 1.0));
        const glm::dvec3 forward = glm::normalize(ball.centre - eye);
        const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(0, -1, 0)));
        glm::dmat4 worldFromCamera(1.0);
        worldFromCamera[0] = glm::dvec4(right, 0);
        worldFromCamera[1] = glm::dvec4(glm::cross(forward, right), 0);
        worldFromCamera[2] = glm::dvec4(forward, 0);
        worldFromCamera[3] = glm::dvec4(eye, 1);
        view.cameraFromWorld = glm::inverse(worldFromCamera);
    }
    const std::vector<float> linear = reference::renderMirrorBall(view, ball, sky);
    std::vector<float> rgba(size_t{kCameraSize} * kCameraSize * 4, 1.0f);
    for (size_t i = 0; i < size_t{kCameraSize} * kCameraSize; ++i) {
        for (int c = 0; c < 3; ++c) rgba[4 * i + c] = linear[3 * i + c];
    }
    vk::Image camera(context, {VK_FORMAT_R32G32B32A32_SFLOAT, kCameraSize, kCameraSize, 1, 1,
                               VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, {}},
                     "sun_ball_camera");
    vk::uploadImageOnce(context, camera, std::as_bytes(std::span(rgba)), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);

    passes::MirrorBall settings;
    settings.centre = ball.centre;
    settings.radius = ball.radius;
    settings.width = 256;
    settings.height = 128;
    const VkDeviceSize bytes = VkDeviceSize{settings.width} * settings.height * 16;
    vk::Buffer readback(context, {bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::HostAccess::Readback, {}}, "unwrapped");
    passes::MirrorBallUnwrapPass unwrap(context);
    GraphBuilder graph;
    ImportDesc cameraImport;
    cameraImport.imageUsage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    cameraImport.initial = {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE};
    const ImageRef cameraRef =
        graph.importImage("camera", {VK_FORMAT_R32G32B32A32_SFLOAT, kCameraSize, kCameraSize, 1, false}, cameraImport);
    const BufferRef readbackRef = graph.importBuffer("unwrapped", bytes, readbackImport());
    const cv::Matx33d k(view.fx, 0, view.cx, 0, view.fy, view.cy, 0, 0, 1);
    const BufferRef cameraState = passes::addCameraStateUpload(
        graph, passes::fixedCamera(view.cameraFromWorld, track::projectionFromIntrinsics(k, kCameraSize, kCameraSize, 0.01)));
    const ImageRef latLong = unwrap.add(graph, cameraRef, cameraState, settings, true);
    graph.markOutput(passes::addReadback(graph, "unwrapped_readback", latLong, readbackRef));
    runOneFrame(context, graph.take(), [&](Executor& executor) {
        executor.bindImage(cameraRef.id, {camera.handle(), camera.view(), camera.info()});
        executor.bindBuffer(readbackRef.id, readback.handle());
    });

    sh::Probe unwrapped;
    unwrapped.source = "unwrapped mirror ball";
    unwrapped.width = settings.width;
    unwrapped.height = settings.height;
    unwrapped.latLongPixels = sh::LatLongPixels::Centred;
    const auto* texels = static_cast<const float*>(readback.mapped());
    for (size_t i = 0; i < size_t{settings.width} * settings.height; ++i) {
        for (int c = 0; c < 3; ++c) unwrapped.rgb.push_back(texels[4 * i + c]);
    }
    const std::optional<sh::DirectionalLight> sun = sh::extractSun(unwrapped, kSunThreshold);
    CaseResult result;
    result.tolerance = 1.0;
    if (!sun) {
        result.error = 180.0;
        result.detail = "no sun found in the unwrapped probe";
        return result;
    }
    const glm::dvec3 found = settings.worldFromProbe * sun->direction;
    const double degrees = std::acos(std::clamp(glm::dot(glm::normalize(found), kTowardsSun), -1.0, 1.0)) * 180.0 / std::numbers::pi;

    ShadowScene known;
    known.meshes = {floorMesh(6.0f), boxMesh({-0.5f, 0.5f, -0.5f}, {0.5f, 1.3f, 0.5f})};
    known.camera.eye = {2.5, 3.0, 4.0};
    known.camera.target = {0.0, 0.5, 0.0};
    known.lights = {{passes::ShadowLight::Kind::Directional, glm::vec3(-kTowardsSun), 0.0f}};
    ShadowScene extracted = known;
    extracted.lights = {{passes::ShadowLight::Kind::Directional, glm::vec3(-found), 0.0f}};
    const CaseResult shadow = shadowMaskResult(known, renderShadowMasks(context, extracted), std::nullopt);

    result.error = degrees;
    result.passed = degrees <= result.tolerance && shadow.passed;
    result.detail = "sun found " + std::to_string(degrees) + " degrees from the known one (" + std::to_string(sun->pixels) +
                    " texels); its shadow against the reference with the known direction: " + shadow.detail;
    return result;
}

}  // namespace phantom::conformance
