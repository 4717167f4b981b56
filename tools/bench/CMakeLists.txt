# obscura-bench (accuracy against time; performance against floors and GL). The error arithmetic is a library of its own so that
# tests/bench can check it without a device.
add_library(obscura_bench_metrics STATIC metrics.cpp)
target_include_directories(obscura_bench_metrics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(obscura_bench_metrics PUBLIC obscura_image) # image/srgb.h

add_executable(obscura-bench main.cpp bench_common.cpp accuracy.cpp perf.cpp goals.cpp frame_goals.cpp)
target_link_libraries(obscura-bench PRIVATE obscura_engine obscura_cpu_reference obscura_bench_metrics CLI11::CLI11)
target_compile_definitions(obscura-bench PRIVATE OBSCURA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(obscura-bench obscura-render) # the start-up measurements run it as a child

# The floor programs as their own executable, without the GL peer (floor_main.cpp says why).
add_executable(obscura-bench-floor floor_main.cpp floors.cpp)
target_link_libraries(obscura-bench-floor PRIVATE obscura_engine nlohmann_json::nlohmann_json)
add_dependencies(obscura-bench obscura-bench-floor)

# The OpenGL fixed-function peer (tools/gl_reference); without OSMesa the peer columns stay empty.
if(TARGET obscura_gl_reference)
  target_sources(obscura-bench PRIVATE gl_peer.cpp)
  target_link_libraries(obscura-bench PRIVATE obscura_gl_reference)
else()
  target_sources(obscura-bench PRIVATE gl_peer_none.cpp)
endif()
install(TARGETS obscura-bench obscura-bench-floor RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
