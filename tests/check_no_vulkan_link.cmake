# Fails if BINARY is linked against the Vulkan loader.
execute_process(COMMAND ldd ${BINARY} OUTPUT_VARIABLE libraries RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "ldd failed on ${BINARY}")
endif()
if(libraries MATCHES "libvulkan")
  message(FATAL_ERROR "${BINARY} links the Vulkan loader:\n${libraries}")
endif()
message(STATUS "${BINARY} links no Vulkan library")
