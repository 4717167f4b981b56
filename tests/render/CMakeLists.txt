obscura_add_gtest(render_tests
  golden_scenes_test.cpp
  render_basics_test.cpp
  render_cli_test.cpp
  png_io_test.cpp
  render_test_command_test.cpp
  image_compare_test.cpp
  light_kinds_test.cpp)
add_dependencies(render_tests obscura-render)
find_package(ZLIB REQUIRED) # crc32 for the PNG chunk check
target_link_libraries(render_tests PRIVATE ZLIB::ZLIB)
