add_executable(obscura-scene main.cpp)
target_link_libraries(obscura-scene PRIVATE obscura_presets CLI11::CLI11)
install(TARGETS obscura-scene RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
