# The command-line options every program shares, without Vulkan (the fuzz build parses with them).
add_library(phantom_cli_options STATIC common/cli_options.cpp)
target_include_directories(phantom_cli_options PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(phantom_cli_options PUBLIC CLI11::CLI11)

add_library(phantom_app_common STATIC
  common/cli.cpp
  common/frame_bounds.cpp
  common/png.cpp
  common/progress.cpp)
target_include_directories(phantom_app_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(phantom_app_common PUBLIC phantom_cli_options phantom_vk phantom_io PRIVATE PkgConfig::STB)

add_library(phantom_hmd_lib STATIC
  phantom-hmd/demo_frame.cpp
  phantom-hmd/frame_output.cpp
  phantom-hmd/frame_sequence_output.cpp
  phantom-hmd/frame_writer.cpp
  phantom-hmd/output_slots.cpp
  phantom-hmd/run_fault.cpp
  phantom-hmd/resident_memory.cpp
  phantom-hmd/run_stats.cpp
  phantom-hmd/stop_signal.cpp
  phantom-hmd/video_output.cpp)
target_link_libraries(phantom_hmd_lib PUBLIC phantom_passes phantom_app_common nlohmann_json::nlohmann_json
  PRIVATE opencv_videoio opencv_imgproc OpenEXR::OpenEXR)

# The scene runtime: capture, tracking, and the scene's frame (OpenCV and the engine's loaders).
add_library(phantom_scene_runtime STATIC
  phantom-hmd/frame_compare.cpp
  phantom-hmd/input_loss.cpp
  phantom-hmd/live_probe.cpp
  phantom-hmd/scene_assets.cpp
  phantom-hmd/scene_frame.cpp
  phantom-hmd/scene_limits.cpp
  phantom-hmd/scene_run.cpp
  phantom-hmd/stereo_input.cpp)
target_link_libraries(phantom_scene_runtime PUBLIC phantom_hmd_lib phantom_scene_file phantom_track phantom_bake phantom_sh
  phantom_truth opencv_imgcodecs)

add_executable(phantom-hmd phantom-hmd/main.cpp phantom-hmd/hmd_options.cpp)
target_link_libraries(phantom-hmd PRIVATE phantom_scene_runtime)

add_executable(phantom-conformance
  phantom-conformance/case_aliasing.cpp
  phantom-conformance/case_async_vertex.cpp
  phantom-conformance/camera_path.cpp
  phantom-conformance/case_camera_bgr_upload.cpp
  phantom-conformance/case_camera_undistort.cpp
  phantom-conformance/case_fire_bad_input.cpp
  phantom-conformance/case_fire_groups.cpp
  phantom-conformance/case_fire_k_groups.cpp
  phantom-conformance/case_fire_particles.cpp
  phantom-conformance/case_fire_same_seed.cpp
  phantom-conformance/case_frames_in_flight.cpp
  phantom-conformance/case_light_64_shadowed_8.cpp
  phantom-conformance/case_light_budget_unshadowed.cpp
  phantom-conformance/case_light_phantom_brighten.cpp
  phantom-conformance/case_light_phantom_darken_f005.cpp
  phantom-conformance/case_light_phantom_darken_f1.cpp
  phantom-conformance/case_live_probe_smoothing.cpp
  phantom-conformance/case_live_probe_sun.cpp
  phantom-conformance/case_lighting_bad_input.cpp
  phantom-conformance/case_list.cpp
  phantom-conformance/case_mirror_ball_unwrap.cpp
  phantom-conformance/case_passes.cpp
  phantom-conformance/case_phantom_quads.cpp
  phantom-conformance/case_phantom_shadow_on_object.cpp
  phantom-conformance/case_receiver_shadow.cpp
  phantom-conformance/case_sh_placement.cpp
  phantom-conformance/case_sh_projection.cpp
  phantom-conformance/case_sh_vertex_lighting.cpp
  phantom-conformance/case_shadow_bad_geometry.cpp
  phantom-conformance/case_shadow_box_zpass.cpp
  phantom-conformance/case_shadow_bunny_holes_to_light.cpp
  phantom-conformance/case_shadow_camera_in_volume.cpp
  phantom-conformance/case_shadow_directional.cpp
  phantom-conformance/case_shadow_light_near_occluder.cpp
  phantom-conformance/case_shadow_light_scissor.cpp
  phantom-conformance/case_shadow_near_plane_occluder.cpp
  phantom-conformance/case_shadow_open_bunny.cpp
  phantom-conformance/case_shadow_two_lights.cpp
  phantom-conformance/case_triangle_coverage.cpp
  phantom-conformance/case_two_lights_additive.cpp
  phantom-conformance/case_two_sided_stencil.cpp
  phantom-conformance/case_validation_catches.cpp
  phantom-conformance/case_virtual_on_virtual_shadow.cpp
  phantom-conformance/fire_scene.cpp
  phantom-conformance/lighting_scene.cpp
  phantom-conformance/main.cpp
  phantom-conformance/reference_raster.cpp
  phantom-conformance/run_one_frame.cpp
  phantom-conformance/shadow_scene.cpp)
target_link_libraries(phantom-conformance PRIVATE phantom_hmd_lib phantom_bake phantom_sh phantom_track phantom_reference opencv_imgcodecs
  opencv_imgproc)
target_compile_definitions(phantom-conformance PRIVATE PHANTOM_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")

add_executable(phantom-bake
  phantom-bake/bake_cli.cpp
  phantom-bake/bake_command.cpp
  phantom-bake/main.cpp
  phantom-bake/probe_command.cpp)
target_link_libraries(phantom-bake PRIVATE phantom_bake phantom_sh phantom_app_common nlohmann_json::nlohmann_json)

add_executable(phantom-trace phantom-trace/main.cpp phantom-trace/polygon_window.cpp phantom-trace/trace_cli.cpp
  phantom-trace/truth_command.cpp phantom-trace/disparity_command.cpp)
target_link_libraries(phantom-trace PRIVATE phantom_track phantom_truth phantom_app_common phantom_io nlohmann_json::nlohmann_json opencv_imgcodecs
  opencv_calib3d opencv_highgui OpenEXR::OpenEXR)
