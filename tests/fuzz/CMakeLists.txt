# Every reader of outside input, fed one input at a time (fuzz_input.h): by a libFuzzer target
# each in the fuzz build (PHANTOM_FUZZ=ON), and by the regression test over the inputs the fuzzers
# found (regressions/) in the normal build.
add_library(phantom_fuzz_input STATIC fuzz_input.cpp)
target_include_directories(phantom_fuzz_input PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(phantom_fuzz_input PUBLIC PHANTOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# target: the reader's glue and the libraries it reads with
set(PHANTOM_FUZZ_SCENE scene_input.cpp phantom_scene_file)
set(PHANTOM_FUZZ_MESH mesh_input.cpp phantom_scene)
set(PHANTOM_FUZZ_BAKE bake_input.cpp phantom_bake)
set(PHANTOM_FUZZ_PROBE probe_input.cpp phantom_sh)
set(PHANTOM_FUZZ_CALIBRATION calibration_input.cpp phantom_track)
set(PHANTOM_FUZZ_CLI cli_input.cpp phantom_fuzz_cli)

# The three programs' CLI11 set-ups, without their main(): parsing needs no device.
add_library(phantom_fuzz_cli STATIC
  ${PROJECT_SOURCE_DIR}/apps/common/cli_options.cpp
  ${PROJECT_SOURCE_DIR}/apps/common/progress.cpp
  ${PROJECT_SOURCE_DIR}/apps/phantom-bake/bake_cli.cpp
  ${PROJECT_SOURCE_DIR}/apps/phantom-bake/bake_command.cpp
  ${PROJECT_SOURCE_DIR}/apps/phantom-bake/probe_command.cpp
  ${PROJECT_SOURCE_DIR}/apps/phantom-hmd/hmd_options.cpp
  ${PROJECT_SOURCE_DIR}/apps/phantom-hmd/stereo_input.cpp
  ${PROJECT_SOURCE_DIR}/apps/phantom-trace/trace_cli.cpp)
target_include_directories(phantom_fuzz_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(phantom_fuzz_cli PUBLIC CLI11::CLI11 phantom_bake phantom_sh phantom_track PRIVATE phantom_io
  nlohmann_json::nlohmann_json)

if(PHANTOM_FUZZ)
  function(phantom_fuzz_target name reader)
    list(GET PHANTOM_FUZZ_${reader} 0 glue)
    list(GET PHANTOM_FUZZ_${reader} 1 library)
    add_executable(fuzz_${name} fuzz_${name}.cpp ${glue})
    target_link_libraries(fuzz_${name} PRIVATE phantom_fuzz_input ${library})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endfunction()
  phantom_fuzz_target(scene SCENE)
  phantom_fuzz_target(mesh_obj MESH)
  phantom_fuzz_target(mesh_ply MESH)
  phantom_fuzz_target(mesh_gltf MESH)
  phantom_fuzz_target(bake_file BAKE)
  phantom_fuzz_target(probe_exr PROBE)
  phantom_fuzz_target(probe_hdr PROBE)
  phantom_fuzz_target(probe_pfm PROBE)
  phantom_fuzz_target(calibration CALIBRATION)
  phantom_fuzz_target(stereo_calibration CALIBRATION)
  phantom_fuzz_target(cli CLI)
else()
  add_executable(phantom_fuzz_regression_tests regression_test.cpp scene_input.cpp mesh_input.cpp bake_input.cpp
    probe_input.cpp calibration_input.cpp cli_input.cpp)
  target_link_libraries(phantom_fuzz_regression_tests PRIVATE phantom_fuzz_input phantom_fuzz_cli phantom_scene_file
    GTest::gtest_main)
  gtest_discover_tests(phantom_fuzz_regression_tests DISCOVERY_TIMEOUT 60)
endif()
