#version 460
// The pbr mode's diffuse irradiance, stored as E(N) / pi, the cosine-weighted mean radiance
// about N, so that the diffuse image-based light is c_diff * texel (Lambert: (c_diff / pi) E).
// Cosine-weighted samples (pdf N.l / pi) from the environment cube at the mip level of each
// sample's solid angle (filtered importance sampling), averaged.
#extension GL_GOOGLE_include_directive : require
#include "map_common.glsl"
#include "cube_direction.glsl"
#include "ggx.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = BINDING_MAP_OUTPUT, MAP_FORMAT) uniform writeonly image2DArray outputMap;
layout(set = 0, binding = BINDING_MAP_ENVIRONMENT) uniform samplerCube sourceCube;
layout(push_constant, std430) uniform Push { ImageBasedLightParams params; };

void main() {
    const int n = params.sizes.x;
    const uint samples = uint(MAP_SAMPLES);
    uvec3 id = gl_GlobalInvocationID;
    if (id.x >= uint(n) || id.y >= uint(n)) return;
    vec2 st = (vec2(id.xy) + 0.5) / float(n);
    vec3 N = normalize(cubeDirection(int(id.z), 2.0 * st - 1.0));
    mat3 frame = frameAround(N);
    float sourceSize = params.roughnessSource.y;
    float texelSolidAngle = 4.0 * GGX_PI / (6.0 * sourceSize * sourceSize);
    vec3 sum = vec3(0.0);
    for (uint i = 0u; i < samples; ++i) {
        vec2 xi = hammersley(i, samples);
        float r = sqrt(xi.y), phi = 2.0 * GGX_PI * xi.x;
        float cosTheta = sqrt(max(1.0 - xi.y, 0.0));
        vec3 L = frame * vec3(r * cos(phi), r * sin(phi), cosTheta);
        float pdf = max(cosTheta, 1e-6) / GGX_PI;
        float lod = max(0.5 * log2(1.0 / (float(samples) * pdf * texelSolidAngle)) + 1.0, 0.0);
        sum += textureLod(sourceCube, L, lod).rgb;
    }
    imageStore(outputMap, ivec3(id.xy, int(id.z)), vec4(sum / float(samples), 1.0));
}
