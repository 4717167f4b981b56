# The suite manifest's JSON Schema (docs/render-tests/obscura-suite.schema.json), embedded as text.
set(OBSCURA_SUITE_SCHEMA ${CMAKE_SOURCE_DIR}/docs/render-tests/obscura-suite.schema.json)
set(OBSCURA_EMBEDDED_SUITE_SCHEMA ${CMAKE_BINARY_DIR}/generated/suite_schema.cpp)
add_custom_command(OUTPUT ${OBSCURA_EMBEDDED_SUITE_SCHEMA}
  COMMAND ${CMAKE_COMMAND} -DIN=${OBSCURA_SUITE_SCHEMA} -DOUT=${OBSCURA_EMBEDDED_SUITE_SCHEMA}
          -DNAMESPACE=obscura::render_tool -DFUNCTION=suiteManifestSchemaText
          -P ${CMAKE_SOURCE_DIR}/cmake/EmbedTextFile.cmake
  DEPENDS ${OBSCURA_SUITE_SCHEMA} ${CMAKE_SOURCE_DIR}/cmake/EmbedTextFile.cmake
  COMMENT "Embedding the suite manifest's JSON Schema"
  VERBATIM)

add_executable(obscura-render
  main.cpp
  batch.cpp
  interrupt.cpp
  jobs.cpp
  list_tests.cpp
  outcome.cpp
  render_job.cpp
  scene_prefetch.cpp
  shard.cpp
  command_line.cpp
  expectation.cpp
  provenance.cpp
  suite.cpp
  suite_manifest.cpp
  ${OBSCURA_EMBEDDED_SUITE_SCHEMA}
  reports.cpp
  html_report.cpp
  report_files.cpp
  results.cpp
  merge_reports.cpp)
target_include_directories(obscura-render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(obscura-render PRIVATE obscura_engine CLI11::CLI11 nlohmann_json::nlohmann_json valijson)
install(TARGETS obscura-render RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
