# libFuzzer targets (OBSCURA_FUZZ=ON, clang). Built and run by tests/runners/fuzz.sh in build-fuzz/.
add_executable(fuzz_scene_loader fuzz_scene_loader.cpp)
target_link_libraries(fuzz_scene_loader PRIVATE obscura_engine)
target_link_options(fuzz_scene_loader PRIVATE -fsanitize=fuzzer)
