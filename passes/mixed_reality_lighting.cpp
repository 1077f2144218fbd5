#include "passes/mixed_reality_lighting.h"

#include "passes/light_checks.h"
#include "passes/shadow_light_budget.h"

#include <stdexcept>
#include <string>

namespace phantom::passes {

using namespace phantom::graph;

namespace {

constexpr VkFormat kLightFormat = VK_FORMAT_R16G16B16A16_SFLOAT;

}  // namespace

MixedRealityLighting::MixedRealityLighting(const vk::Context& context, VkFormat depthStencilFormat,
                                           VkFormat frameFormat)
    : depthStencilFormat_(depthStencilFormat),
      phantomLight_(context, kLightFormat, depthStencilFormat),
      litObject_(context, kLightFormat, depthStencilFormat),
      silhouettes_(context),
      stencil_(context, depthStencilFormat),
      composite_(context, frameFormat) {}

MixedRealityOutputs MixedRealityLighting::add(GraphBuilder& graph, const MixedRealityFrame& frame) {
    for (size_t i = 0; i < frame.lights.size(); ++i) validateLight(frame.lights[i], "light " + std::to_string(i));
    frame.mode.validate();
    const uint32_t width = frame.view.width, height = frame.view.height;
    if (width == 0 || height == 0) throw std::invalid_argument("mixed-reality lighting: the view is empty");
    std::vector<WorldBounds> occluderBounds;
    for (const LightingOccluder& o : frame.occluders) occluderBounds.push_back(o.bounds);

    MixedRealityOutputs out;
    if (!frame.castsShadows.empty() && frame.castsShadows.size() != frame.lights.size()) {
        throw std::invalid_argument("mixed-reality lighting: castsShadows has " + std::to_string(frame.castsShadows.size()) +
                                    " entries for " + std::to_string(frame.lights.size()) + " lights");
    }
    // The budget goes to the lights that may cast: the others compete with no contribution.
    std::vector<GpuLight> candidates = frame.lights;
    for (size_t i = 0; i < candidates.size(); ++i) {
        if (!frame.castsShadows.empty() && !frame.castsShadows[i]) candidates[i].color = glm::vec4(0.0f);
    }
    out.shadowed = chooseShadowedLights(candidates, frame.focus, frame.shadowBudget);
    for (size_t i = 0; i < candidates.size(); ++i) {
        if (!frame.castsShadows.empty() && !frame.castsShadows[i]) out.shadowed[i] = false;
    }
    ResourceRef depth = graph.createImage("lighting_depth_stencil", {depthStencilFormat_, width, height, 1, false});
    ResourceRef s = graph.createImage("phantom_light", {kLightFormat, width, height, 1, false});
    ResourceRef objects = graph.createImage("object_color", {kLightFormat, width, height, 1, false});

    const ColorDepth covered =
        phantomLight_.addCoverage(graph, depth, s, frame.lightBuffer, frame.phantoms, frame.clipFromWorld);
    s = covered.color;
    const ColorDepth ambient = litObject_.addAmbient(graph, covered.depth, objects, frame.lightBuffer, frame.objects,
                                                     frame.clipFromWorld, frame.objectAmbient);
    objects = ambient.color;
    depth = ambient.depth;

    const auto addLight = [&](size_t i, const std::string& name) {
        const auto index = static_cast<uint32_t>(i);
        s = phantomLight_.addLight(graph, name, depth, s, frame.lightBuffer, index, frame.phantoms,
                                   frame.clipFromWorld);
        objects = litObject_.addLight(graph, name, depth, objects, frame.lightBuffer, index, frame.objects,
                                      frame.clipFromWorld);
    };
    bool anyUnshadowed = false;
    for (size_t i = 0; i < frame.lights.size(); ++i) {
        if (!out.shadowed[i]) {
            anyUnshadowed = true;
            continue;
        }
        const std::string name = "light" + std::to_string(i);
        const ShadowLight light = shadowLightOf(frame.lights[i]);
        const StencilMode mode = chooseStencilMode(frame.view, light, occluderBounds, frame.forcedVolumes);
        std::vector<ShadowVolume> volumes;
        for (size_t o = 0; o < frame.occluders.size(); ++o) {
            const LightingOccluder& occluder = frame.occluders[o];
            volumes.push_back(silhouettes_.add(graph, name + ".occluder" + std::to_string(o), occluder.buffer,
                                               *occluder.occluder, light, occluder.worldFromModel,
                                               mode == StencilMode::ZFail));
        }
        depth = stencil_.add(graph, name, depth, volumes, frame.clipFromWorld, mode, lightScissor(frame.view, light),
                             true);
        addLight(i, name);
    }
    if (anyUnshadowed) {
        // A cleared stencil and no volume: every unshadowed light passes the count-0 test everywhere.
        depth = stencil_.add(graph, "unshadowed", depth, {}, frame.clipFromWorld, StencilMode::ZPass,
                             PixelRect{0, 0, width, height}, true);
        for (size_t i = 0; i < frame.lights.size(); ++i) {
            if (!out.shadowed[i]) addLight(i, "light" + std::to_string(i) + ".unshadowed");
        }
    }
    out.phantomLight = s;
    out.objectColor = objects;
    out.frame = composite_.add(graph, frame.cameraLinear, s, objects, frame.frame, frame.mode);
    return out;
}

}  // namespace phantom::passes
