# obscura-gl-picture (tools/dev/make-gallery.sh): needs the OpenGL reference (OSMesa).
if(TARGET obscura_gl_reference)
  add_executable(obscura-gl-picture gl_picture.cpp)
  target_link_libraries(obscura-gl-picture PRIVATE obscura_gl_reference CLI11::CLI11)
endif()
