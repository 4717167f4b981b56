# obscura-view in a real X window: each test starts its own Xvfb (support in xvfb_display.*).
if(TARGET obscura-view)
  obscura_add_gtest(viewer_tests viewer_test.cpp xvfb_display.cpp)
  add_dependencies(viewer_tests obscura-view obscura-render obscura-scene)
  # Sends a mouse drag to the viewer's window as X events (the mouse-input test; skipped
  # without libx11-dev).
  find_package(X11)
  if(X11_FOUND)
    add_executable(obscura-x-send-drag x_send_drag.cpp)
    target_link_libraries(obscura-x-send-drag PRIVATE X11::X11)
    add_dependencies(viewer_tests obscura-x-send-drag)
    target_compile_definitions(viewer_tests PRIVATE OBSCURA_HAVE_X_SEND_DRAG=1)
  endif()
endif()
