#version 460
// Phong map: a sphere map holding the Phong highlight of the first light, colour =
// specular * max(r.L, 0)^n with r as for the sphere map and L the unit direction from the eye
// to the light, both in eye space (docs/scene-format.md, OBSCURA_environment.phongMap).
#extension GL_GOOGLE_include_directive : require
#include "common_math.glsl"
#include "map_common.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = BINDING_MAP_OUTPUT, MAP_FORMAT) uniform writeonly image2D outputMap;
layout(push_constant, std430) uniform Push { PhongMapParams params; };

void main() {
    const int N = params.sizes.x, k = MAP_SAMPLES;
    uvec2 texel = gl_GlobalInvocationID.xy;
    if (texel.x >= uint(N) || texel.y >= uint(N)) return;
    vec3 sum = vec3(0.0);
    for (int b = 0; b < k; ++b)
        for (int a = 0; a < k; ++a) {
            vec3 r = sphereMapReflection(sphereMapDiscPoint(texel, uvec2(a, b), k, N));
            sum += params.specularShininess.rgb * safePow(max(dot(r, params.lightDirection.xyz), 0.0), params.specularShininess.a);
        }
    imageStore(outputMap, ivec2(texel), vec4(sum / float(k * k), 1.0));
}
