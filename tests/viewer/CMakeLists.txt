# obscura-view in a real X window: each test starts its own Xvfb (support in xvfb_display.*).
if(TARGET obscura-view)
  obscura_add_gtest(viewer_tests viewer_test.cpp xvfb_display.cpp)
  add_dependencies(viewer_tests obscura-view obscura-render)
endif()
