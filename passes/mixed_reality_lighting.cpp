#include "passes/mixed_reality_lighting.h"

#include "passes/light_checks.h"
#include "passes/light_list.h"
#include "passes/multiview.h"
#include "passes/shadow_light_budget.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace phantom::passes {

using namespace phantom::graph;

namespace {

void checkPerLight(const std::vector<bool>& flags, size_t lights, const char* what) {
    if (!flags.empty() && flags.size() != lights) {
        throw std::invalid_argument(std::string("mixed-reality lighting: ") + what + " has " +
                                    std::to_string(flags.size()) + " entries for " + std::to_string(lights) + " lights");
    }
}

}  // namespace

MixedRealityLighting::MixedRealityLighting(const vk::Context& context, VkFormat depthStencilFormat,
                                           VkFormat frameFormat, uint32_t views)
    : depthStencilFormat_(depthStencilFormat),
      views_(views),
      surfaces_(context, depthStencilFormat, ShadowMaskBitsPass::kMaskFormat, viewMaskOf(views)),
      silhouettes_(context),
      stencil_(context, depthStencilFormat, viewMaskOf(views)),
      maskBits_(context, depthStencilFormat, viewMaskOf(views)),
      shading_(context, frameFormat, viewMaskOf(views)) {}

MixedRealityOutputs MixedRealityLighting::add(GraphBuilder& graph, const MixedRealityFrame& frame) {
    const size_t lightCount = frame.lights.size();
    for (size_t i = 0; i < lightCount; ++i) validateLight(frame.lights[i], "light " + std::to_string(i));
    frame.mode.validate();
    const uint32_t width = frame.view.width, height = frame.view.height;
    if (width == 0 || height == 0) throw std::invalid_argument("mixed-reality lighting: the view is empty");
    if (frame.secondView.has_value() != (views_ > 1)) {
        throw std::invalid_argument(std::string("mixed-reality lighting: built for ") + std::to_string(views_) +
                                    " view(s), given a frame " + (frame.secondView ? "with" : "without") + " a second view");
    }
    if (frame.secondView && (frame.secondView->width != width || frame.secondView->height != height)) {
        throw std::invalid_argument("mixed-reality lighting: the second view is not the first one's size");
    }
    std::vector<ShadowView> views{frame.view};
    if (frame.secondView) views.push_back(*frame.secondView);
    checkPerLight(frame.castsShadows, lightCount, "castsShadows");
    checkPerLight(frame.gpuWritten, lightCount, "gpuWritten");
    std::vector<WorldBounds> occluderBounds;
    for (const LightingOccluder& o : frame.occluders) occluderBounds.push_back(o.bounds);

    MixedRealityOutputs out;
    out.culled.assign(lightCount, false);
    for (size_t i = 0; i < lightCount; ++i) {
        const bool gpu = !frame.gpuWritten.empty() && frame.gpuWritten[i];
        out.culled[i] = !gpu && std::all_of(views.begin(), views.end(),
                                            [&](const ShadowView& view) { return lightMissesView(frame.lights[i], view); });
    }
    // The budget goes to the lights that may cast: the others compete with no contribution. The mask
    // has a bit for at most kSlots of them. Culling does not take a light's volumes away, so the
    // graph keeps its structure while a light's range enters and leaves the view; a culled light's
    // mask pass draws nothing (empty scissor) and the shading pass does not list it.
    std::vector<GpuLight> candidates = frame.lights;
    for (size_t i = 0; i < lightCount; ++i) {
        if (!frame.castsShadows.empty() && !frame.castsShadows[i]) candidates[i].color = glm::vec4(0.0f);
    }
    out.shadowed = chooseShadowedLights(candidates, frame.focus,
                                        std::min<size_t>(frame.shadowBudget, ShadowMaskBitsPass::kSlots));
    for (size_t i = 0; i < lightCount; ++i) {
        if (!frame.castsShadows.empty() && !frame.castsShadows[i]) out.shadowed[i] = false;
    }

    const ImageDesc size{VK_FORMAT_UNDEFINED, width, height, 1, views_ > 1};
    const auto image = [&](const char* name, VkFormat format) {
        ImageDesc desc = size;
        desc.format = format;
        return graph.createImage(name, desc);
    };
    LitSurfaceImages surfaces{image("lighting_depth_stencil", depthStencilFormat_),
                              image("surface_position", LitSurfacesPass::kPositionFormat),
                              image("surface_normal", LitSurfacesPass::kNormalFormat),
                              image("shadow_mask", ShadowMaskBitsPass::kMaskFormat)};
    surfaces = surfaces_.add(graph, surfaces, frame.phantoms, frame.objects, frame.cameraState);

    LightShadingInputs shading;
    uint32_t slot = 0;
    for (size_t i = 0; i < lightCount; ++i) {
        ShadingLight listed{static_cast<uint32_t>(i), std::nullopt};
        if (out.shadowed[i]) {
            const std::string name = "light" + std::to_string(i);
            const ShadowLight light = shadowLightOf(frame.lights[i]);
            const StencilMode mode = chooseStencilModeOverViews(views, light, occluderBounds, frame.forcedVolumes);
            std::vector<ShadowVolume> volumes;
            for (size_t o = 0; o < frame.occluders.size(); ++o) {
                const LightingOccluder& occluder = frame.occluders[o];
                volumes.push_back(silhouettes_.add(graph, name + ".occluder" + std::to_string(o), occluder.buffer,
                                                   *occluder.occluder, light, occluder.worldFromModel,
                                                   mode == StencilMode::ZFail));
            }
            const PixelRect scissor = out.culled[i] ? PixelRect{} : lightScissorOverViews(views, light);
            surfaces.depthStencil = stencil_.add(graph, name, surfaces.depthStencil, volumes, frame.cameraState, mode,
                                                 scissor, true);
            surfaces.shadowMask = maskBits_.add(graph, name, surfaces.depthStencil, surfaces.shadowMask, scissor, slot);
            listed.maskSlot = slot++;
        }
        if (!out.culled[i]) shading.list.push_back(listed);
    }
    shading.cameraLinear = frame.cameraLinear;
    shading.surfaces = surfaces;
    shading.lights = frame.lightBuffer;
    shading.cameraState = frame.cameraState;
    shading.objectAmbient = frame.objectAmbient;
    for (const LitMesh& object : frame.objects) shading.objects.push_back({object.baseColor, object.environmentInCamera});
    shading.mode = frame.mode;
    shading.listCapacity = lightCount;
    const LightShadingOutputs shaded = shading_.add(graph, shading, frame.frame, frame.intermediates);
    out.frame = shaded.frame;
    out.phantomLight = shaded.phantomLight;
    out.objectColor = shaded.objectColor;
    return out;
}

}  // namespace phantom::passes
