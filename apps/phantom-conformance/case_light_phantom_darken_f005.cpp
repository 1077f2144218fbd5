// Virtual lights on a phantom, darken/restore with F = 0.05 (issue 4, point 3): the real image is
// darkened to 5% everywhere and restored by the lights on the phantom, C = D (F + (1 - F) S); the
// box's shadow stays dark. Against the Embree reference to 1 sRGB level off shadow edges.
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/lighting_scene.h"

namespace phantom::conformance {

CaseResult runLightOnPhantomPlaneDarkenF005(vk::Context& context) {
    LightingCaseScene scene = phantomPlaneScene();
    scene.mode = {passes::RealCompositeMode::Kind::DarkenRestore, 0.05f};
    return lightingResult(scene, renderLighting(context, scene), true, false);
}

}  // namespace phantom::conformance
