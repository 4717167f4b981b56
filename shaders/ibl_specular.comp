#version 460
// The pbr mode's specular environment: the environment cube (the image-based-light source, with
// its mip chain) prefiltered with the GGX lobe for one mip level's roughness, the split-sum
// approximation's first factor (Karis 2013, with N = V = R): per texel direction R,
//   sum_k L(l_k) (N.l_k) / sum_k (N.l_k),  h_k drawn from D(h) cos(theta_h), l_k = reflect(-V, h_k).
// Each sample reads the source at the mip level whose texel matches the sample's solid angle
// (filtered importance sampling, Colbert and Krivanek 2007), so few samples give little noise.
// Level 0 holds roughness 0: the source itself. The CPU reference for the whole image-based
// light is tools/cpu_reference/pbr_reference.h (numerical integration, no split sum).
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
    vec3 R = normalize(cubeDirection(int(id.z), 2.0 * st - 1.0));
    float roughness = params.roughnessSource.x;
    vec3 color;
    if (roughness <= 0.0) {
        color = textureLod(sourceCube, R, 0.0).rgb;
    } else {
        float a = max(roughness * roughness, GGX_MIN_ALPHA);
        mat3 frame = frameAround(R);
        float sourceSize = params.roughnessSource.y;
        float texelSolidAngle = 4.0 * GGX_PI / (6.0 * sourceSize * sourceSize);
        vec3 sum = vec3(0.0);
        float weight = 0.0;
        for (uint i = 0u; i < samples; ++i) {
            vec3 h = ggxSampleHalfVector(hammersley(i, samples), a); // about z = R
            float NdotL = 2.0 * h.z * h.z - 1.0;                     // l = reflect(-z, h)
            if (NdotL <= 0.0) continue;
            vec3 L = frame * vec3(2.0 * h.z * h.x, 2.0 * h.z * h.y, NdotL);
            // pdf in l: D(h) NdotH / (4 VdotH), and VdotH = NdotH here.
            float pdf = ggxDistribution(h.z, a) * 0.25;
            float sampleSolidAngle = 1.0 / (float(samples) * pdf);
            float lod = max(0.5 * log2(sampleSolidAngle / texelSolidAngle) + 1.0, 0.0);
            sum += textureLod(sourceCube, L, lod).rgb * NdotL;
            weight += NdotL;
        }
        color = sum / max(weight, 1e-12);
    }
    imageStore(outputMap, ivec3(id.xy, int(id.z)), vec4(color, 1.0));
}
