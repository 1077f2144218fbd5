# One file per pass: what it reads, what it writes, what it records. Vulkan and GLM only.
add_library(phantom_passes STATIC
  camera_format.cpp
  camera_state.cpp
  camera_staging_ring.cpp
  camera_undistort.cpp
  camera_upload.cpp
  composite.cpp
  fire_groups.cpp
  fire_light_placement.cpp
  fire_particles.cpp
  fullscreen_image.cpp
  light_shading.cpp
  lit_surfaces.cpp
  mirror_ball_unwrap.cpp
  mixed_reality_lighting.cpp
  phantom_depth.cpp
  plane_irradiance.cpp
  probe_upload.cpp
  readback.cpp
  real_composite.cpp
  receiver_shadow.cpp
  sh_placement.cpp
  sh_projection.cpp
  sh_smoothing.cpp
  sh_vertex_lighting.cpp
  shadow_mask.cpp
  shadow_mask_bits.cpp
  shadow_silhouette.cpp
  shadow_volume_stencil.cpp
  spin_triangle.cpp)
target_link_libraries(phantom_passes PUBLIC phantom_graph_exec phantom_vk phantom_lighting glm::glm)
