# The scene contract's points against references the renderer did not produce: the environment
# background against the sky formula and the source images, colour backgrounds and their
# defaults, the output size from the camera's aspectRatio, maps without a source.
obscura_add_gtest(contract_tests background_test.cpp output_size_test.cpp)
add_dependencies(contract_tests obscura-render)
if(TARGET obscura_gl_reference)
  obscura_add_gtest(contract_osmesa_tests contract_osmesa_test.cpp mip_chain_osmesa_test.cpp)
  target_link_libraries(contract_osmesa_tests PRIVATE obscura_gl_reference)
else()
  message(WARNING "no OpenGL reference (OSMesa): the contract's GL comparisons are not built")
endif()
