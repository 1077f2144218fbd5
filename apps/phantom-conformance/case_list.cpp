#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/lighting_scene.h"

namespace phantom::conformance {

std::vector<ConformanceCase> foundationCases() {
    return {
        {"triangle_coverage", runTriangleCoverage, false},
        {"async_compute_feeds_vertex_stage", runAsyncComputeFeedsVertexStage, false},
        {"aliased_transients", runAliasedTransients, false},
        {"frames_in_flight_100", runFramesInFlight, false},
        {"two_sided_stencil_box", runTwoSidedStencil, false},
        {"validation_catches_missing_barrier", runValidationCatchesAMissingBarrier, true},
    };
}

std::vector<ConformanceCase> environmentLightingCases() {
    return {
        {"sh_vertex_lighting_bunny", runShVertexLightingBunny, false},
        {"receiver_shadow_attenuation", runReceiverShadowAttenuation, false},
        {"sh_projection_gpu_matches_cpu", runShProjectionGpuMatchesCpu, false},
        {"mirror_ball_unwrap_recovers_probe", runMirrorBallUnwrapRecoversProbe, false},
        {"live_probe_smoothing_step", runLiveProbeSmoothingStep, false},
        {"live_probe_sun_casts_shadow", runLiveProbeSunCastsShadow, false},
        {"sh_placement_matches_cpu_blend", runShPlacementMatchesCpuBlend, false},
    };
}

std::vector<ConformanceCase> realWorldCases() {
    return {
        {"camera_undistort_matches_opencv", runCameraUndistortMatchesOpenCv, false},
        {"camera_bgr_upload_every_format", runCameraBgrUploadEveryFormat, false},
        {"phantom_quads_cover_duckietown_tags", runPhantomQuadsCoverDuckietownTags, false},
    };
}

std::vector<ConformanceCase> fireCases() {
    return {
        {"fire_particles_match_cpu", runFireParticlesMatchCpu, false},
        {"fire_groups_keep_total_intensity", runFireGroupsKeepTotalIntensity, false},
        {"fire_k_groups_against_all_particles", runFireKGroupsAgainstAllParticles, false},
        {"fire_same_seed_same_image", runFireSameSeedSameImage, false},
        {"fire_bad_input", runFireBadInput, false},
    };
}

std::vector<ConformanceCase> virtualLightCases() {
    return {
        {"shadow_box_point_light_zpass", runShadowBoxPointLightZPass, false},
        {"shadow_camera_inside_volume_zfail", runShadowCameraInsideVolume, false},
        {"shadow_directional_light", runShadowDirectionalLight, false},
        {"shadow_light_near_occluder", runShadowLightNearOccluder, false},
        {"shadow_occluder_behind_near_plane", runShadowOccluderBehindNearPlane, false},
        {"shadow_open_bunny", runShadowOpenBunny, false},
        {"shadow_open_bunny_holes_to_light", runShadowBunnyHolesToLight, false},
        {"shadow_two_lights", runShadowTwoLights, false},
        {"shadow_light_range_scissor", runShadowLightScissor, false},
        {"shadow_bad_geometry", runShadowBadGeometry, false},
    };
}

std::vector<ConformanceCase> virtualLightingCases() {
    return {
        {"light_on_phantom_plane_brighten", runLightOnPhantomPlaneBrighten, false},
        {"light_on_phantom_plane_darken_F005", runLightOnPhantomPlaneDarkenF005, false},
        {"light_on_phantom_plane_darken_F1", runLightOnPhantomPlaneDarkenF1, false},
        {"phantom_shadow_on_virtual_object", runPhantomShadowOnVirtualObject, false},
        {"virtual_on_virtual_shadow", runVirtualOnVirtualShadow, false},
        {"two_lights_additive", runTwoLightsAdditive, false},
        {"lighting_bad_input", runLightingBadInput, false},
        {"light_budget_unshadowed", runLightBudgetUnshadowed, false},
        {"lights_64_shadowed_8", runSixtyFourLightsEightShadowed, false},
    };
}

}  // namespace phantom::conformance
