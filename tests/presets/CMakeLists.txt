# obscura-scene apply and its library (tools/presets/): each preset on files written by other
# tools, validated and rendered, against the same technique written by hand.
obscura_add_gtest(preset_tests preset_scene_test.cpp preset_document_test.cpp)
target_link_libraries(preset_tests PRIVATE obscura_presets)
add_dependencies(preset_tests obscura-scene obscura-render)
