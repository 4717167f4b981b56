// The pbr lighting mode (docs/scene-format.md, "pbr"): glTF 2.0's metallic-roughness BRDF
// (Appendix B, ggx.glsl) lit by the KHR_lights_punctual lights in closed form and by the
// environment through the split-sum approximation, whose three maps compute passes build
// (ibl_specular.comp, ibl_irradiance.comp, brdf_table.comp). Per pixel, in eye space.
#ifndef OBSCURA_PBR_GLSL
#define OBSCURA_PBR_GLSL
#include "ggx.glsl"

layout(set = SET_MATERIAL, binding = BINDING_SPECULAR_ENVIRONMENT) uniform samplerCube specularEnvironment;
layout(set = SET_MATERIAL, binding = BINDING_IRRADIANCE) uniform samplerCube irradianceMap;
layout(set = SET_MATERIAL, binding = BINDING_BRDF_TABLE) uniform sampler2D brdfTable;
#ifndef SPECULAR_LEVELS
#define SPECULAR_LEVELS 1
#endif

// The surface as the BRDF sees it.
struct PbrSurface {
    vec3 base;       // base colour: factor x vertex colour x texel (linear)
    float metallic;  // factor x texel B
    float roughness; // factor x texel G
    float occlusion; // 1 + strength (texel R - 1): scales the image-based light only
};

// f(l, v) (N.l) for one direction l, glTF Appendix B:
//   f = (1 - F) c_diff / pi + F D Vis,  F0 = mix(0.04, base, metallic), c_diff = base (1 - metallic).
vec3 pbrReflected(PbrSurface s, vec3 N, vec3 V, vec3 L) {
    float NdotL = dot(N, L);
    if (NdotL <= 0.0) return vec3(0.0);
    float a = max(s.roughness * s.roughness, GGX_MIN_ALPHA);
    vec3 H = safeNormalize(L + V, N);
    float NdotV = dot(N, V), NdotH = clamp(dot(N, H), 0.0, 1.0), VdotH = dot(V, H);
    vec3 F0 = mix(vec3(0.04), s.base, s.metallic);
    vec3 cDiff = s.base * (1.0 - s.metallic);
    vec3 F = fresnelSchlick(F0, VdotH);
    vec3 f = (1.0 - F) * cDiff / GGX_PI + F * (ggxDistribution(NdotH, a) * ggxVisibility(NdotL, NdotV, a));
    return f * NdotL;
}

// The image-based light: specular = prefiltered(R, roughness) (F0 A + B), diffuse = c_diff E(N)/pi,
// both times the occlusion. eyeToWorld turns eye-space directions to the world, where the maps are.
vec3 pbrImageBasedLight(PbrSurface s, vec3 N, vec3 V, mat3 eyeToWorld) {
    float NdotV = clamp(dot(N, V), 0.0, 1.0);
    vec3 R = eyeToWorld * reflect(-V, N);
    vec3 prefiltered = textureLod(specularEnvironment, R, s.roughness * float(SPECULAR_LEVELS - 1)).rgb;
    vec2 scaleBias = texture(brdfTable, vec2(NdotV, s.roughness)).rg;
    vec3 F0 = mix(vec3(0.04), s.base, s.metallic);
    vec3 specular = prefiltered * (F0 * scaleBias.x + scaleBias.y);
    vec3 diffuse = s.base * (1.0 - s.metallic) * texture(irradianceMap, eyeToWorld * N).rgb;
    return (specular + diffuse) * s.occlusion;
}

#endif
