// An object's light from a live probe among file probes (issue 13, point 4), on the GPU: an object
// moving in 9 steps from a file probe to the live probe (and one with the live probe on top of the
// file probe), its placement record written per position and the GPU's blend read back, against
// the CPU blend of every probe's content at the object's position turned into its frame
// (engine/sh/probe_blend.h, rotation.h). At the file probe the light is the file probe's, at the
// live probe the live one's, halfway their mean; no NaN where the probes coincide.
#include "apps/phantom-conformance/cases.h"
#include "engine/sh/live_placement.h"
#include "engine/sh/probe_io.h"
#include "engine/sh/rotation.h"
#include "passes/sh_placement.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace phantom::conformance {

using namespace phantom::graph;

namespace {

constexpr int kBands = 3;

struct Placed {
    double error = 0;  // of L00
    bool finite = true;
};

Placed placeOnGpu(vk::Context& context, const std::vector<sh::PlacedSh>& files, const sh::ShRgb& live, const glm::dvec3& livePosition,
                  const glm::dmat3& worldFromLive, const glm::dmat4& worldFromModel) {
    const sh::LiveShare share = sh::liveShare(files, livePosition, worldFromLive, worldFromModel, kBands);
    passes::GpuShPlacement record;
    for (size_t i = 0; i < share.rotation.size(); ++i) record.rotation[i] = static_cast<float>(share.rotation[i]);
    for (size_t c = 0; c < share.fixedShare.coefficients.size(); ++c) record.fixedShare[c] = glm::vec4(glm::vec3(share.fixedShare.coefficients[c]), 0);
    record.weight.x = static_cast<float>(share.weight);
    vk::Buffer placement(context, {sizeof(record), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::HostAccess::Upload, {}}, "placement");
    std::memcpy(placement.mapped(), &record, sizeof(record));
    std::vector<glm::vec4> liveGpu;
    for (const glm::dvec3& c : live.coefficients) liveGpu.emplace_back(glm::vec3(c), 0.0f);
    vk::Buffer liveBuffer(context, {passes::ShPlacementPass::kLightingBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::HostAccess::Upload, {}}, "live");
    std::memcpy(liveBuffer.mapped(), liveGpu.data(), liveGpu.size() * sizeof(glm::vec4));
    vk::Buffer out(context, {passes::ShPlacementPass::kLightingBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::HostAccess::Readback, {}}, "out");

    passes::ShPlacementPass pass(context);
    GraphBuilder graph;
    ImportDesc hostWritten;
    hostWritten.bufferUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    hostWritten.initial = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_WRITE_BIT};
    const BufferRef liveRef = graph.importBuffer("live", passes::ShPlacementPass::kLightingBytes, hostWritten);
    const BufferRef recordRef = passes::ShPlacementPass::importPlacement(graph, "object.live_share");
    ImportDesc readback;
    readback.bufferUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    readback.final = ExternalState{VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
    const BufferRef outRef = graph.importBuffer("object.lighting", passes::ShPlacementPass::kLightingBytes, readback);
    graph.markOutput(pass.add(graph, "object", liveRef, recordRef, outRef, kBands));
    runOneFrame(context, graph.take(), [&](Executor& executor) {
        executor.bindBuffer(liveRef.id, liveBuffer.handle());
        executor.bindBuffer(recordRef.id, placement.handle());
        executor.bindBuffer(outRef.id, out.handle());
    });

    std::vector<sh::PlacedSh> all = files;
    all.push_back({livePosition, sh::rotate(live, worldFromLive)});
    const glm::dvec3 position(worldFromModel[3]);
    const sh::ShRgb expected = sh::rotate(sh::blendProbes(all, position), glm::transpose(glm::dmat3(worldFromModel)));
    const auto* values = static_cast<const float*>(out.mapped());
    Placed result;
    const double l00 = std::max(std::abs(expected.coefficients[0].y), 1e-9);
    for (size_t c = 0; c < expected.coefficients.size(); ++c) {
        for (int k = 0; k < 3; ++k) {
            result.finite = result.finite && std::isfinite(values[4 * c + k]);
            result.error = std::max(result.error, std::abs(values[4 * c + k] - expected.coefficients[c][k]) / l00);
        }
    }
    return result;
}

}  // namespace

CaseResult runShPlacementMatchesCpuBlend(vk::Context& context) {
    const sh::Probe uffizi = sh::loadProbe(caseDataDirectory() / "hdr" / "probulator_uffizi.hdr");
    const sh::ShRgb fileSh = sh::project(uffizi, kBands);
    sh::ShRgb liveSh = sh::rotate(fileSh, glm::dmat3(glm::rotate(glm::dmat4(1.0), 2.0, glm::dvec3(0, 1, 0))));
    for (glm::dvec3& c : liveSh.coefficients) c *= glm::dvec3(2.0, 1.5, 0.5);
    const std::vector<sh::PlacedSh> files{{glm::dvec3(0.0, 0.0, 0.0), fileSh}};
    const glm::dvec3 livePosition(1.0, 0.5, 0.0);
    const glm::dmat3 worldFromLive(glm::rotate(glm::dmat4(1.0), 0.6, glm::dvec3(1, 0, 0)));
    CaseResult result;
    result.tolerance = 1e-5;
    bool finite = true;
    for (int step = 0; step <= 8; ++step) {
        const glm::dvec3 at = glm::mix(glm::dvec3(0.0), livePosition, step / 8.0);
        const glm::dmat4 worldFromModel = glm::translate(glm::dmat4(1.0), at) * glm::rotate(glm::dmat4(1.0), 0.4 * step, glm::dvec3(0, 0, 1));
        const Placed placed = placeOnGpu(context, files, liveSh, livePosition, worldFromLive, worldFromModel);
        result.error = std::max(result.error, placed.error);
        finite = finite && placed.finite;
    }
    const Placed coincident = placeOnGpu(context, files, liveSh, glm::dvec3(0.0), worldFromLive, glm::dmat4(1.0));
    result.error = std::max(result.error, coincident.error);
    finite = finite && coincident.finite;
    result.passed = finite && result.error <= result.tolerance;
    result.detail = "9 positions from the file probe to the live one and the two coincident: largest difference " +
                    std::to_string(result.error) + " of L00" + (finite ? "" : ", NOT FINITE");
    return result;
}

}  // namespace phantom::conformance
