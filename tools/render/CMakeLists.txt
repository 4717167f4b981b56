add_executable(obscura-render
  main.cpp
  batch.cpp
  interrupt.cpp
  jobs.cpp
  outcome.cpp
  render_job.cpp
  scene_prefetch.cpp
  reports.cpp)
target_link_libraries(obscura-render PRIVATE obscura_engine CLI11::CLI11)
install(TARGETS obscura-render RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
