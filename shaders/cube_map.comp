#version 460
// Cube map from the environment, six faces in world space with the Vulkan/GL cube
// conventions (faces +X, -X, +Y, -Y, +Z, -Z), k*k supersamples per texel.
#extension GL_GOOGLE_include_directive : require
#include "map_common.glsl"
#include "environment.glsl"
#include "cube_direction.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = BINDING_MAP_OUTPUT, MAP_FORMAT) uniform writeonly image2DArray outputMap;
layout(push_constant, std430) uniform Push { EnvironmentMapParams params; };

void main() {
    const int N = params.sizes.x, k = MAP_SAMPLES;
    uvec3 id = gl_GlobalInvocationID;
    if (id.x >= uint(N) || id.y >= uint(N)) return;
    int face = int(id.z);
    vec3 sum = vec3(0.0);
    for (int b = 0; b < k; ++b)
        for (int a = 0; a < k; ++a) {
            vec2 st = (vec2(id.xy) + (vec2(a, b) + 0.5) / float(k)) / float(N);
            vec3 d = normalize(cubeDirection(face, 2.0 * st - 1.0));
            sum += environmentColor(d, params.sunDirection.xyz);
        }
    imageStore(outputMap, ivec3(id.xy, face), vec4(sum / float(k * k), 1.0));
}
