# cmake -DSOURCE_DIR=... -DOUTPUT=... -P GitRevision.cmake: writes OUTPUT, a header defining
# OBSCURA_GIT_REVISION as `git describe --always --dirty` of SOURCE_DIR ("unknown" outside a git
# checkout or without git). Run at every build; the file changes only when the revision does,
# so only engine/util/version.cpp recompiles then.
find_program(GIT_EXECUTABLE git)
set(revision "unknown")
if(GIT_EXECUTABLE)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty
                  WORKING_DIRECTORY ${SOURCE_DIR}
                  OUTPUT_VARIABLE described RESULT_VARIABLE result
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(result EQUAL 0 AND NOT described STREQUAL "")
    set(revision "${described}")
  endif()
endif()
file(CONFIGURE OUTPUT ${OUTPUT} CONTENT "#define OBSCURA_GIT_REVISION \"${revision}\"\n" @ONLY)
