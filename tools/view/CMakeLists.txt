# obscura-view: the interactive viewer (GLFW window, Vulkan swapchain, Dear ImGui overlay).
# Dear ImGui comes from Debian's libimgui-dev; its static library already contains the GLFW
# and Vulkan backends (imgui_impl_glfw.o, imgui_impl_vulkan.o), so nothing is compiled here.
find_package(glfw3 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_executable(obscura-view
  main.cpp
  viewer.cpp
  window.cpp
  swapchain.cpp
  presenter.cpp
  orbit_camera.cpp
  effect_toggles.cpp
  overlay.cpp
  script.cpp)
target_link_libraries(obscura-view PRIVATE obscura_engine CLI11::CLI11 glfw PkgConfig::IMGUI)
install(TARGETS obscura-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
