obscura_add_gtest(render_tests
  golden_scenes_test.cpp
  render_basics_test.cpp
  render_cli_test.cpp
  png_io_test.cpp
  readback_bands_test.cpp
  render_test_command_test.cpp
  render_suite_test.cpp
  render_shards_test.cpp
  image_compare_test.cpp
  light_kinds_test.cpp
  mip_chain_test.cpp
  srgb_test.cpp
  normal_matrix_test.cpp)
add_dependencies(render_tests obscura-render)
find_package(ZLIB REQUIRED) # crc32 for the PNG chunk check
target_link_libraries(render_tests PRIVATE ZLIB::ZLIB)

# The README gallery: every committed docs/gallery picture against what the renderer makes now
# (obscura-render --expect's metric; report in test-output/gallery/*.html). A change that alters
# them regenerates them on purpose: bash tools/dev/make-gallery.sh.
add_test(NAME Gallery.CommittedPicturesMatchTheRenderer
  COMMAND bash ${CMAKE_SOURCE_DIR}/tools/dev/make-gallery.sh --check ${CMAKE_BINARY_DIR}/test-output/gallery)
set_tests_properties(Gallery.CommittedPicturesMatchTheRenderer PROPERTIES ENVIRONMENT
  "OBSCURA_BIN_DIR=${CMAKE_BINARY_DIR}/bin;VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json;OBSCURA_VALIDATION=1;XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime;OBSCURA_CACHE_DIR=${CMAKE_BINARY_DIR}/test-cache/obscura;MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/test-cache/mesa")
# The basics of a released tool: --version of every program, the licence, batch progress.
obscura_add_gtest(release_tests release_basics_test.cpp)
add_dependencies(release_tests obscura-render)
foreach(program obscura-view obscura-bench obscura-bench-floor obscura-gl-picture obscura-scene)
  if(TARGET ${program})
    add_dependencies(release_tests ${program})
  endif()
endforeach()
