# Every GLSL file here is compiled at build time to SPIR-V for Vulkan 1.3 and embedded in the
# phantom_shaders library; a shader error stops the build with glslangValidator's "file:line" message.
file(GLOB PHANTOM_SHADER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag ${CMAKE_CURRENT_SOURCE_DIR}/*.comp)

set(generated_dir ${CMAKE_CURRENT_BINARY_DIR}/spirv)
file(MAKE_DIRECTORY ${generated_dir})
set(generated_headers)
set(table_includes "")
set(table_entries "")
# Shaders that sample images with one layer per view also build as NAME.multiview.EXT with
# PHANTOM_MULTIVIEW defined (shaders/include/view_images.glsl): they sample the layer of gl_ViewIndex.
set(PHANTOM_MULTIVIEW_SHADERS composite.frag camera_undistort.frag light_shading.frag light_shading_intermediates.frag)

function(phantom_embed_shader source name defines)
  string(MAKE_C_IDENTIFIER "kSpirv_${name}" symbol)
  set(header ${generated_dir}/${name}.h)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${GLSLANG_VALIDATOR} --target-env vulkan1.3 -I${CMAKE_CURRENT_SOURCE_DIR}/include ${defines}
            --vn ${symbol} --depfile ${header}.d -o ${header} ${source}
    DEPENDS ${source}
    DEPFILE ${header}.d
    COMMENT "glslang ${name}"
    VERBATIM)
  set(generated_headers ${generated_headers} ${header} PARENT_SCOPE)
  set(table_includes "${table_includes}#include \"${name}.h\"\n" PARENT_SCOPE)
  set(table_entries "${table_entries}    {\"${name}\", {${symbol}, sizeof(${symbol}) / sizeof(uint32_t)}},\n" PARENT_SCOPE)
endfunction()

foreach(source ${PHANTOM_SHADER_SOURCES})
  get_filename_component(name ${source} NAME)
  phantom_embed_shader(${source} ${name} "")
  if(name IN_LIST PHANTOM_MULTIVIEW_SHADERS)
    get_filename_component(stem ${source} NAME_WE)
    get_filename_component(extension ${source} LAST_EXT)
    phantom_embed_shader(${source} ${stem}.multiview${extension} "-DPHANTOM_MULTIVIEW")
  endif()
endforeach()

configure_file(embedded_table.cpp.in ${generated_dir}/embedded_table.cpp @ONLY)
add_library(phantom_shaders STATIC ${generated_dir}/embedded_table.cpp ${generated_headers})
target_include_directories(phantom_shaders PRIVATE ${generated_dir} PUBLIC ${PROJECT_SOURCE_DIR})
