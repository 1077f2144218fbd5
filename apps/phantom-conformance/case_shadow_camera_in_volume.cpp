// Stencil shadow volumes (issue 4): the camera stands in the shadow of a slab, so the near plane
// cuts its volume. z-fail must be chosen and match the Embree reference; z-pass, forced on the same
// frame, must be visibly wrong (more than 5% of the surface pixels), which is why the choice exists.
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/shadow_scene.h"

namespace phantom::conformance {

CaseResult runShadowCameraInsideVolume(vk::Context& context) {
    ShadowScene scene;
    scene.meshes = {floorMesh(6.0f), boxMesh({-1.0f, 1.5f, -1.0f}, {1.0f, 2.0f, 1.0f})};
    scene.camera.eye = {0.2, 0.8, 0.3};
    scene.camera.target = {1.8, 0.0, 1.2};
    scene.lights = {{passes::ShadowLight::Kind::Point, {0.0f, 4.0f, 0.0f}, 0.0f}};
    CaseResult result = shadowMaskResult(scene, renderShadowMasks(context, scene), passes::StencilMode::ZFail);

    const ShadowMaskRun forced = renderShadowMasks(context, scene, passes::StencilMode::ZPass);
    const MaskComparison wrong = compareWithReference(scene, 0, forced.masks[0], forced.scissors[0]);
    const bool zPassFails = wrong.surface > 0 && double(wrong.differ) > 0.05 * double(wrong.surface);
    result.passed = result.passed && zPassFails;
    result.detail += "; forced z-pass: " + wrong.describe() + (zPassFails ? " (wrong, as expected)" : " (should be wrong)");
    return result;
}

}  // namespace phantom::conformance
