// Live-probe projection on the GPU against the CPU projection (double, engine/sh) of the same
// real probes, one in each lat-long convention (Kerner: OpenEXR's, 4 bands; Uffizi: centred, 8
// bands), and the change rule: over five frames with two in flight and one probe change, exactly
// three projections are recorded (each slot once for the first version, then the slot of the frame
// after the change), and every slot's coefficients match the CPU.
#include "apps/phantom-conformance/cases.h"
#include "engine/sh/probe_io.h"
#include "engine/vk/one_shot.h"
#include "passes/sh_projection.h"

#include <algorithm>

namespace phantom::conformance {

using namespace phantom::graph;

namespace {

struct Projected {
    double error = 0;  // largest difference relative to L00
    uint64_t projections = 0;
};

Projected projectOnGpu(vk::Context& context, const std::string& file, int bands) {
    const sh::Probe probe = sh::loadProbe(caseDataDirectory() / "hdr" / file);
    const sh::ShRgb reference = sh::projectTexels(probe, bands);
    const auto pixels = probe.latLongPixels == sh::LatLongPixels::Centred ? passes::ShProjectionPass::Pixels::Centred
                                                                         : passes::ShProjectionPass::Pixels::OpenExr;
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
    graph.markOutput(projection.add(graph, probeRef, coefficientRef, probe.width, probe.height, static_cast<uint32_t>(bands), pixels));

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
    return {worst, projection.projections()};
}

}  // namespace

CaseResult runShProjectionGpuMatchesCpu(vk::Context& context) {
    const Projected kerner = projectOnGpu(context, "openexr_KernerEnvLatLong.exr", 4);
    const Projected uffizi = projectOnGpu(context, "probulator_uffizi.hdr", 8);
    CaseResult result;
    result.error = std::max(kerner.error, uffizi.error);
    result.tolerance = 1e-4;
    result.passed = result.error <= result.tolerance && kerner.projections == 3 && uffizi.projections == 3;
    result.detail = "Kerner 1024x512 (openexr) 4 bands: " + std::to_string(kerner.error) + ", Uffizi 256x128 (centred) 8 bands: " +
                    std::to_string(uffizi.error) + " of L00; projections in 5 frames " + std::to_string(kerner.projections) +
                    " and " + std::to_string(uffizi.projections) + " (3 expected)";
    return result;
}

}  // namespace phantom::conformance
