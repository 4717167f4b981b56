# obscura_presets: the techniques applied to any glTF file, as JSON edits of the document
# (gltf_document) by presets; linked by obscura-scene (tools/scene/) and obscura-view.
add_library(obscura_presets STATIC
  gltf_document.cpp
  preset_settings.cpp
  preset_targets.cpp
  default_images.cpp
  presets.cpp)
target_include_directories(obscura_presets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(obscura_presets PUBLIC obscura_scene nlohmann_json::nlohmann_json PRIVATE obscura_image glm::glm)
