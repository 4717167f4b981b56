# The CMake package `cmake --install` writes for other projects: find_package(Obscura) gives
# imported executables Obscura::obscura-render (and the other installed programs) and
# obscura_add_render_tests() (cmake/package/ObscuraRenderTests.cmake), one ctest test per scene
# of a render-test suite. The programs are installed by their own folders (tools/*/CMakeLists.txt);
# an executable has no link interface, so the config names them itself rather than through
# install(EXPORT).
include(CMakePackageConfigHelpers)
set(OBSCURA_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/Obscura CACHE STRING
    "where cmake --install puts ObscuraConfig.cmake, relative to the prefix")

set(OBSCURA_PACKAGE_PROGRAMS obscura-render obscura-bench obscura-bench-floor obscura-scene)
if(TARGET obscura-view)
  list(APPEND OBSCURA_PACKAGE_PROGRAMS obscura-view)
endif()

set(package_dir ${CMAKE_BINARY_DIR}/package)
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/package/ObscuraConfig.cmake.in
  ${package_dir}/ObscuraConfig.cmake
  INSTALL_DESTINATION ${OBSCURA_INSTALL_CMAKEDIR}
  PATH_VARS CMAKE_INSTALL_BINDIR)
# 0.x: a new minor version may change the interface, so only the same major.minor is compatible.
write_basic_package_version_file(${package_dir}/ObscuraConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${package_dir}/ObscuraConfig.cmake ${package_dir}/ObscuraConfigVersion.cmake
              ${CMAKE_SOURCE_DIR}/cmake/package/ObscuraRenderTests.cmake
        DESTINATION ${OBSCURA_INSTALL_CMAKEDIR})
