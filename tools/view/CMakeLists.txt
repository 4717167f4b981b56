# obscura-view: the interactive viewer (GLFW window, Vulkan swapchain or MIT-SHM, Dear ImGui overlay).
# Dear ImGui comes from Debian's libimgui-dev; its static library already contains the GLFW
# and Vulkan backends (imgui_impl_glfw.o, imgui_impl_vulkan.o), so nothing is compiled here.
find_package(glfw3 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
# The MIT-SHM presenting path: libX11 and libXext (Debian's libx11-dev, libxext-dev; GLFW's glfw3native.h
# for X11 also includes Xrandr.h: libxrandr-dev).
find_package(X11 REQUIRED)
if(NOT X11_XShm_FOUND OR NOT X11_Xext_FOUND)
  message(FATAL_ERROR "obscura-view needs the MIT-SHM headers and libXext (Debian package libxext-dev)")
endif()

add_executable(obscura-view
  main.cpp
  viewer.cpp
  window.cpp
  swapchain.cpp
  presenter.cpp
  swapchain_presenter.cpp
  shm_presenter.cpp
  present_path.cpp
  x_shm_window.cpp
  orbit_camera.cpp
  effect_toggles.cpp
  overlay.cpp
  preset_editor.cpp
  script.cpp)
target_link_libraries(obscura-view PRIVATE obscura_engine obscura_presets CLI11::CLI11 glfw PkgConfig::IMGUI X11::X11 X11::Xext)
install(TARGETS obscura-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
