// A probe from the live camera (issue 13, point 3), end to end: the Uffizi probe reflected by a
// mirror ball, rendered by Embree ray casts against the analytic sphere (engine/reference) through
// a pinhole camera that looks at the ball from an oblique pose, with the environment turned so
// that the probe's +y is the world's +z; the linear image stored as sRGB 8-bit scaled into range,
// then unwrapped on the GPU (sRGB decode, exposure compensation undoing the scale, the ball's rim
// beyond 80 degrees not read) and projected on the async lane. The 9 coefficients must match the
// CPU projection of the probe file itself within 3% of L00: geometry, orientation and colour.
#include "apps/phantom-conformance/cases.h"
#include "engine/reference/mirror_ball_reference.h"
#include "engine/sh/probe_io.h"
#include "engine/track/camera_projection.h"
#include "engine/vk/one_shot.h"
#include "passes/camera_state.h"
#include "passes/mirror_ball_unwrap.h"
#include "passes/sh_projection.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace phantom::conformance {

using namespace phantom::graph;

namespace {

constexpr uint32_t kSize = 400;
constexpr int kBands = 3;

uint8_t srgbByte(double linear) {
    const double c = std::clamp(linear, 0.0, 1.0);
    const double encoded = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
    return static_cast<uint8_t>(std::lround(encoded * 255.0));
}

// The camera: 2.5 ball radii off-axis, looking at the ball from above and to one side.
glm::dmat4 cameraFromWorld(const glm::dvec3& eye, const glm::dvec3& target) {
    const glm::dvec3 forward = glm::normalize(target - eye);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(0, 0, 1)));
    const glm::dvec3 down = glm::cross(forward, right);
    glm::dmat4 worldFromCamera(1.0);
    worldFromCamera[0] = glm::dvec4(right, 0);
    worldFromCamera[1] = glm::dvec4(down, 0);
    worldFromCamera[2] = glm::dvec4(forward, 0);
    worldFromCamera[3] = glm::dvec4(eye, 1);
    return glm::inverse(worldFromCamera);
}

}  // namespace

CaseResult runMirrorBallUnwrapRecoversProbe(vk::Context& context) {
    const sh::Probe probe = sh::loadProbe(caseDataDirectory() / "hdr" / "probulator_uffizi.hdr");
    const sh::ShRgb expected = sh::project(probe, kBands);

    reference::ReferenceMirrorBall ball;
    ball.centre = {0.1, 0.2, 0.05};
    ball.radius = 0.06;
    // The probe frame's +y (up) is the world's +z, its +z the world's -y: a quarter turn about x.
    ball.worldFromProbe = glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(90.0), glm::dvec3(1, 0, 0)));
    reference::PinholeView view;
    view.width = view.height = kSize;
    view.fx = view.fy = 700.0;
    view.cx = view.cy = (kSize - 1) / 2.0;
    view.cameraFromWorld = cameraFromWorld(ball.centre + glm::dvec3(0.25, -0.3, 0.2), ball.centre);
    const std::vector<float> linear = reference::renderMirrorBall(view, ball, probe);

    const double brightest = std::max(1e-6, static_cast<double>(*std::max_element(linear.begin(), linear.end())));
    std::vector<uint8_t> rgba(size_t{kSize} * kSize * 4, 255);
    for (size_t i = 0; i < size_t{kSize} * kSize; ++i) {
        for (int c = 0; c < 3; ++c) rgba[4 * i + c] = srgbByte(linear[3 * i + c] / brightest);
    }
    vk::Image camera(context, {VK_FORMAT_R8G8B8A8_SRGB, kSize, kSize, 1, 1, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, {}},
                     "mirror_ball_camera");
    vk::uploadImageOnce(context, camera, std::as_bytes(std::span(rgba)), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);

    passes::MirrorBall settings;
    settings.centre = ball.centre;
    settings.radius = ball.radius;
    settings.worldFromProbe = ball.worldFromProbe;
    settings.exposure = brightest;
    settings.maxRimAngleDegrees = 80.0;
    cv::Matx33d k(view.fx, 0, view.cx, 0, view.fy, view.cy, 0, 0, 1);
    const glm::dmat4 clipFromView = track::projectionFromIntrinsics(k, kSize, kSize, 0.01);

    const VkDeviceSize bytes = 16 * passes::ShProjectionPass::kMaxBands * passes::ShProjectionPass::kMaxBands;
    vk::Buffer coefficients(context, {bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::HostAccess::Readback, {}}, "coefficients");
    passes::MirrorBallUnwrapPass unwrap(context);
    passes::ShProjectionPass projection(context, 2, passes::ShProjectionPass::Refresh::FrameOfChange);
    projection.probeChanged();
    GraphBuilder graph;
    ImportDesc cameraImport;
    cameraImport.imageUsage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    cameraImport.initial = {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE};
    const ImageRef cameraRef = graph.importImage("camera", {VK_FORMAT_R8G8B8A8_SRGB, kSize, kSize, 1, false}, cameraImport);
    ImportDesc coefficientImport;
    coefficientImport.bufferUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    coefficientImport.initial = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};
    coefficientImport.final = ExternalState{VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
    const BufferRef coefficientRef = graph.importBuffer("coefficients", bytes, coefficientImport);
    const BufferRef cameraState = passes::addCameraStateUpload(graph, passes::fixedCamera(view.cameraFromWorld, clipFromView));
    const ImageRef latLong = unwrap.add(graph, cameraRef, cameraState, settings, true);
    graph.markOutput(projection.add(graph, latLong, coefficientRef, settings.width, settings.height, kBands,
                                    passes::ShProjectionPass::Pixels::Centred));
    runOneFrame(context, graph.take(), [&](Executor& executor) {
        executor.bindImage(cameraRef.id, {camera.handle(), camera.view(), camera.info()});
        executor.bindBuffer(coefficientRef.id, coefficients.handle());
    });

    const auto* values = static_cast<const float*>(coefficients.mapped());
    const double l00 = expected.coefficients[0].y;
    double worst = 0;
    for (size_t c = 0; c < expected.coefficients.size(); ++c) {
        for (int channel = 0; channel < 3; ++channel) {
            worst = std::max(worst, std::abs(values[4 * c + channel] - expected.coefficients[c][channel]) / l00);
        }
    }
    CaseResult result;
    result.error = worst;
    result.tolerance = 0.03;
    result.passed = projection.projections() == 1 && worst <= result.tolerance;
    result.detail = "Uffizi on a " + std::to_string(kSize) + "x" + std::to_string(kSize) + " Embree mirror ball, 9 coefficients: " +
                    std::to_string(worst) + " of L00 (L00 green " + std::to_string(values[1]) + " against " + std::to_string(l00) + ")";
    return result;
}

}  // namespace phantom::conformance
