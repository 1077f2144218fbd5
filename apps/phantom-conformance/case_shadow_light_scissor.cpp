// Stencil shadow volumes (issue 4, point 4): a point light with a 1.3 m range, beside a box, draws its volumes only
// inside the screen rectangle of its range sphere. Inside, the mask matches the Embree reference;
// outside (beyond the range, where the box's shadow on the floor would otherwise fall) no pixel
// was touched.
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/shadow_scene.h"

namespace phantom::conformance {

CaseResult runShadowLightScissor(vk::Context& context) {
    ShadowScene scene;
    scene.meshes = {floorMesh(6.0f), boxMesh({-0.5f, 0.5f, -0.5f}, {0.5f, 1.3f, 0.5f})};
    scene.camera.eye = {4.5, 5.0, 7.0};
    scene.camera.target = {0.0, 0.5, 0.0};
    scene.camera.focal = 220.0;
    scene.lights = {{passes::ShadowLight::Kind::Point, {1.1f, 1.0f, 0.3f}, 1.3f}};
    const ShadowMaskRun run = renderShadowMasks(context, scene);
    CaseResult result = shadowMaskResult(scene, run, std::nullopt);
    const passes::PixelRect& rect = run.scissors[0];
    const bool partial = size_t{rect.width} * rect.height < size_t{scene.camera.width} * scene.camera.height * 3 / 4;
    const MaskComparison c = compareWithReference(scene, 0, run.masks[0], rect);
    result.passed = result.passed && partial && c.referenceShadowedOutsideScissor > 100;
    result.detail += "; scissor " + std::to_string(rect.width) + "x" + std::to_string(rect.height) + " at (" +
                     std::to_string(rect.x) + ", " + std::to_string(rect.y) + ")" + (partial ? "" : " (should be partial)");
    return result;
}

}  // namespace phantom::conformance
