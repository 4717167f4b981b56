cmake_minimum_required(VERSION 3.25)
project(Obscura VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(OBSCURA_BUILD_TESTS "Build the test suite" ON)
option(OBSCURA_BUILD_VIEWER "Build the GLFW viewer" ON)
option(OBSCURA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The device-fault tests make the Nth allocation, submit or wait fail (engine/vk/fault_injection.h).
option(OBSCURA_FAULT_INJECTION "Read OBSCURA_INJECT_FAULT (device faults for the tests)" ${OBSCURA_BUILD_TESTS})

option(OBSCURA_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; tests/runners/fuzz.sh)" OFF)

# -fno-sanitize=vptr: glslang is built without RTTI, so UBSan's vptr check cannot link against it.
if(OBSCURA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(OBSCURA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "OBSCURA_FUZZ needs clang (libFuzzer): configure with CXX=clang++ CC=clang")
  endif()
  # Everything is instrumented for coverage; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Vulkan REQUIRED)
find_package(glslang CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(valijson CONFIG REQUIRED) # libvalijson-dev: the OBSCURA_* extensions' JSON Schemas
find_package(glm CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng) # PNG writing (libspng-dev)
# Compressed glTF: Draco (KHR_draco_mesh_compression), meshoptimizer (EXT_meshopt_compression),
# WebP (EXT_texture_webp).
find_package(draco CONFIG REQUIRED)
find_package(meshoptimizer CONFIG REQUIRED)
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebp)
find_path(STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

# Warnings on every target of the project (third-party code is only included, never built here).
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers)

include(GNUInstallDirs)
include(cmake/Shaders.cmake)
add_subdirectory(engine)
add_subdirectory(tools)
include(cmake/ObscuraPackage.cmake) # find_package(Obscura) for other projects
if(OBSCURA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OBSCURA_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
