add_executable(phantom_bench
  frame_graph_bench.cpp
  ${PROJECT_SOURCE_DIR}/tests/graph/fake_devices.cpp)
target_link_libraries(phantom_bench PRIVATE phantom_hmd_lib benchmark::benchmark)

add_executable(phantom_sh_bench sh_bench.cpp)
target_link_libraries(phantom_sh_bench PRIVATE phantom_bake phantom_passes benchmark::benchmark)
target_compile_definitions(phantom_sh_bench PRIVATE PHANTOM_BENCH_DATA="${PROJECT_SOURCE_DIR}/tests/data")

add_executable(phantom_camera_upload_bench camera_upload_bench.cpp)
target_link_libraries(phantom_camera_upload_bench PRIVATE phantom_passes phantom_track)
target_compile_definitions(phantom_camera_upload_bench PRIVATE PHANTOM_BENCH_DATA="${PROJECT_SOURCE_DIR}/tests/data")

add_executable(phantom_tracking_bench tracking_bench.cpp)
target_link_libraries(phantom_tracking_bench PRIVATE phantom_track opencv_imgproc)

add_executable(phantom_sh_study sh_study.cpp svg_plot.cpp)
target_link_libraries(phantom_sh_study PRIVATE phantom_bake phantom_reference)
target_compile_definitions(phantom_sh_study PRIVATE PHANTOM_BENCH_DATA="${PROJECT_SOURCE_DIR}/tests/data")

add_executable(phantom_shadow_volume_bench shadow_volume_bench.cpp)
target_link_libraries(phantom_shadow_volume_bench PRIVATE phantom_passes phantom_scene phantom_track)

add_executable(phantom_fire_bench fire_bench.cpp)
target_link_libraries(phantom_fire_bench PRIVATE phantom_passes phantom_reference)

add_executable(phantom_lighting_bench lighting_bench.cpp)
target_link_libraries(phantom_lighting_bench PRIVATE phantom_passes phantom_scene phantom_track phantom_reference)

add_executable(phantom_table_plot table_plot.cpp svg_plot.cpp)
target_include_directories(phantom_table_plot PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(phantom_table_plot PRIVATE CLI11::CLI11)
