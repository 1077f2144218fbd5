add_executable(phantom_bench
  frame_graph_bench.cpp
  ${PROJECT_SOURCE_DIR}/tests/graph/fake_devices.cpp)
target_link_libraries(phantom_bench PRIVATE phantom_hmd_lib benchmark::benchmark)
