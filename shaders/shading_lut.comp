#version 460
// Builds a texture-shading lookup table: texel (i, j), row 0 first, holds C at
// s = (i + 1/2)/N, t = (j + 1/2)/N. TABLE_MODEL 1: Phong, 2: Seeliger.
#extension GL_GOOGLE_include_directive : require
#include "map_common.glsl"
#include "shading_table.glsl"

#ifndef TABLE_MODEL
#define TABLE_MODEL 1
#endif

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, MAP_FORMAT) uniform writeonly image2D outputMap;

// Parameters travel in the map push constants: sunDirection = ambient, lightDirection = diffuse,
// specular = (specular, shininess).
void main() {
    const int N = params.sizes.x;
    uvec2 texel = gl_GlobalInvocationID.xy;
    if (texel.x >= uint(N) || texel.y >= uint(N)) return;
    float s = (float(texel.x) + 0.5) / float(N);
    float t = (float(texel.y) + 0.5) / float(N);
#if TABLE_MODEL == 1
    vec3 c = phongTable(s, t, params.sunDirection.rgb, params.lightDirection.rgb, params.specular.rgb, params.specular.a);
#else
    vec3 c = seeligerTable(s, t, params.sunDirection.rgb, params.lightDirection.rgb);
#endif
    imageStore(outputMap, ivec2(texel), vec4(c, 1.0));
}
