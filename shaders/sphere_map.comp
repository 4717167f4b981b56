#version 460
// Sphere map from the environment: colour = environment(R_view^-1 r) per texel, averaged
// over k*k supersamples (docs/scene-format.md, OBSCURA_environment.sphereMap).
#extension GL_GOOGLE_include_directive : require
#include "map_common.glsl"
#include "environment.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = BINDING_MAP_OUTPUT, MAP_FORMAT) uniform writeonly image2D outputMap;
layout(push_constant, std430) uniform Push { EnvironmentMapParams params; };

void main() {
    const int N = params.sizes.x, k = MAP_SAMPLES;
    uvec2 texel = gl_GlobalInvocationID.xy;
    if (texel.x >= uint(N) || texel.y >= uint(N)) return;
    vec3 sum = vec3(0.0);
    for (int b = 0; b < k; ++b)
        for (int a = 0; a < k; ++a) {
            vec3 r = sphereMapReflection(sphereMapDiscPoint(texel, uvec2(a, b), k, N));
            mat3 eyeToWorld = mat3(params.eyeToWorld[0].xyz, params.eyeToWorld[1].xyz, params.eyeToWorld[2].xyz);
            vec3 world = normalize(eyeToWorld * r);
            sum += environmentColor(world, params.sunDirection.xyz);
        }
    imageStore(outputMap, ivec2(texel), vec4(sum / float(k * k), 1.0));
}
