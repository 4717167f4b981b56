# Lighting mode gl: shaders/gl_lighting.glsl against Mesa's real fixed-function lighting
# (tools/gl_reference, OSMesa) and against a double-precision CPU evaluation of the contract's
# formula for the hard cases.
if(TARGET obscura_gl_reference)
  obscura_add_gtest(gl_lighting_osmesa_tests gl_lighting_osmesa_test.cpp)
  target_link_libraries(gl_lighting_osmesa_tests PRIVATE obscura_gl_reference)
else()
  message(WARNING "no OpenGL reference (OSMesa): the gl lighting differential test is not built")
endif()

obscura_add_gtest(gl_lighting_tests gl_lighting_hard_cases_test.cpp)
