// The per-frame sequence of virtual lights in a mixed-reality frame (issue 4; ARCHITECTURE §2,
// "Illumination of real pixels" and "Stencil shadow volumes"), added to a graph as one recipe:
//   1. phantom coverage: phantom depth, stencil 0, S alpha 1 on phantoms
//   2. virtual objects' depth and albedo x ambient
//   3. per shadow-casting light: stencil clear, silhouettes and volumes of every occluder (virtual
//      objects, and the phantoms' casters when real-on-virtual or real-on-real shadows are wanted),
//      the light added into S on phantoms and into the objects' colour, where the count is 0
//   4. the lights beyond the shadow budget: one stencil clear, then each light added unshadowed
//   5. the real composite (brighten or darken/restore) into the frame
// Which lights cast shadows: passes/shadow_light_budget.h.
#pragma once

#include "engine/graph/builder.h"
#include "passes/light_types.h"
#include "passes/lit_mesh.h"
#include "passes/lit_object.h"
#include "passes/phantom_light.h"
#include "passes/real_composite.h"
#include "passes/shadow_silhouette.h"
#include "passes/shadow_volume_choice.h"
#include "passes/shadow_volume_stencil.h"

#include <glm/glm.hpp>

#include <limits>
#include <optional>
#include <vector>

namespace phantom::passes {

struct LightingOccluder {
    graph::ResourceRef buffer;               // the occluder's buffer imported into the graph (storage)
    const ShadowOccluder* occluder = nullptr;  // outlives the graph
    glm::mat4 worldFromModel{1.0f};
    WorldBounds bounds;  // world space: chooses z-pass or z-fail
};

struct MixedRealityFrame {
    std::vector<GpuLight> lights;  // the records the light buffer holds, in its order
    graph::ResourceRef lightBuffer;  // storage buffer of GpuLight
    std::vector<LitMesh> phantoms;
    std::vector<LitMesh> objects;
    std::vector<LightingOccluder> occluders;
    ShadowView view;
    glm::mat4 clipFromWorld{1.0f};  // infinite far plane, the same as `view`
    size_t shadowBudget = std::numeric_limits<size_t>::max();
    std::vector<bool> castsShadows;  // per light; empty: every light may; false ones light unshadowed
    std::optional<StencilMode> forcedVolumes;  // z-pass or z-fail for every light instead of the choice
    glm::vec3 focus{0.0f};  // where the light budget measures contributions: the phantoms' bounds centre
    glm::vec3 objectAmbient{0.0f};  // ambient irradiance / pi at the virtual objects
    RealCompositeMode mode;
    graph::ResourceRef cameraLinear;  // D, same size as the view
    graph::ResourceRef frame;          // the composite's target
};

struct MixedRealityOutputs {
    graph::ResourceRef frame;
    graph::ResourceRef phantomLight;  // S (RGBA16F, before the clamp)
    graph::ResourceRef objectColor;   // lit virtual objects (RGBA16F, alpha: coverage)
    std::vector<bool> shadowed;       // per light: given shadow volumes this frame
};

class MixedRealityLighting {
public:
    MixedRealityLighting(const vk::Context& context, VkFormat depthStencilFormat, VkFormat frameFormat);

    // Throws std::invalid_argument before adding anything when a light (named "light <i>") or the
    // composite mode is bad, or a view size is zero.
    MixedRealityOutputs add(graph::GraphBuilder& graph, const MixedRealityFrame& frame);

private:
    VkFormat depthStencilFormat_;
    PhantomLightPass phantomLight_;
    LitObjectPass litObject_;
    ShadowSilhouettePass silhouettes_;
    ShadowVolumeStencilPass stencil_;
    RealCompositePass composite_;
};

}  // namespace phantom::passes
