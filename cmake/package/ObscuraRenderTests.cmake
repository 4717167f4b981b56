# obscura_add_render_tests(SUITE DIR [NAME SUITE_NAME] [OUT_DIR DIR] [LABELS LABEL...]
#                          [ARGS ARG...] [ENVIRONMENT VAR=VALUE...] [TIMEOUT SECONDS]
#                          [PROGRAM EXECUTABLE])
#
# Registers one ctest test per scene of the render-test suite DIR (a folder of scenes with their
# expected images and, optionally, its manifest obscura-suite.json; docs/render-tests.md). The
# tests are what `obscura-render --suite DIR --list-tests` lists, read when CMake configures:
#   - named SUITE_NAME/RELATIVE_PATH (the suite's name from the manifest, or NAME), in the
#     listing's sorted order, so `ctest -I 3,5` counts them as `ctest -N` shows them;
#   - each runs `obscura-render --suite DIR --only RELATIVE_PATH --out-dir OUT_DIR ARGS...`, which
#     applies the manifest's settings for that scene: exit 0 passes, an image that differs (4),
#     bad input (1) or a device failure (3) fails the test;
#   - labelled with the suite's name, the scene's labels from the manifest and LABELS, so
#     `ctest -L LABEL` selects them;
#   - a scene the manifest marks as skipped is reported by ctest as skipped, with its reason.
# OUT_DIR (default ${CMAKE_CURRENT_BINARY_DIR}/obscura-render-tests/SUITE_NAME) receives the
# rendered and difference images. PROGRAM defaults to the imported Obscura::obscura-render.
# Adding or removing a scene, or editing the manifest, reconfigures at the next build.
function(obscura_add_render_tests)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "SUITE;NAME;OUT_DIR;TIMEOUT;PROGRAM" "LABELS;ARGS;ENVIRONMENT")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "obscura_add_render_tests: unknown arguments '${arg_UNPARSED_ARGUMENTS}' "
                        "(SUITE, NAME, OUT_DIR, LABELS, ARGS, ENVIRONMENT, TIMEOUT, PROGRAM)")
  endif()
  if(NOT arg_SUITE)
    message(FATAL_ERROR "obscura_add_render_tests: SUITE DIR is required (the folder of the suite's scenes)")
  endif()
  get_filename_component(suite "${arg_SUITE}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NOT IS_DIRECTORY "${suite}")
    message(FATAL_ERROR "obscura_add_render_tests: SUITE '${arg_SUITE}' is not a folder (looked at ${suite})")
  endif()

  if(NOT arg_PROGRAM)
    set(arg_PROGRAM Obscura::obscura-render)
  endif()
  set(program "${arg_PROGRAM}")
  if(TARGET "${arg_PROGRAM}")
    get_target_property(program "${arg_PROGRAM}" IMPORTED_LOCATION)
    if(NOT program)
      message(FATAL_ERROR "obscura_add_render_tests: PROGRAM ${arg_PROGRAM} is not an imported executable "
                          "(the suite is listed when CMake configures, so the program must exist then)")
    endif()
  endif()

  set(name_args "")
  if(arg_NAME)
    set(name_args --suite-name "${arg_NAME}")
  endif()
  execute_process(COMMAND "${program}" --suite "${suite}" --list-tests ${name_args}
                  RESULT_VARIABLE status OUTPUT_VARIABLE listing ERROR_VARIABLE errors)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "obscura_add_render_tests: '${program} --suite ${suite} --list-tests' failed "
                        "(exit ${status}):\n${errors}")
  endif()
  string(JSON suite_name ERROR_VARIABLE json_error GET "${listing}" suite)
  if(json_error)
    message(FATAL_ERROR "obscura_add_render_tests: the listing of ${suite} has no \"suite\" name "
                        "(${json_error}):\n${listing}")
  endif()
  string(JSON count ERROR_VARIABLE json_error LENGTH "${listing}" tests)
  if(json_error)
    message(FATAL_ERROR "obscura_add_render_tests: the listing of ${suite} has no \"tests\" array "
                        "(${json_error}):\n${listing}")
  endif()

  set(out_dir "${arg_OUT_DIR}")
  if(NOT out_dir)
    set(out_dir "${CMAKE_CURRENT_BINARY_DIR}/obscura-render-tests/${suite_name}")
  endif()
  get_filename_component(out_dir "${out_dir}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")

  if(count GREATER 0)
    math(EXPR last "${count} - 1")
    foreach(index RANGE ${last})
      string(JSON test GET "${listing}" tests ${index} name)
      set(labels "${suite_name}" ${arg_LABELS})
      string(JSON label_count ERROR_VARIABLE no_labels LENGTH "${listing}" tests ${index} labels)
      if(NOT no_labels AND label_count GREATER 0)
        math(EXPR last_label "${label_count} - 1")
        foreach(label_index RANGE ${last_label})
          string(JSON label GET "${listing}" tests ${index} labels ${label_index})
          list(APPEND labels "${label}")
        endforeach()
      endif()
      set(test_name "${suite_name}/${test}")
      add_test(NAME "${test_name}"
               COMMAND "${arg_PROGRAM}" --suite "${suite}" --only "${test}" --out-dir "${out_dir}" ${name_args} ${arg_ARGS})
      # obscura-render prints a line starting "SKIP " for a scene the manifest skips.
      set_tests_properties("${test_name}" PROPERTIES LABELS "${labels}" SKIP_REGULAR_EXPRESSION "^SKIP ;\nSKIP ")
      if(arg_ENVIRONMENT)
        set_tests_properties("${test_name}" PROPERTIES ENVIRONMENT "${arg_ENVIRONMENT}")
      endif()
      if(arg_TIMEOUT)
        set_tests_properties("${test_name}" PROPERTIES TIMEOUT "${arg_TIMEOUT}")
      endif()
    endforeach()
  endif()

  # The listing follows the folder and the manifest: a scene added or removed, or the manifest
  # edited, makes the next build configure again.
  file(GLOB_RECURSE scenes CONFIGURE_DEPENDS "${suite}/*.gltf" "${suite}/*.glb")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${program}")
  if(EXISTS "${suite}/obscura-suite.json")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${suite}/obscura-suite.json")
  endif()
endfunction()
