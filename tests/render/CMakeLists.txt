obscura_add_gtest(render_tests
  golden_scenes_test.cpp
  render_basics_test.cpp
  render_cli_test.cpp)
add_dependencies(render_tests obscura-render)
