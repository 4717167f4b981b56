# The test suite. Every test runs on lavapipe (the ICD is pinned) with
# VK_LAYER_KHRONOS_validation on; a validation message fails the test.
find_package(GTest REQUIRED)
include(GoogleTest)

# The environment (ICD, validation, caches) is set by support/test_main.cpp.

add_library(obscura_test_support STATIC
  support/image_compare.cpp
  support/test_gpu.cpp
  support/run_command.cpp
  support/test_folder.cpp)
target_include_directories(obscura_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(obscura_test_support PUBLIC
  OBSCURA_SOURCE_DIR="${CMAKE_SOURCE_DIR}" OBSCURA_BUILD_DIR="${CMAKE_BINARY_DIR}")
target_link_libraries(obscura_test_support PUBLIC obscura_engine obscura_cpu_reference GTest::gtest)

# obscura_add_gtest(NAME SOURCES...): a GoogleTest executable (main in support/test_main.cpp);
# each test is its own ctest entry.
function(obscura_add_gtest name)
  add_executable(${name} ${ARGN})
  target_sources(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests/support/test_main.cpp)
  target_link_libraries(${name} PRIVATE obscura_test_support)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120)
endfunction()

# obscura_add_osmesa_gtest(NAME WHAT SOURCES...): the same for a test that compares with OpenGL's
# fixed function (tools/gl_reference, OSMesa); without OSMesa a warning says WHAT is not built.
function(obscura_add_osmesa_gtest name what)
  if(TARGET obscura_gl_reference)
    obscura_add_gtest(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE obscura_gl_reference)
  else()
    message(WARNING "no OpenGL reference (OSMesa): ${what} (${name}) is not built")
  endif()
endfunction()

add_subdirectory(render)
add_subdirectory(vk) # the Vulkan layer alone (memory blocks, descriptor pools), always built with the tests
add_subdirectory(interface) # the C++/GLSL interface check, always built with the tests
add_subdirectory(faults)    # faults outside the scene (failing writes, ...), always built with the tests
add_subdirectory(presets)   # obscura-scene apply (tools/presets/), always built with the tests
add_subdirectory(package)   # the installed CMake package and the container's package list, always built with the tests
# Each area of the suite keeps its own CMakeLists.txt; those present are included.
# OBSCURA_TEST_AREAS narrows a developer's build to some of them.
set(OBSCURA_TEST_AREAS "loader;plan;texgen;lighting;maps;effects;robustness;viewer;bench;scene_environment;contract" CACHE STRING "test areas to build")
foreach(area ${OBSCURA_TEST_AREAS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# Every scene in scenes/ passes the Khronos glTF validator with no error. tools/run-tests.sh
# installs it (npm gltf-validator) into build/node_modules.
find_program(NODE_EXECUTABLE node)
if(NODE_EXECUTABLE)
  add_test(NAME GltfValidator.ScenesHaveNoErrors
    COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/validate_scenes.js
            ${CMAKE_BINARY_DIR}/node_modules ${CMAKE_SOURCE_DIR}/scenes)
  # The compressed corpus (tools/dev/make-compressed-corpus.sh) is valid glTF as the tools wrote it.
  add_test(NAME GltfValidator.CompressedCorpusHasNoErrors
    COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/validate_scenes.js
            ${CMAKE_BINARY_DIR}/node_modules ${CMAKE_SOURCE_DIR}/tests/data/compressed)
  # The OBSCURA_* JSON Schemas (docs/extensions/*/schema/) through an outside validator, ajv
  # (npm ajv@8, installed by tools/run-tests.sh): every scene, example and good test file
  # validates, every bad-input case that is a schema matter fails at its expected path.
  add_test(NAME ExtensionSchemas.AjvAcceptsTheScenesAndRefusesTheBadCases
    COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/validate_extensions.js
            ${CMAKE_BINARY_DIR}/node_modules ${CMAKE_SOURCE_DIR})
  # Each extension's example (docs/extensions/*/example.gltf) is valid glTF.
  foreach(extension OBSCURA_texgen OBSCURA_bump OBSCURA_texture_shading OBSCURA_environment)
    add_test(NAME GltfValidator.ExampleHasNoErrors.${extension}
      COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/validate_scenes.js
              ${CMAKE_BINARY_DIR}/node_modules ${CMAKE_SOURCE_DIR}/docs/extensions/${extension})
  endforeach()
endif()

# Each extension's example renders (obscura-render exits 0 on lavapipe with validation on).
foreach(extension OBSCURA_texgen OBSCURA_bump OBSCURA_texture_shading OBSCURA_environment)
  add_test(NAME ExtensionExamples.Render.${extension}
    COMMAND $<TARGET_FILE:obscura-render> ${CMAKE_SOURCE_DIR}/docs/extensions/${extension}/example.gltf
            -o ${CMAKE_BINARY_DIR}/test-output/extension-examples/${extension}.png --width 256)
  set_tests_properties(ExtensionExamples.Render.${extension} PROPERTIES ENVIRONMENT
    "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json;OBSCURA_VALIDATION=1;XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime;OBSCURA_CACHE_DIR=${CMAKE_BINARY_DIR}/test-cache/obscura;MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/test-cache/mesa")
endforeach()

# The C++ tree follows .clang-format (tools/dev/format.sh formats it).
find_program(CLANG_FORMAT_EXECUTABLE clang-format REQUIRED)
add_test(NAME Format.TreeFollowsClangFormat COMMAND bash ${CMAKE_SOURCE_DIR}/tools/dev/format.sh --check)
# No function in engine/ or tools/ over 80 lines (the allowance file names what is left to split).
add_test(NAME Format.NoFunctionOver80Lines
  COMMAND python3 ${CMAKE_SOURCE_DIR}/tests/runners/check-function-length.py ${CMAKE_SOURCE_DIR})

# Every mutant of tests/runners/mutants.txt still applies (its line occurs once) and its test filters
# select tests, so the mutation run (tests/runners/mutate.sh) cannot rot silently.
add_test(NAME Mutants.EveryMutantAppliesToTheTree COMMAND bash ${CMAKE_SOURCE_DIR}/tests/runners/mutate.sh --verify ${CMAKE_BINARY_DIR})
set_tests_properties(Mutants.EveryMutantAppliesToTheTree PROPERTIES ENVIRONMENT "XDG_RUNTIME_DIR=/tmp")
