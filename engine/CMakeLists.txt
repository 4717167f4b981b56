# The engine in three layers, each its own library; the build enforces the layering: vk/ knows
# Vulkan and nothing of glTF, scene/ knows glTF and nothing of Vulkan, render/ joins them.
# Third-party libraries are PRIVATE where no public header exposes them.

# util/: errors, logging, printf into strings and files written whole, shared by every layer.
add_library(obscura_util STATIC util/log.cpp util/error.cpp util/atomic_file.cpp util/formatted.cpp util/heap_reuse.cpp
  util/version.cpp)
target_include_directories(obscura_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# --version: the project's version and the git revision, written at every build (only a change
# of revision rewrites the header).
add_custom_target(obscura_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${CMAKE_BINARY_DIR}/generated/git_revision.h
          -P ${CMAKE_SOURCE_DIR}/cmake/GitRevision.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/git_revision.h
  COMMENT "git revision for --version")
add_dependencies(obscura_util obscura_git_revision)
set_source_files_properties(util/version.cpp PROPERTIES
  COMPILE_DEFINITIONS OBSCURA_VERSION="${PROJECT_VERSION}"
  INCLUDE_DIRECTORIES ${CMAKE_BINARY_DIR}/generated)

# image/: image files (stb_image decodes, PNG written by libspng, HDR) and their comparison (the
# render-test metric); the stb implementation
# lives here, and scene/ decodes glTF images with it.
add_library(obscura_image STATIC image/image_io.cpp image/png_encoder.cpp image/image_compare.cpp image/mip_chain.cpp
  image/srgb.cpp)
target_include_directories(obscura_image SYSTEM PUBLIC ${STB_INCLUDE_DIR})
target_link_libraries(obscura_image PUBLIC obscura_util PRIVATE PkgConfig::SPNG)

# vk/: Vulkan only (context, resources, commands, pipelines, the glslang compiler, the shaders
# embedded as text).
set(OBSCURA_EMBEDDED_SHADERS ${CMAKE_BINARY_DIR}/generated/embedded_shaders.cpp)
obscura_embed_shaders(${OBSCURA_EMBEDDED_SHADERS})
add_library(obscura_vk STATIC
  vk/context.cpp
  vk/memory_allocator.cpp
  vk/descriptor_allocator.cpp
  vk/resources.cpp
  vk/commands.cpp
  vk/pipelines.cpp
  vk/shader_compiler.cpp
  vk/shader_cache.cpp
  vk/fault_injection.cpp
  ${OBSCURA_EMBEDDED_SHADERS})
add_dependencies(obscura_vk obscura_shader_check)
# OBSCURA_INJECT_FAULT is read only in a build with fault injection (vk/fault_injection.h).
if(OBSCURA_FAULT_INJECTION)
  set_source_files_properties(vk/fault_injection.cpp PROPERTIES COMPILE_DEFINITIONS OBSCURA_FAULT_INJECTION)
endif()
target_link_libraries(obscura_vk
  PUBLIC obscura_util Vulkan::Vulkan glm::glm
  PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits Threads::Threads)

# scene/: glTF only (tinygltf, the input guard, OBSCURA_* extensions, validated against their JSON
# Schemas, docs/extensions/*/schema/, embedded as text by cmake/EmbedSchemas.cmake).
file(GLOB OBSCURA_EXTENSION_SCHEMAS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/docs/extensions/*/schema/*.schema.json)
set(OBSCURA_EMBEDDED_SCHEMAS ${CMAKE_BINARY_DIR}/generated/extension_schemas.cpp)
add_custom_command(OUTPUT ${OBSCURA_EMBEDDED_SCHEMAS}
  COMMAND ${CMAKE_COMMAND} -DOUT=${OBSCURA_EMBEDDED_SCHEMAS} -DEXTENSIONS_DIR=${CMAKE_SOURCE_DIR}/docs/extensions
          -P ${CMAKE_SOURCE_DIR}/cmake/EmbedSchemas.cmake
  DEPENDS ${OBSCURA_EXTENSION_SCHEMAS} ${CMAKE_SOURCE_DIR}/cmake/EmbedSchemas.cmake
  COMMENT "Embedding the extensions' JSON Schemas"
  VERBATIM)
# A kind of generated map is a file in scene/maps/ and one in render/maps/ (with its line in
# scene/generated_maps.def): the folders are globbed, so a new kind needs no line here.
file(GLOB OBSCURA_SCENE_MAP_KINDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scene/maps/*.cpp)
add_library(obscura_scene STATIC
  scene/generated_map.cpp
  ${OBSCURA_SCENE_MAP_KINDS}
  scene/extension_schema.cpp
  ${OBSCURA_EMBEDDED_SCHEMAS}
  scene/accessor_reader.cpp
  scene/compressed_geometry.cpp
  scene/extension_support.cpp
  scene/geometry.cpp
  scene/gltf_loader.cpp
  scene/data_uri.cpp
  scene/input_guard.cpp
  scene/obscura_extensions.cpp
  scene/procedural.cpp
  scene/webp_image.cpp)
target_link_libraries(obscura_scene
  PUBLIC obscura_util glm::glm
  PRIVATE obscura_image TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json draco::draco meshoptimizer::meshoptimizer
          PkgConfig::WEBP valijson)

# render/ (with raytrace/): executes a scene's render plan on a device. The CPU twins the tests
# compare it with are a library of their own, tools/cpu_reference, which it does not link.
# shaders/ is on its include path for shaders/shader_interface.h, shared with the GLSL.
# render/maps/: the map passes, and each kind's compute pass in a file of its own.
file(GLOB OBSCURA_RENDER_MAPS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/maps/*.cpp)
add_library(obscura_render STATIC
  render/camera.cpp
  render/render_plan.cpp
  render/gpu_scene.cpp
  render/render_target.cpp
  render/resource_limits.cpp
  render/material_bindings.cpp
  render/scene_draws.cpp
  render/normal_matrix.cpp
  render/scene_resources.cpp
  render/frame_renderer.cpp
  ${OBSCURA_RENDER_MAPS}
  render/background_pass.cpp
  raytrace/bvh.cpp
  raytrace/ray_scene.cpp
  raytrace/ray_traced_cube.cpp)
target_include_directories(obscura_render PUBLIC ${PROJECT_SOURCE_DIR}/shaders)
target_link_libraries(obscura_render
  PUBLIC obscura_vk obscura_scene obscura_image nlohmann_json::nlohmann_json glm::glm
  PRIVATE Threads::Threads)

# What the programs and tests link: the whole engine.
add_library(obscura_engine INTERFACE)
target_link_libraries(obscura_engine INTERFACE obscura_render)
