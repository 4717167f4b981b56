# Lighting mode gl: shaders/gl_lighting.glsl against Mesa's real fixed-function lighting
# (tools/gl_reference, OSMesa) and against a double-precision CPU evaluation of the contract's
# formula for the hard cases.
obscura_add_osmesa_gtest(gl_lighting_osmesa_tests "the gl lighting differential test" gl_lighting_osmesa_test.cpp)

obscura_add_gtest(gl_lighting_tests gl_lighting_hard_cases_test.cpp)

# Lighting mode pbr against the double-precision truth of tools/cpu_reference/pbr_reference.h
# (the BRDF integrated over the environment numerically, the punctual lights in closed form).
obscura_add_gtest(pbr_tests pbr_accuracy_test.cpp pbr_samples_test.cpp)
target_link_libraries(pbr_tests PRIVATE obscura_cpu_reference)
