// Virtual-on-virtual shadows (issue 4, point 7): a virtual box over a virtual floor under a spot
// light, no phantom; the lit colours match the Embree reference to 1 sRGB level off shadow edges,
// and the real image shows unchanged around them.
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/lighting_scene.h"

namespace phantom::conformance {

CaseResult runVirtualOnVirtualShadow(vk::Context& context) {
    LightingCaseScene scene;
    scene.objects = {{floorMesh(1.5f), {0.7f, 0.7f, 0.7f}},
                     {flatBoxMesh({-0.25f, 0.4f, -0.25f}, {0.25f, 0.7f, 0.25f}), {0.3f, 0.5f, 0.9f}}};
    scene.lights = {spotLight({0.4f, 2.5f, 0.6f}, {0.0f, 0.0f, 0.0f}, {6.0f, 6.0f, 6.0f}, 25.0f, 40.0f)};
    scene.camera.eye = {0.0, 2.6, 3.2};
    scene.camera.target = {0.0, 0.2, 0.0};
    return lightingResult(scene, renderLighting(context, scene), false, true);
}

}  // namespace phantom::conformance
