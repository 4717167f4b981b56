set(OBSCURA_EMBEDDED_SHADERS ${CMAKE_BINARY_DIR}/generated/embedded_shaders.cpp)
obscura_embed_shaders(${OBSCURA_EMBEDDED_SHADERS})

add_library(obscura_engine STATIC
  util/log.cpp
  util/atomic_file.cpp
  vk/context.cpp
  vk/resources.cpp
  vk/commands.cpp
  vk/pipelines.cpp
  vk/shader_compiler.cpp
  ${OBSCURA_EMBEDDED_SHADERS}
  scene/accessor_reader.cpp
  scene/compressed_geometry.cpp
  scene/extension_support.cpp
  scene/geometry.cpp
  scene/gltf_loader.cpp
  scene/input_guard.cpp
  scene/obscura_extensions.cpp
  scene/webp_image.cpp
  image/image_io.cpp
  image/image_compare.cpp
  render/camera.cpp
  render/render_plan.cpp
  render/gpu_scene.cpp
  render/render_target.cpp
  render/resource_limits.cpp
  render/renderer.cpp
  render/maps/map_passes.cpp
  render/maps/map_reference.cpp
  render/maps/scene_cube_pass.cpp
  raytrace/bvh.cpp
  raytrace/ray_scene.cpp
  raytrace/ray_traced_cube.cpp
  raytrace/reflection_methods.cpp
  texgen/texgen_reference.cpp
)
add_dependencies(obscura_engine obscura_shader_check)
target_include_directories(obscura_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(obscura_engine SYSTEM PUBLIC ${STB_INCLUDE_DIR})
target_compile_options(obscura_engine PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
target_link_libraries(obscura_engine PUBLIC
  Vulkan::Vulkan glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
  PkgConfig::SPNG TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json glm::glm Threads::Threads)
target_link_libraries(obscura_engine PRIVATE draco::draco meshoptimizer::meshoptimizer PkgConfig::WEBP)
