add_library(phantom_passes STATIC
  demo_passes.cpp)
target_link_libraries(phantom_passes PUBLIC phantom_graph_exec phantom_vk PRIVATE phantom_shaders)
