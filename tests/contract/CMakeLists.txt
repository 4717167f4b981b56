# The scene contract's points against references the renderer did not produce: the environment
# background against the sky formula and the source images, colour backgrounds and their
# defaults, the output size from the camera's aspectRatio, maps without a source.
obscura_add_gtest(contract_tests background_test.cpp output_size_test.cpp)
add_dependencies(contract_tests obscura-render)
