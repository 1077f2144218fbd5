#include "apps/phantom-hmd/live_probe.h"

#include <cstring>
#include <string>

namespace phantom::apps {

using namespace phantom::graph;

namespace {

passes::GpuShPlacement gpuPlacement(const sh::LiveShare& share) {
    passes::GpuShPlacement gpu;
    for (size_t i = 0; i < share.rotation.size(); ++i) gpu.rotation[i] = static_cast<float>(share.rotation[i]);
    for (size_t c = 0; c < share.fixedShare.coefficients.size(); ++c) gpu.fixedShare[c] = glm::vec4(glm::vec3(share.fixedShare.coefficients[c]), 0.0f);
    gpu.weight = glm::vec4(static_cast<float>(share.weight), 0.0f, 0.0f, 0.0f);
    return gpu;
}

// Written once: the objects and receivers do not move in a scene (their poses are scene constants).
vk::Buffer placementBuffer(const vk::Context& context, const std::optional<sh::LiveShare>& share, const std::string& name) {
    vk::Buffer buffer(context, {sizeof(passes::GpuShPlacement), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::HostAccess::Upload, {}}, name);
    const passes::GpuShPlacement gpu = share ? gpuPlacement(*share) : passes::GpuShPlacement{};
    std::memcpy(buffer.mapped(), &gpu, sizeof(gpu));
    return buffer;
}

}  // namespace

LiveProbe::LiveProbe(vk::Context& context, const SceneAssets& assets, uint32_t framesInFlight)
    : assets_(assets),
      unwrap_(context),
      projection_(context, framesInFlight, passes::ShProjectionPass::Refresh::FrameOfChange),
      smoothing_(context),
      placement_(context),
      state_(context, {passes::ShSmoothingPass::kStateBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::HostAccess::Upload, {}},
             "live_probe.state") {
    std::memset(state_.mapped(), 0, passes::ShSmoothingPass::kStateBytes);
    for (const SceneObject& object : assets.objects) {
        objectPlacements_.push_back(placementBuffer(context, object.live, "object." + object.name + ".live_share"));
    }
    for (size_t i = 0; i < assets.receivers.size(); ++i) {
        receiverPlacements_.push_back(placementBuffer(context, assets.receivers[i].live, "receiver" + std::to_string(i) + ".live_share"));
    }
}

LiveLighting LiveProbe::add(GraphBuilder& graph, ImageRef camera, BufferRef cameraState, bool poseKnown) {
    const SceneLiveProbe& live = *assets_.liveProbe;
    const auto bands = static_cast<uint32_t>(assets_.bands);
    const bool measure = poseKnown && frame_ % live.every == 0;
    ++frame_;
    if (measure) {
        projection_.probeChanged();
        ++measurements_;
    }
    imports_.clear();
    const ImageRef latLong = unwrap_.add(graph, camera, cameraState, live.ball, measure);
    const BufferRef measured = projection_.add(graph, latLong, graph.createBuffer("live_sh_measured", passes::ShSmoothingPass::kCoefficientBytes),
                                               live.ball.width, live.ball.height, bands, passes::ShProjectionPass::Pixels::Centred);
    const BufferRef state = graph.importBuffer("live_sh_state", passes::ShSmoothingPass::kStateBytes, passes::ShSmoothingPass::stateImport());
    imports_.push_back({state.id, state_.handle()});
    const BufferRef smoothed = smoothing_.add(graph, measured, state, graph.createBuffer("live_sh", passes::ShSmoothingPass::kCoefficientBytes),
                                              bands, live.timeConstantFrames, measure);
    auto place = [&](const std::string& name, const vk::Buffer& placement) {
        const BufferRef record = passes::ShPlacementPass::importPlacement(graph, name + ".live_share");
        imports_.push_back({record.id, placement.handle()});
        return placement_.add(graph, name, smoothed, record,
                              graph.createBuffer(name + ".lighting", passes::ShPlacementPass::kLightingBytes), bands);
    };
    LiveLighting lighting;
    for (size_t i = 0; i < assets_.objects.size(); ++i) {
        lighting.objects.push_back(assets_.objects[i].live ? std::optional(place("object" + std::to_string(i), objectPlacements_[i]))
                                                           : std::nullopt);
    }
    for (size_t i = 0; i < assets_.receivers.size(); ++i) lighting.receivers.push_back(place("receiver" + std::to_string(i), receiverPlacements_[i]));
    return lighting;
}

void LiveProbe::bind(Executor& executor) const {
    for (const Import& import : imports_) executor.bindBuffer(import.id, import.buffer);
}

}  // namespace phantom::apps
