// The conformance cases, one file each.
#pragma once

#include "apps/phantom-conformance/conformance_case.h"
#include "apps/phantom-conformance/reference_raster.h"

namespace phantom::conformance {

// Compares a read-back RGBA8 image (lit: red above half) with the reference coverage.
CaseResult checkCoverage(const uint8_t* rgba, const CoverageReference& reference, uint32_t width, uint32_t height);
// The uncertain band for spin_triangle.comp's vertices at `radius` (NDC): the device's sub-pixel
// snapping plus the error Vulkan allows its sin and cos (2^-11 absolute).
double spinTriangleUncertainPixels(const vk::Context& context, double radius, uint32_t width, uint32_t height);

CaseResult runTriangleCoverage(vk::Context& context);
CaseResult runAsyncComputeFeedsVertexStage(vk::Context& context);
CaseResult runAliasedTransients(vk::Context& context);
CaseResult runFramesInFlight(vk::Context& context);
CaseResult runTwoSidedStencil(vk::Context& context);
CaseResult runValidationCatchesAMissingBarrier(vk::Context& context);

CaseResult runShVertexLightingBunny(vk::Context& context);
CaseResult runReceiverShadowAttenuation(vk::Context& context);
CaseResult runShProjectionGpuMatchesCpu(vk::Context& context);
CaseResult runMirrorBallUnwrapRecoversProbe(vk::Context& context);
CaseResult runLiveProbeSmoothingStep(vk::Context& context);
CaseResult runLiveProbeSunCastsShadow(vk::Context& context);
CaseResult runShPlacementMatchesCpuBlend(vk::Context& context);

CaseResult runShadowBoxPointLightZPass(vk::Context& context);
CaseResult runShadowCameraInsideVolume(vk::Context& context);
CaseResult runShadowDirectionalLight(vk::Context& context);
CaseResult runShadowLightNearOccluder(vk::Context& context);
CaseResult runShadowOccluderBehindNearPlane(vk::Context& context);
CaseResult runShadowOpenBunny(vk::Context& context);
CaseResult runShadowBunnyHolesToLight(vk::Context& context);
CaseResult runShadowTwoLights(vk::Context& context);
CaseResult runShadowLightScissor(vk::Context& context);
CaseResult runShadowBadGeometry(vk::Context& context);

CaseResult runFireParticlesMatchCpu(vk::Context& context);
CaseResult runFireGroupsKeepTotalIntensity(vk::Context& context);
CaseResult runFireKGroupsAgainstAllParticles(vk::Context& context);
CaseResult runFireSameSeedSameImage(vk::Context& context);
CaseResult runFireBadInput(vk::Context& context);

CaseResult runLightOnPhantomPlaneBrighten(vk::Context& context);
CaseResult runLightOnPhantomPlaneDarkenF005(vk::Context& context);
CaseResult runLightOnPhantomPlaneDarkenF1(vk::Context& context);
CaseResult runPhantomShadowOnVirtualObject(vk::Context& context);
CaseResult runVirtualOnVirtualShadow(vk::Context& context);
CaseResult runTwoLightsAdditive(vk::Context& context);
CaseResult runLightingBadInput(vk::Context& context);
CaseResult runLightBudgetUnshadowed(vk::Context& context);

CaseResult runCameraUndistortMatchesOpenCv(vk::Context& context);
CaseResult runCameraBgrUploadEveryFormat(vk::Context& context);
CaseResult runPhantomQuadsCoverDuckietownTags(vk::Context& context);

}  // namespace phantom::conformance
