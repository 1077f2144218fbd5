#include "apps/phantom-hmd/live_probe.h"

#include "passes/probe_upload.h"
#include "passes/readback.h"

#include <glm/glm.hpp>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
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
    const VkDeviceSize latLongBytes = VkDeviceSize{assets.liveProbe->width} * assets.liveProbe->height * 16;
    if (!assets.liveProbe->ball) {
        for (uint32_t i = 0; i < framesInFlight; ++i) {
            staging_.emplace_back(context, vk::BufferInfo{latLongBytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, vk::HostAccess::Upload, {}},
                                  "live_probe.staging#" + std::to_string(i));
        }
    }
    if (assets.liveProbe->sunLight) {
        const VkDeviceSize bytes = latLongBytes;
        for (uint32_t i = 0; i < framesInFlight; ++i) {
            readbacks_.emplace_back(context, vk::BufferInfo{bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::HostAccess::Readback, {}},
                                    "live_probe.readback#" + std::to_string(i));
        }
        slotMeasured_.assign(framesInFlight, false);
    }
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
    const bool due = frame_ % live.every == 0;
    bool measure = false;
    pendingTexels_.clear();
    if (live.ball) {
        measure = due && poseKnown;
    } else if (due) {
        // The sequence's frame for this frame, while there is one; after its end the light stays.
        const std::filesystem::path path = sequenceFrame(live.inputPattern, frame_);
        if (std::filesystem::is_regular_file(path)) {
            const sh::Probe probe = sh::loadProbe(path, live.inputOptions);
            if (probe.width != live.width || probe.height != live.height || probe.latLongPixels != live.pixels) {
                throw std::runtime_error("probe sequence frame '" + path.string() + "' is " + std::to_string(probe.width) + "x" +
                                         std::to_string(probe.height) + " " + sh::latLongPixelsName(probe.latLongPixels) +
                                         ", frame 0 is " + std::to_string(live.width) + "x" + std::to_string(live.height) + " " +
                                         sh::latLongPixelsName(live.pixels));
            }
            pendingTexels_.resize(size_t{probe.width} * probe.height * 4, 1.0f);
            for (size_t i = 0; i < size_t{probe.width} * probe.height; ++i) {
                for (int c = 0; c < 3; ++c) pendingTexels_[4 * i + c] = probe.rgb[3 * i + c] * static_cast<float>(live.inputIntensity);
            }
            measure = true;
        }
    }
    ++frame_;
    if (measure) {
        projection_.probeChanged();
        ++measurements_;
    }
    imports_.clear();
    measuredInBuild_ = measure;
    builtSun_ = sun_;
    ImageRef latLong;
    if (live.ball) {
        latLong = unwrap_.add(graph, camera, cameraState, *live.ball, measure);
    } else {
        const BufferRef staging = passes::importProbeStaging(graph, live.width, live.height);
        stagingId_ = staging.id;
        latLong = passes::addProbeUpload(graph, staging, live.width, live.height, measure);
    }
    if (!readbacks_.empty()) {
        ImportDesc readback;
        readback.bufferUsage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
        readback.final = ExternalState{VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
        const BufferRef target = graph.importBuffer("live_probe.readback", readbacks_[0].size(), readback);
        readbackId_ = target.id;
        graph.markOutput(passes::addReadback(graph, "live_probe_readback", latLong, target));
    }
    const auto pixels = live.pixels == sh::LatLongPixels::Centred ? passes::ShProjectionPass::Pixels::Centred
                                                                 : passes::ShProjectionPass::Pixels::OpenExr;
    const BufferRef measured = projection_.add(graph, latLong, graph.createBuffer("live_sh_measured", passes::ShSmoothingPass::kCoefficientBytes),
                                               live.width, live.height, bands, pixels);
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

void LiveProbe::prepare(Executor& executor, uint32_t slot) {
    for (const Import& import : imports_) executor.bindBuffer(import.id, import.buffer);
    if (!staging_.empty()) {
        if (!pendingTexels_.empty()) std::memcpy(staging_[slot].mapped(), pendingTexels_.data(), pendingTexels_.size() * sizeof(float));
        executor.bindBuffer(stagingId_, staging_[slot].handle());
    }
    if (readbacks_.empty()) return;
    const SceneLiveProbe& live = *assets_.liveProbe;
    if (slotMeasured_[slot]) {
        sh::Probe probe;
        probe.source = "the live probe";
        probe.width = live.width;
        probe.height = live.height;
        probe.latLongPixels = live.pixels;
        const auto* texels = static_cast<const float*>(readbacks_[slot].mapped());
        probe.rgb.reserve(size_t{probe.width} * probe.height * 3);
        for (size_t i = 0; i < size_t{probe.width} * probe.height; ++i) {
            for (int c = 0; c < 3; ++c) probe.rgb.push_back(texels[4 * i + c]);
        }
        sun_ = sh::extractSun(probe, live.sunThreshold);
        if (sun_) sun_->direction = glm::normalize(live.worldFromProbe * sun_->direction);
    }
    slotMeasured_[slot] = measuredInBuild_;
    executor.bindBuffer(readbackId_, readbacks_[slot].handle());
}

void LiveProbe::placeSun(std::vector<passes::GpuLight>& lights) const {
    const std::optional<size_t> index = assets_.liveProbe->sunLight;
    if (!index) return;
    passes::GpuLight& light = lights.at(*index);
    light = passes::GpuLight{};
    light.cone.z = float(passes::LightType::Directional);
    light.direction = glm::vec4(glm::vec3(builtSun_ ? -builtSun_->direction : glm::dvec3(0.0, 0.0, -1.0)), 0.0f);
    if (builtSun_) light.color = glm::vec4(glm::vec3(builtSun_->irradiance), 0.0f);
}

std::string LiveProbe::summary() const {
    std::string text = std::to_string(measurements_) + " measurements";
    if (!readbacks_.empty()) {
        char sun[160];
        if (sun_) {
            std::snprintf(sun, sizeof(sun), "; sun towards (%.4f, %.4f, %.4f), irradiance (%.4g, %.4g, %.4g)", sun_->direction.x,
                          sun_->direction.y, sun_->direction.z, sun_->irradiance.x, sun_->irradiance.y, sun_->irradiance.z);
        } else {
            std::snprintf(sun, sizeof(sun), "; no sun found");
        }
        text += sun;
    }
    return text;
}

}  // namespace phantom::apps
