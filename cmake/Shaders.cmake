# Every GLSL file in shaders/ is (1) checked by glslangValidator at build time, so a
# GLSL error fails the build rather than a user's render, and (2) embedded into the
# engine as text, so the binaries find their shaders wherever they are installed and
# glslang compiles only the variants a scene needs at run time.
file(GLOB OBSCURA_SHADER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.glsl
     ${CMAKE_SOURCE_DIR}/shaders/*.vert ${CMAKE_SOURCE_DIR}/shaders/*.frag
     ${CMAKE_SOURCE_DIR}/shaders/*.comp ${CMAKE_SOURCE_DIR}/shaders/*.h)

set(OBSCURA_SHADER_STAMPS)
foreach(src ${OBSCURA_SHADER_SOURCES})
  get_filename_component(name ${src} NAME)
  get_filename_component(ext ${src} EXT)
  if(ext STREQUAL ".glsl" OR ext STREQUAL ".h")
    continue() # includes are checked through the stages that include them
  endif()
  set(stamp ${CMAKE_BINARY_DIR}/shader-check/${name}.spv)
  # The variant defines below switch on every optional block at once so that all code
  # paths are type-checked; OBSCURA_CHECK_ALL_VARIANTS is read by the shaders.
  add_custom_command(OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/shader-check
    COMMAND ${GLSLANG_VALIDATOR} --quiet --target-env vulkan1.3 -DOBSCURA_CHECK_ALL_VARIANTS=1
            -I${CMAKE_SOURCE_DIR}/shaders -o ${stamp} ${src}
    DEPENDS ${OBSCURA_SHADER_SOURCES}
    COMMENT "glslangValidator ${name}"
    VERBATIM)
  list(APPEND OBSCURA_SHADER_STAMPS ${stamp})
endforeach()
add_custom_target(obscura_shader_check ALL DEPENDS ${OBSCURA_SHADER_STAMPS})

# Called from the directory whose target compiles the generated file (custom command outputs
# are visible only in the directory that defines them).
function(obscura_embed_shaders out)
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out} -DSHADER_DIR=${CMAKE_SOURCE_DIR}/shaders
            -P ${CMAKE_SOURCE_DIR}/cmake/EmbedShaders.cmake
    DEPENDS ${OBSCURA_SHADER_SOURCES} ${CMAKE_SOURCE_DIR}/cmake/EmbedShaders.cmake
    COMMENT "Embedding shaders"
    VERBATIM)
endfunction()
