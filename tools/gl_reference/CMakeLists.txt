# The OpenGL fixed-function reference (Mesa's legacy GL through OSMesa, Debian
# libosmesa6-dev): what the differential tests compare with and obscura-bench times as its
# peer. Optional: without OSMesa the target does not exist and its users say so.
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
endif()
if(OSMESA_FOUND)
  add_library(obscura_gl_reference STATIC
    gl_reference.cpp
    fixed_function_state.cpp
    gl_textures.cpp
    texture_shading.cpp
    osmesa_context.cpp
    reference_maps.cpp)
  target_include_directories(obscura_gl_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(obscura_gl_reference PUBLIC obscura_engine PRIVATE obscura_cpu_reference PkgConfig::OSMESA)
else()
  message(WARNING "OSMesa not found (apt-get install libosmesa6-dev): no OpenGL reference, so no GL differential tests and no GL peer in obscura-bench")
endif()
