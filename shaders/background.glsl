// The background pipeline's push constants, declared in shader_interface.h for C++ and GLSL.
#ifndef OBSCURA_BACKGROUND_GLSL
#define OBSCURA_BACKGROUND_GLSL
#include "shader_interface.h"

layout(push_constant, std430) uniform BackgroundBlock { BackgroundParams background; };

#endif
