# Graph compiler tests: no GPU and no Vulkan library (phantom_graph links the headers only).
add_executable(phantom_graph_tests
  graph/fake_devices.cpp
  graph/compile_schedule_test.cpp
  graph/compile_errors_test.cpp
  graph/memory_plan_test.cpp)
target_link_libraries(phantom_graph_tests PRIVATE phantom_graph GTest::gtest_main)
target_include_directories(phantom_graph_tests PRIVATE ${PROJECT_SOURCE_DIR})
include(GoogleTest)
gtest_discover_tests(phantom_graph_tests DISCOVERY_TIMEOUT 60)
