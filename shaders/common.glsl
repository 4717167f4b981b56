// Shared interface of the mesh pipelines: per-frame data (set 0), per-material data
// (set 1) and the per-draw push constants, declared once in shader_interface.h for C++ and GLSL.
#ifndef OBSCURA_COMMON_GLSL
#define OBSCURA_COMMON_GLSL
#include "common_math.glsl"
#include "shader_interface.h"

layout(set = SET_FRAME, binding = BINDING_FRAME_UNIFORMS, std140) uniform FrameBlock { FrameData frame; };
layout(set = SET_MATERIAL, binding = BINDING_MATERIAL_UNIFORMS, std140) uniform MaterialBlock { MaterialData material; };
layout(push_constant, std430) uniform DrawBlock { DrawData draw; };

#endif
