// What the shadow-volume cases share: small scenes in world space (y up), the GPU frame that draws
// them to depth and turns each light's volumes into a shadow mask, and the comparison of each mask
// with the Embree reference (engine/reference/shadow_reference.h).
#pragma once

#include "apps/phantom-conformance/conformance_case.h"
#include "engine/scene/mesh.h"
#include "engine/scene/shapes.h"
#include "passes/camera_state.h"
#include "passes/shadow_volume_choice.h"

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <vector>

namespace phantom::conformance {

struct ShadowCamera {
    glm::dvec3 eye{0.0}, target{0.0, 0.0, 1.0};
    uint32_t width = 160, height = 120;
    double focal = 140.0;
    double nearPlane = 0.05;
};

// Every mesh is drawn, receives and casts; an occluder's volume is built for each light.
struct ShadowScene {
    std::vector<scene::Mesh> meshes;
    ShadowCamera camera;
    std::vector<passes::ShadowLight> lights;
};

using scene::boxMesh;  // closed, wound outwards: what the shadow cases cast with
using scene::floorMesh;

passes::ShadowView shadowView(const ShadowCamera& camera);
// The camera's projection (infinite far plane) times its view matrix.
glm::mat4 clipFromWorld(const ShadowCamera& camera);
// The camera as the scene passes read it (passes/camera_state.h).
passes::CameraState cameraStateOf(const ShadowCamera& camera);
// The first depth-stencil format the device renders to; throws std::runtime_error when none.
VkFormat depthStencilFormat(const vk::Context& context);

struct ShadowMaskRun {
    std::vector<std::vector<uint8_t>> masks;  // per light, row-major, 255 lit and 0 in shadow
    std::vector<passes::StencilMode> modes;   // per light, as chosen (or forced)
    std::vector<passes::PixelRect> scissors;  // per light, from its range
    std::vector<std::string> casterReports;   // per mesh, what was done with its open edges
};

ShadowMaskRun renderShadowMasks(vk::Context& context, const ShadowScene& scene,
                                std::optional<passes::StencilMode> forced = std::nullopt);

struct MaskComparison {
    size_t surface = 0;   // pixels the reference sees a surface at
    size_t shadowed = 0;  // of those, in shadow by the reference
    size_t differ = 0;
    size_t offEdge = 0;   // differing pixels that are not on a shadow edge
    size_t outsideScissor = 0;         // surface pixels outside the light's scissor (not compared)
    size_t shadowedOutsideScissor = 0; // of those, left in shadow: the scissor was not applied
    size_t referenceShadowedOutsideScissor = 0;  // of those, in shadow by the reference (ignoring range)
    double equalFraction() const { return surface ? 1.0 - double(differ) / double(surface) : 0.0; }
    std::string describe() const;
};

// Pixels outside `scissor` lie beyond the light's range: they are not compared with the
// reference, but must have been left untouched (lit).
MaskComparison compareWithReference(const ShadowScene& scene, size_t light, const std::vector<uint8_t>& mask,
                                    const passes::PixelRect& scissor);

// Passes when every light's mask has lit and shadowed pixels, at least 99.5% of surface pixels
// equal and every difference on a shadow edge, and each light used `expectedMode` (if given).
CaseResult shadowMaskResult(const ShadowScene& scene, const ShadowMaskRun& run,
                            std::optional<passes::StencilMode> expectedMode);

}  // namespace phantom::conformance
