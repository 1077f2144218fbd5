// A live probe's light over time (issue 13, point 3): a lat-long sequence (probe.input's path) of
// the Uffizi probe at a quarter of its radiance, then, from frame 5, at full radiance (a lamp
// switched on), projected on the async lane every frame and smoothed with tau = 4 frames. While
// the probe is constant the smoothed coefficients are the CPU projection of the file (the file
// path's light) within 1e-4 of L00; after the step, L00 is within 5% of the step exactly from the
// documented frame (ShSmoothingPass::framesToWithin5Percent) on, and not one frame earlier.
#include "apps/phantom-conformance/cases.h"
#include "engine/sh/probe_io.h"
#include "engine/vk/one_shot.h"
#include "passes/sh_projection.h"
#include "passes/sh_smoothing.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace phantom::conformance {

using namespace phantom::graph;

namespace {

constexpr int kBands = 3;
constexpr uint32_t kStepFrame = 5;
constexpr double kTimeConstantFrames = 4.0;
constexpr double kDim = 0.25;

vk::Image uploadProbe(vk::Context& context, const sh::Probe& probe, float scale, const std::string& name) {
    std::vector<float> rgba(size_t{probe.width} * probe.height * 4, 1.0f);
    for (size_t i = 0; i < size_t{probe.width} * probe.height; ++i) {
        for (int c = 0; c < 3; ++c) rgba[4 * i + c] = probe.rgb[3 * i + c] * scale;
    }
    vk::Image image(context, {VK_FORMAT_R32G32B32A32_SFLOAT, probe.width, probe.height, 1, 1,
                              VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, {}},
                    name);
    vk::uploadImageOnce(context, image, std::as_bytes(std::span(rgba)), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    return image;
}

}  // namespace

CaseResult runLiveProbeSmoothingStep(vk::Context& context) {
    const sh::Probe probe = sh::loadProbe(caseDataDirectory() / "hdr" / "probulator_uffizi.hdr");
    const sh::ShRgb file = sh::project(probe, kBands);
    const vk::Image dim = uploadProbe(context, probe, static_cast<float>(kDim), "probe_dim");
    const vk::Image lit = uploadProbe(context, probe, 1.0f, "probe_lit");
    const uint32_t documented = passes::ShSmoothingPass::framesToWithin5Percent(kTimeConstantFrames);
    const uint32_t frames = kStepFrame + documented + 2;

    vk::Buffer state(context, {passes::ShSmoothingPass::kStateBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::HostAccess::Upload, {}},
                     "live_sh_state");
    std::memset(state.mapped(), 0, passes::ShSmoothingPass::kStateBytes);
    std::vector<vk::Buffer> smoothed;
    for (int i = 0; i < 2; ++i) {
        smoothed.emplace_back(context, vk::BufferInfo{passes::ShSmoothingPass::kCoefficientBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                                      vk::HostAccess::Readback, {}},
                              "live_sh#" + std::to_string(i));
    }
    passes::ShProjectionPass projection(context, 2, passes::ShProjectionPass::Refresh::FrameOfChange);
    passes::ShSmoothingPass smoothing(context);
    Executor executor(context, 2);
    ImageRef probeRef;
    BufferRef stateRef, smoothedRef;
    auto build = [&] {
        GraphBuilder graph;
        ImportDesc probeImport;
        probeImport.imageUsage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
        probeImport.initial = {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE};
        probeRef = graph.importImage("probe", {VK_FORMAT_R32G32B32A32_SFLOAT, probe.width, probe.height, 1, false}, probeImport);
        ImportDesc readback;
        readback.bufferUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
        readback.initial = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
        readback.final = ExternalState{VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
        smoothedRef = graph.importBuffer("live_sh", passes::ShSmoothingPass::kCoefficientBytes, readback);
        stateRef = graph.importBuffer("live_sh_state", passes::ShSmoothingPass::kStateBytes, passes::ShSmoothingPass::stateImport());
        const BufferRef measured = projection.add(graph, probeRef, graph.createBuffer("live_sh_measured", passes::ShSmoothingPass::kCoefficientBytes),
                                                  probe.width, probe.height, kBands, passes::ShProjectionPass::Pixels::Centred);
        graph.markOutput(smoothing.add(graph, measured, stateRef, smoothedRef, kBands, kTimeConstantFrames, true));
        return graph.take();
    };
    executor.setGraph(build());

    double constantError = 0;
    bool stepAsDocumented = true;
    std::string detail;
    const double dimL00 = kDim * file.coefficients[0].y, litL00 = file.coefficients[0].y;
    for (uint32_t frame = 0; frame < frames; ++frame) {
        projection.probeChanged();  // a new frame of the sequence every frame
        executor.updateGraph(build());
        const uint32_t slot = executor.beginFrame();
        const vk::Image& image = frame < kStepFrame ? dim : lit;
        executor.bindImage(probeRef.id, {image.handle(), image.view(), image.info()});
        executor.bindBuffer(stateRef.id, state.handle());
        executor.bindBuffer(smoothedRef.id, smoothed[slot].handle());
        executor.submitFrame();
        executor.finish();
        const auto* values = static_cast<const float*>(smoothed[slot].mapped());
        if (frame < kStepFrame) {
            for (size_t c = 0; c < file.coefficients.size(); ++c) {
                for (int k = 0; k < 3; ++k) {
                    constantError = std::max(constantError, std::abs(values[4 * c + k] - kDim * file.coefficients[c][k]) / dimL00);
                }
            }
            continue;
        }
        // The step's remaining fraction after the frames from the change up to this one.
        const uint32_t framesSince = frame - kStepFrame + 1;
        const double remaining = (litL00 - values[1]) / (litL00 - dimL00);
        const bool within = std::abs(remaining) <= 0.05;
        if (within != (framesSince >= documented)) stepAsDocumented = false;
        detail += (detail.empty() ? "" : " ") + std::to_string(remaining).substr(0, 5);
    }
    CaseResult result;
    result.error = constantError;
    result.tolerance = 1e-4;
    result.passed = constantError <= result.tolerance && stepAsDocumented;
    result.detail = "constant probe against the file's projection: " + std::to_string(constantError) +
                    " of L00; step remaining per frame: " + detail + " (within 5% from frame " + std::to_string(documented) +
                    (stepAsDocumented ? ", as documented)" : ", NOT as documented)");
    return result;
}

}  // namespace phantom::conformance
