# obscura-scene apply and its library (tools/presets/): each preset on files written by other
# tools, validated and rendered, against the same technique written by hand.
obscura_add_gtest(preset_tests preset_scene_test.cpp preset_document_test.cpp tutorial_pictures_test.cpp)
target_link_libraries(preset_tests PRIVATE obscura_presets)
add_dependencies(preset_tests obscura-scene obscura-render)
# docs/tutorial.md's commands are the ones tools/dev/make-tutorial.sh ran to make its pictures.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME PresetDocs.TutorialShowsTheCommandsThatMadeItsPictures
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_tutorial.py ${CMAKE_SOURCE_DIR})
endif()
