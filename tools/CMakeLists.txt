# What users run: render/, view/, bench/, scene/ (obscura-scene; presets/ is its library, the viewer's too). What only tests and the bench compare with:
# cpu_reference/ (the CPU twins) and gl_reference/ (the OpenGL peer). dev/: development tools.
add_subdirectory(cpu_reference)
add_subdirectory(gl_reference)
add_subdirectory(presets)
add_subdirectory(scene)
add_subdirectory(render)
add_subdirectory(bench)
add_subdirectory(dev/gallery)
if(OBSCURA_BUILD_VIEWER)
  add_subdirectory(view)
endif()
