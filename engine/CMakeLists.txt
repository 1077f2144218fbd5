if(NOT PHANTOM_FUZZ)  # the fuzz build (tests/fuzz) has no Vulkan
# The frame graph's declaration and compile step: Vulkan headers only, no Vulkan library, so its
# tests run on a machine without any Vulkan driver.
add_library(phantom_graph STATIC
  graph/access.cpp
  graph/builder.cpp
  graph/compile.cpp
  graph/dump.cpp
  graph/memory_plan.cpp
  graph/pass_context.cpp
  graph/structure.cpp)
target_include_directories(phantom_graph PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(phantom_graph PUBLIC Vulkan::Headers)
endif()

# The light and fire records the passes and the CPU reference share (header-only), below both.
add_library(phantom_lighting INTERFACE)
target_include_directories(phantom_lighting INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(phantom_lighting INTERFACE glm::glm)

# Writing outputs through a temporary name (standard library only).
add_library(phantom_io STATIC io/atomic_file.cpp)
target_include_directories(phantom_io PUBLIC ${PROJECT_SOURCE_DIR})

if(NOT PHANTOM_FUZZ)
# The Vulkan core: instance, device, memory, resources, pipelines, timestamps, debug names.
add_library(phantom_vk STATIC
  vk/check.cpp
  vk/context.cpp
  vk/debug.cpp
  vk/fault_injection.cpp
  vk/descriptors.cpp
  vk/memory.cpp
  vk/one_shot.cpp
  vk/pipelines.cpp
  vk/resources.cpp
  vk/timestamps.cpp)
target_include_directories(phantom_vk PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(phantom_vk PUBLIC Vulkan::Vulkan glm::glm PRIVATE phantom_shaders)

# Executing compiled graphs on a Vulkan device.
find_package(Threads REQUIRED)
add_library(phantom_graph_exec STATIC graph/execute.cpp)
target_link_libraries(phantom_graph_exec PUBLIC phantom_graph phantom_vk Threads::Threads)
endif()

if(NOT PHANTOM_CORE_ONLY)
  # Spherical harmonics and light probes (OpenEXR, stb_image for Radiance .hdr).
  add_library(phantom_sh STATIC
    sh/basis.cpp
    sh/irradiance.cpp
    sh/latlong_projection.cpp
    sh/lighting_order.cpp
    sh/live_placement.cpp
    sh/probe.cpp
    sh/probe_blend.cpp
    sh/probe_io.cpp
    sh/probe_io_pfm.cpp
    sh/probe_io_exr.cpp
    sh/probe_io_radiance.cpp
    sh/quadrature.cpp
    sh/rotation.cpp)
  target_include_directories(phantom_sh PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(phantom_sh PUBLIC glm::glm OpenEXR::OpenEXR PRIVATE PkgConfig::STB)

  # CPU references of what the passes compute (tests and accuracy figures).
  add_library(phantom_reference STATIC
    reference/fire_reference.cpp
    reference/irradiance_reference.cpp
    reference/light_reference.cpp
    reference/mirror_ball_reference.cpp
    reference/path_tracer.cpp
    reference/probe_sampler.cpp
    reference/shadow_reference.cpp
    reference/transfer_reference.cpp)
  target_link_libraries(phantom_reference PUBLIC phantom_sh phantom_scene phantom_lighting phantom_track PRIVATE phantom_bake embree opencv_calib3d)
endif()

if(NOT PHANTOM_CORE_ONLY)
  # Meshes from files (assimp) and the Embree bake of SH transfer.
  add_library(phantom_scene STATIC scene/gltf_data_uris.cpp scene/mesh.cpp scene/mesh_topology.cpp scene/ply_bounds.cpp scene/shadow_caster.cpp
    scene/shapes.cpp)
  target_include_directories(phantom_scene PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(phantom_scene PUBLIC glm::glm PRIVATE assimp::assimp)

  add_library(phantom_bake STATIC
    bake/hemisphere_samples.cpp
    bake/ray_scene.cpp
    bake/sh_block_sum.cpp
    bake/transfer_bake.cpp
    bake/transfer_file.cpp)
  target_link_libraries(phantom_bake PUBLIC phantom_scene phantom_sh embree Threads::Threads PRIVATE phantom_io)
  # The bake's hot loops (engine/bake/simd_clones.h): vectorised, and the same bits in every
  # instruction-set version (no contraction into FMA; sqrt need not set errno).
  set_source_files_properties(bake/hemisphere_samples.cpp bake/sh_block_sum.cpp PROPERTIES
    COMPILE_OPTIONS "-O3;-ffp-contract=off;-fno-math-errno")
endif()

if(NOT PHANTOM_CORE_ONLY)
  # The real world in: calibration and AprilTag detection (OpenCV, libapriltag).
  add_library(phantom_track STATIC
    track/calibration.cpp
    track/camera_projection.cpp
    track/capture.cpp
    track/capture_thread.cpp
    track/demo_camera.cpp
    track/disparity.cpp
    track/marker_map.cpp
    track/phantom_trace.cpp
    track/pose_filter.cpp
    track/pose_velocity.cpp
    track/render_pose.cpp
    track/stereo_calibration.cpp
    track/storage_shape.cpp
    track/storage_text.cpp
    track/stereo_capture.cpp
    track/stereo_chessboard.cpp
    track/stereo_rectify.cpp
    track/synthetic_tag.cpp
    track/tag_detector.cpp
    track/tag_pose.cpp
    track/tracker.cpp
    track/tracking_thread.cpp
    track/tracking_state.cpp
    track/undistort_map.cpp)
  target_include_directories(phantom_track PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(phantom_track PUBLIC opencv_core glm::glm phantom_scene PRIVATE phantom_io opencv_imgproc opencv_imgcodecs opencv_videoio opencv_calib3d apriltag::apriltag Threads::Threads
    nlohmann_json::nlohmann_json)
endif()

if(NOT PHANTOM_CORE_ONLY)
  # Scene files (JSON): camera, input, markers, phantoms, probe, virtual objects, receivers.
  add_library(phantom_scene_file STATIC scene/scene_file.cpp)
  target_link_libraries(phantom_scene_file PUBLIC phantom_track glm::glm PRIVATE nlohmann_json::nlohmann_json)

  # The synthetic real world of a scene file, for the ground truth of a frame (path-traced).
  add_library(phantom_truth STATIC reference/frame_error.cpp reference/truth_files.cpp reference/truth_world.cpp)
  target_link_libraries(phantom_truth PUBLIC phantom_reference phantom_scene_file opencv_core
    PRIVATE phantom_track phantom_io OpenEXR::OpenEXR opencv_imgcodecs opencv_imgproc opencv_quality)
endif()
