# Texgen verification: the GLSL include against the CPU reference (texgen_probe.comp on the
# test device), the hard cases, and a differential test against Mesa's own fixed-function
# texgen through OSMesa (a test-only dependency: the engine never links GL).
obscura_add_gtest(texgen_tests
  texgen_probe.cpp
  texgen_accuracy_test.cpp)

# Mesa's fixed-function pipeline through OSMesa (tools/gl_reference).
obscura_add_osmesa_gtest(texgen_osmesa_tests "the texgen differential test" texgen_osmesa_test.cpp)
