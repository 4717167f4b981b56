# The scene contract's points against references the renderer did not produce: the environment
# background against the sky formula and the source images, colour backgrounds and their
# defaults, the output size from the camera's aspectRatio, maps without a source, the alpha-mask
# cutoff, the encoding of the maps --dump-maps writes.
obscura_add_gtest(contract_tests background_test.cpp output_size_test.cpp alpha_mask_test.cpp dump_maps_test.cpp)
add_dependencies(contract_tests obscura-render)
obscura_add_osmesa_gtest(contract_osmesa_tests "the contract's GL comparisons" contract_osmesa_test.cpp mip_chain_osmesa_test.cpp)
