#version 460
// Builds a texture-shading lookup table: texel (i, j), row 0 first, holds C at
// s = (i + 1/2)/N, t = (j + 1/2)/N. SHADING_TABLE_MODEL: SHADING_MODEL_PHONG or
// SHADING_MODEL_SEELIGER (shader_interface.h).
#extension GL_GOOGLE_include_directive : require
#include "map_common.glsl"
#include "shading_table.glsl"

#ifndef SHADING_TABLE_MODEL
#define SHADING_TABLE_MODEL SHADING_MODEL_PHONG
#endif

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = BINDING_MAP_OUTPUT, MAP_FORMAT) uniform writeonly image2D outputMap;
layout(push_constant, std430) uniform Push { ShadingTableParams params; };

void main() {
    const int N = params.sizes.x;
    uvec2 texel = gl_GlobalInvocationID.xy;
    if (texel.x >= uint(N) || texel.y >= uint(N)) return;
    float s = (float(texel.x) + 0.5) / float(N);
    float t = (float(texel.y) + 0.5) / float(N);
#if SHADING_TABLE_MODEL == SHADING_MODEL_PHONG
    vec3 c = phongTable(s, t, params.ambient.rgb, params.diffuse.rgb, params.specularShininess.rgb, params.specularShininess.a);
#else
    vec3 c = seeligerTable(s, t, params.ambient.rgb, params.diffuse.rgb);
#endif
    imageStore(outputMap, ivec2(texel), vec4(c, 1.0));
}
