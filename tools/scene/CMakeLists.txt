add_executable(obscura-scene main.cpp)
# obscura_engine for the render plan the output must make (no device is opened).
target_link_libraries(obscura-scene PRIVATE obscura_presets obscura_engine CLI11::CLI11)
install(TARGETS obscura-scene RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
