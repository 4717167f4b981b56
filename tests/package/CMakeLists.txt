# The installed package (cmake/ObscuraPackage.cmake) as another project and a container see it:
# `cmake --install` into a prefix of the build tree once (the fixture), then each test uses it.
set(package_work ${CMAKE_BINARY_DIR}/test-output/package)
set(installed ${package_work}/prefix)
set(lavapipe_environment
  "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json;XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime;OBSCURA_CACHE_DIR=${CMAKE_BINARY_DIR}/test-cache/obscura;MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/test-cache/mesa")

add_test(NAME Package.InstallsIntoAPrefix
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DPREFIX=${installed}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_into_prefix.cmake)
set_tests_properties(Package.InstallsIntoAPrefix PROPERTIES FIXTURES_SETUP obscura_installed)

# find_package(Obscura 0.1) from a project outside the tree: the version, an imported target for
# every installed program, the render-test function; a version of another minor is refused.
set(find_package_args -S ${CMAKE_CURRENT_SOURCE_DIR}/find-package -DCMAKE_PREFIX_PATH=${installed}
    -DEXPECTED_VERSION=${PROJECT_VERSION} -DEXPECTED_BIN_DIR=${installed}/${CMAKE_INSTALL_BINDIR})
add_test(NAME Package.FindPackageGivesTheProgramsAndTheFunction
  COMMAND ${CMAKE_COMMAND} ${find_package_args} -B ${package_work}/find-package -DWANTED_VERSION=${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
math(EXPR next_minor "${PROJECT_VERSION_MINOR} + 1")
add_test(NAME Package.FindPackageRefusesAnotherMinorVersion
  COMMAND ${CMAKE_COMMAND} ${find_package_args} -B ${package_work}/find-package-other -DWANTED_VERSION=${PROJECT_VERSION_MAJOR}.${next_minor})
set_tests_properties(Package.FindPackageRefusesAnotherMinorVersion PROPERTIES
  PASS_REGULAR_EXPRESSION "compatible with requested version \"${PROJECT_VERSION_MAJOR}\\.${next_minor}\"")
# The package is relocatable: a copy of the prefix elsewhere finds its own programs.
set(moved ${package_work}/moved-prefix)
add_test(NAME Package.FindPackageFollowsAMovedPrefix
  COMMAND bash -c "rm -rf '${moved}' && cp -a '${installed}' '${moved}' && \"$0\" \"$@\"" ${CMAKE_COMMAND}
          -S ${CMAKE_CURRENT_SOURCE_DIR}/find-package -B ${package_work}/find-package-moved -DCMAKE_PREFIX_PATH=${moved}
          -DEXPECTED_VERSION=${PROJECT_VERSION} -DEXPECTED_BIN_DIR=${moved}/${CMAKE_INSTALL_BINDIR}
          -DWANTED_VERSION=${PROJECT_VERSION})
set_tests_properties(Package.FindPackageGivesTheProgramsAndTheFunction Package.FindPackageRefusesAnotherMinorVersion
  Package.FindPackageFollowsAMovedPrefix PROPERTIES FIXTURES_REQUIRED obscura_installed)

# tools/runtime-packages.txt (the Dockerfile's packages) against what the installed obscura-render
# loads while it renders with validation on: nothing missing, nothing needless.
add_test(NAME Package.RuntimePackagesAreWhatObscuraRenderLoads
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_runtime_packages.py ${CMAKE_SOURCE_DIR}/tools/runtime-packages.txt
          ${installed}/${CMAKE_INSTALL_BINDIR}/obscura-render ${CMAKE_SOURCE_DIR}/scenes/gltf_plain.gltf
          -o ${package_work}/runtime-packages.png --width 64 --validation)
set_tests_properties(Package.RuntimePackagesAreWhatObscuraRenderLoads PROPERTIES
  FIXTURES_REQUIRED obscura_installed ENVIRONMENT "${lavapipe_environment}")

# examples/render-tests as a user's project: configured against the installed package, its ctest
# runs one test per scene (-j2, -L, -I), reports the manifest's skip as skipped and a changed
# image as a failing test.
add_test(NAME Package.OutsideProjectsCtestRunsOneTestPerScene
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/outside_project_test.py ${installed}
          ${CMAKE_SOURCE_DIR}/examples/render-tests ${package_work}/outside-project)
# The example CI workflow's own commands (examples/render-tests/github-actions.yml): two shards
# on two "runners", the merge on a third.
add_test(NAME Package.CiExampleRunsTheWorkflowsCommands
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/ci_example_test.py ${CMAKE_SOURCE_DIR}/examples/render-tests
          ${installed}/${CMAKE_INSTALL_BINDIR} ${package_work}/ci-example)
set_tests_properties(Package.OutsideProjectsCtestRunsOneTestPerScene Package.CiExampleRunsTheWorkflowsCommands
  PROPERTIES FIXTURES_REQUIRED obscura_installed ENVIRONMENT "${lavapipe_environment}")
