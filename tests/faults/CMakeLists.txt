# Faults outside the scene, as a CI machine meets them: outputs that cannot be written (exit 5),
# a damaged, full or unwritable shader cache, a batch interrupted by SIGINT or SIGTERM.
obscura_add_gtest(fault_tests
  io_errors_test.cpp
  shader_cache_test.cpp
  interrupt_test.cpp)
add_dependencies(fault_tests obscura-render)
