#version 460
// A cube map of the scene from one point, ray traced (the reference for the rasterised scene
// cube, engine/render/maps/scene_cube_pass.h): texel (i, j) of face f looks along
// cubeDirection(f, 2 (i + 1/2, j + 1/2) / N - 1), the faces in the Vulkan/GL order of
// shaders/cube_map.comp.
#extension GL_GOOGLE_include_directive : require
#include "raytrace.glsl"
#include "cube_direction.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 1, binding = 0, rgba16f) uniform writeonly image2DArray outputMap;
layout(push_constant, std430) uniform Params {
    vec4 origin;  // world
    ivec4 sizes;  // x = N, y = skip node (-1: none)
} params;

void main() {
    const int N = params.sizes.x;
    uvec3 id = gl_GlobalInvocationID;
    if (id.x >= uint(N) || id.y >= uint(N)) return;
    vec2 st = (vec2(id.xy) + 0.5) / float(N);
    vec3 d = normalize(cubeDirection(int(id.z), 2.0 * st - 1.0));
    imageStore(outputMap, ivec3(id.xy, int(id.z)), vec4(rtRadiance(params.origin.xyz, d, params.sizes.y), 1.0));
}
