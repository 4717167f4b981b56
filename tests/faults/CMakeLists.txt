# Faults outside the scene, as a CI machine meets them: outputs that cannot be written (exit 5),
# a damaged, full or unwritable shader cache, a batch interrupted by SIGINT or SIGTERM, and (in
# a build with fault injection) a device that fails part-way or a Vulkan driver that is missing.
set(fault_test_sources io_errors_test.cpp shader_cache_test.cpp interrupt_test.cpp)
if(OBSCURA_FAULT_INJECTION)
  list(APPEND fault_test_sources device_faults_test.cpp)
endif()
obscura_add_gtest(fault_tests ${fault_test_sources})
add_dependencies(fault_tests obscura-render)
