# The CPU twins of the renderer, in double precision: texgen (texgen_reference), the generated
# maps (map_reference) and the scenes the accuracy bench reflects by each method
# (reflection_methods), and the pbr lighting mode's truth (pbr_reference: its BRDF integrated over
# the environment numerically). The tests, the bench and tools/gl_reference compare with them; the
# renderer, the viewer and obscura-render do not link them.
# maps/: each kind of generated map's part (scene/generated_maps.def), globbed.
file(GLOB OBSCURA_REFERENCE_MAP_KINDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/maps/*.cpp)
add_library(obscura_cpu_reference STATIC
  texgen_reference.cpp
  map_reference.cpp
  ${OBSCURA_REFERENCE_MAP_KINDS}
  reflection_methods.cpp
  pbr_reference.cpp)
target_include_directories(obscura_cpu_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(obscura_cpu_reference PUBLIC obscura_engine)
