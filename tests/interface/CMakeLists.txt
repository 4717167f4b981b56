# shaders/shader_interface.h seen by C++ and by glslang must agree: checked after linking
# (a difference fails the build) and as a test.
add_executable(shader_interface_check shader_interface_check.cpp)
target_link_libraries(shader_interface_check PRIVATE obscura_engine glslang::glslang glslang::SPIRV
                      glslang::glslang-default-resource-limits)
add_custom_command(TARGET shader_interface_check POST_BUILD
  COMMAND shader_interface_check
  COMMENT "Checking that C++ and GLSL agree on shaders/shader_interface.h")
add_test(NAME ShaderInterface.CxxAndGlslLayoutsAgree COMMAND shader_interface_check)
