add_subdirectory(render)
if(OBSCURA_BUILD_VIEWER)
  add_subdirectory(view)
endif()
