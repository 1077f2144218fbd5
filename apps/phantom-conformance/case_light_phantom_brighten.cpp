// Virtual lights on a phantom (issue 4, points 2 and 9): a flashlight (spot) and a point light over
// a phantom plane with the real camera image behind it and a virtual box casting shadows on it;
// brighten, C = D + D S. The sRGB frame matches the Embree reference to 1 level off shadow edges.
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/lighting_scene.h"

namespace phantom::conformance {

CaseResult runLightOnPhantomPlaneBrighten(vk::Context& context) {
    const LightingCaseScene scene = phantomPlaneScene();
    return lightingResult(scene, renderLighting(context, scene), true, false);
}

}  // namespace phantom::conformance
