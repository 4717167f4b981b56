# cmake -DBUILD_DIR=... -DPREFIX=... -P install_into_prefix.cmake: a fresh `cmake --install` of
# the build into PREFIX (stripped: the tests need the programs, not their debug information).
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}" --strip
                RESULT_VARIABLE status COMMAND_ECHO STDOUT)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD_DIR} --prefix ${PREFIX} failed (exit ${status})")
endif()
