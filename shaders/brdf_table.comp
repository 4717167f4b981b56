#version 460
// The split-sum approximation's second factor: for N.V = s and roughness = t at texel centres
// (texel (i, j) at s = (i + 0.5) / N, t = (j + 0.5) / N, row 0 first), with V = (sqrt(1 - s^2), 0, s)
// and N = z, the scale A and bias B of F0 in the specular directional albedo:
//   integral of F D Vis (N.l) dl = F0 A + B,  A = E[(1 - Fc) w], B = E[Fc w], Fc = (1 - V.H)^5,
// with h drawn from D(h) cos(theta_h) and the weight w = Vis (N.L) 4 (V.H) / (N.H) (the BRDF over
// the pdf in l). Stored as (A, B, 0, 1).
#extension GL_GOOGLE_include_directive : require
#include "map_common.glsl"
#include "ggx.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = BINDING_MAP_OUTPUT, MAP_FORMAT) uniform writeonly image2D outputMap;
layout(push_constant, std430) uniform Push { ImageBasedLightParams params; };

void main() {
    const int n = params.sizes.x;
    const uint samples = uint(MAP_SAMPLES);
    uvec2 id = gl_GlobalInvocationID.xy;
    if (id.x >= uint(n) || id.y >= uint(n)) return;
    float NdotV = (float(id.x) + 0.5) / float(n);
    float roughness = (float(id.y) + 0.5) / float(n);
    float a = max(roughness * roughness, GGX_MIN_ALPHA);
    vec3 V = vec3(sqrt(1.0 - NdotV * NdotV), 0.0, NdotV);
    float A = 0.0, B = 0.0;
    for (uint i = 0u; i < samples; ++i) {
        vec3 H = ggxSampleHalfVector(hammersley(i, samples), a);
        float VdotH = dot(V, H);
        vec3 L = 2.0 * VdotH * H - V;
        float NdotL = L.z;
        if (NdotL <= 0.0 || VdotH <= 0.0) continue;
        float w = ggxVisibility(NdotL, NdotV, a) * NdotL * 4.0 * VdotH / H.z;
        float m = 1.0 - VdotH;
        float Fc = m * m * m * m * m;
        A += (1.0 - Fc) * w;
        B += Fc * w;
    }
    imageStore(outputMap, ivec2(id), vec4(A / float(samples), B / float(samples), 0.0, 1.0));
}
