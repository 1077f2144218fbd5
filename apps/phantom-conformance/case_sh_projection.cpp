// Live-probe projection on the GPU against the CPU projection (double, engine/sh) of the same
// real probe, and the change rule: over five frames with two in flight and one probe change,
// exactly three projections are recorded (each slot once for the first version, then the slot of
// the frame after the change), and every slot's coefficients match the CPU.
#include "apps/phantom-conformance/cases.h"
#include "engine/sh/probe_io.h"
#include "engine/vk/one_shot.h"
#include "passes/sh_projection.h"

#include <algorithm>

namespace phantom::conformance {

using namespace phantom::graph;

CaseResult runShProjectionGpuMatchesCpu(vk::Context& context) {
    const int bands = 4;
    const sh::Probe probe = sh::loadProbe(caseDataDirectory() / "hdr" / "openexr_KernerEnvLatLong.exr");
    const sh::ShRgb reference = sh::project(probe, bands);
    std::vector<float> rgba(size_t{probe.width} * probe.height * 4);
    for (size_t i = 0; i < size_t{probe.width} * probe.height; ++i) {
        std::copy_n(&probe.rgb[3 * i], 3, &rgba[4 * i]);
        rgba[4 * i + 3] = 1.0f;
    }
    vk::Image image(context, {VK_FORMAT_R32G32B32A32_SFLOAT, probe.width, probe.height, 1, 1,
                              VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, {}},
                    "probe");
    vk::uploadImageOnce(context, image, std::as_bytes(std::span(rgba)), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    const VkDeviceSize bytes = 16 * passes::ShProjectionPass::kMaxBands * passes::ShProjectionPass::kMaxBands;
    std::vector<vk::Buffer> slots;
    for (int i = 0; i < 2; ++i) {
        slots.emplace_back(context, vk::BufferInfo{bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::HostAccess::Readback, {}},
                           "coefficients#" + std::to_string(i));
    }

    passes::ShProjectionPass projection(context, 2);
    GraphBuilder graph;
    ImportDesc probeImport;
    probeImport.imageUsage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    probeImport.initial = {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE};
    ImportDesc coefficientImport;
    coefficientImport.bufferUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    coefficientImport.initial = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};
    coefficientImport.final = ExternalState{VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
    const ImageRef probeRef =
        graph.importImage("probe", {VK_FORMAT_R32G32B32A32_SFLOAT, probe.width, probe.height, 1, false}, probeImport);
    const BufferRef coefficientRef = graph.importBuffer("coefficients", bytes, coefficientImport);
    graph.markOutput(projection.add(graph, probeRef, coefficientRef, probe.width, probe.height, bands));

    Executor executor(context, 2);
    executor.setGraph(graph.take());
    for (int frame = 0; frame < 5; ++frame) {
        if (frame == 4) projection.probeChanged();
        const uint32_t slot = executor.beginFrame();
        executor.bindImage(probeRef.id, {image.handle(), image.view(), image.info()});
        executor.bindBuffer(coefficientRef.id, slots[slot].handle());
        executor.submitFrame();
    }
    executor.finish();

    double worst = 0;
    const double l00 = reference.coefficients[0].y;
    for (const vk::Buffer& slot : slots) {
        const auto* values = static_cast<const float*>(slot.mapped());
        for (size_t c = 0; c < reference.coefficients.size(); ++c) {
            for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(values[4 * c + k] - reference.coefficients[c][k]) / l00);
        }
    }
    CaseResult result;
    result.error = worst;
    result.tolerance = 1e-4;
    result.passed = worst <= result.tolerance && projection.projections() == 3;
    result.detail = std::to_string(probe.width) + "x" + std::to_string(probe.height) + " probe, " + std::to_string(bands) +
                    " bands, error relative to L00; " + std::to_string(projection.projections()) +
                    " projections in 5 frames (3 expected)";
    return result;
}

}  // namespace phantom::conformance
