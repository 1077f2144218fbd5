// The virtual lights of a mixed-reality frame (issue 4; issue 9, point 4; ARCHITECTURE §2,
// "Illumination of real pixels" and "Stencil shadow volumes"), added to a graph as one recipe:
//   1. lit_surfaces: phantoms and virtual objects drawn once (depth, and per pixel the nearest
//      surface's position and kind, normal, albedo), the shadow mask cleared
//   2. per shadow-casting light: its silhouettes, its volumes counted into the stencil, and the
//      count resolved into the light's bit of the shadow mask, inside its scissor
//   3. the light list (the lights that reach the view, culled on the CPU) and the one shading pass:
//      every listed light with its mask bit, and the composite (brighten or darken/restore) into
//      the frame; an unshadowed light costs no pass
// Which lights cast shadows: passes/shadow_light_budget.h (at most ShadowMaskBitsPass::kSlots).
// In stereo every pass draws both eyes with multiview (each eye its matrices from the camera state)
// into images with a layer per eye; a light is culled when it misses both eyes, its scissor is the
// union of the eyes' (multiview has one scissor for all views) and it takes z-fail if either eye
// needs it.
#pragma once

#include "engine/graph/builder.h"
#include "passes/light_types.h"
#include "passes/light_shading.h"
#include "passes/lit_mesh.h"
#include "passes/lit_surfaces.h"
#include "passes/real_composite.h"
#include "passes/shadow_mask_bits.h"
#include "passes/shadow_silhouette.h"
#include "passes/shadow_volume_choice.h"
#include "passes/shadow_volume_stencil.h"

#include <glm/glm.hpp>

#include <limits>
#include <optional>
#include <vector>

namespace phantom::passes {

struct LightingOccluder {
    graph::BufferRef buffer;               // the occluder's buffer imported into the graph (storage)
    const ShadowOccluder* occluder = nullptr;  // outlives the graph
    glm::mat4 worldFromModel{1.0f};
    WorldBounds bounds;  // world space: chooses z-pass or z-fail
};

struct MixedRealityFrame {
    std::vector<GpuLight> lights;  // the records the light buffer holds, in its order
    graph::BufferRef lightBuffer;  // storage buffer of GpuLight
    std::vector<LitMesh> phantoms;
    std::vector<LitMesh> objects;
    std::vector<LightingOccluder> occluders;
    // The camera for the CPU's choices (culling, scissors, z-pass or z-fail): the pose known when the
    // graph is built. The passes draw with the camera state's (passes/camera_state.h), written later.
    ShadowView view;
    std::optional<ShadowView> secondView;  // stereo: the right eye (the lighting was built with two views)
    graph::BufferRef cameraState;
    size_t shadowBudget = std::numeric_limits<size_t>::max();
    std::vector<bool> castsShadows;  // per light; empty: every light may; false ones light unshadowed
    std::vector<bool> gpuWritten;    // per light; empty: none. Records the GPU writes (fire groups): never culled
    std::optional<StencilMode> forcedVolumes;  // z-pass or z-fail for every light instead of the choice
    glm::vec3 focus{0.0f};  // where the light budget measures contributions: the phantoms' bounds centre
    glm::vec3 objectAmbient{0.0f};  // ambient irradiance / pi at the virtual objects
    RealCompositeMode mode;
    graph::ImageRef cameraLinear;  // D: a sampled image that yields linear values, same size as the view
    graph::ImageRef frame;          // the composite's target
    bool intermediates = false;        // also write S and the object colour (the outputs below)
};

struct MixedRealityOutputs {
    graph::ImageRef frame;
    std::optional<graph::ImageRef> phantomLight;  // with intermediates: S (RGBA16F, before the clamp)
    std::optional<graph::ImageRef> objectColor;   // with intermediates: lit virtual objects (alpha: coverage)
    std::vector<bool> shadowed;       // per light: given shadow volumes this frame
    std::vector<bool> culled;         // per light: misses the view, not in the shading pass's list
};

class MixedRealityLighting {
public:
    // `views`: 1, or 2 for stereo (multiview; every frame added then has a secondView).
    MixedRealityLighting(const vk::Context& context, VkFormat depthStencilFormat, VkFormat frameFormat, uint32_t views = 1);

    // Throws std::invalid_argument before adding anything when a light (named "light <i>") or the
    // composite mode is bad, a view size is zero, the second view is missing (stereo) or there
    // (mono), or a per-light list has the wrong length.
    MixedRealityOutputs add(graph::GraphBuilder& graph, const MixedRealityFrame& frame);

private:
    VkFormat depthStencilFormat_;
    uint32_t views_;
    LitSurfacesPass surfaces_;
    ShadowSilhouettePass silhouettes_;
    ShadowVolumeStencilPass stencil_;
    ShadowMaskBitsPass maskBits_;
    LightShadingPass shading_;
};

}  // namespace phantom::passes
