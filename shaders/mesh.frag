#version 460
// The mesh fragment shader: material colour, lighting, then the effect texture combined as
// OpenGL's texture environment does (texture unit 0's result is the fragment colour for unit 1).
#extension GL_GOOGLE_include_directive : require
#include "variants.glsl"
#include "common.glsl"
#include "lighting.glsl"
#include "texgen.glsl"
#include "tone_map.glsl"
#ifdef LIGHTING_PBR
#include "pbr.glsl"
#endif
#ifdef RAY_TRACED
#define RT_SET SET_RAY_TRACE
#include "raytrace.glsl"
#endif

#ifdef VARYING_EYE_POSITION
layout(location = 0) in vec3 inEyePosition;
#endif
#ifdef VARYING_EYE_NORMAL
layout(location = 1) in vec3 inEyeNormal;
#endif
#ifdef VARYING_TEXCOORD
layout(location = 2) in vec4 inTexcoord; // xy: base colour UV, zw: TEXCOORD_0
#endif
#ifdef VARYING_COLOR
layout(location = 3) in vec4 inColor; // baseColorFactor x vertex colour
#endif
#if defined(TEXGEN) && !defined(TEXGEN_PER_FRAGMENT)
layout(location = 4) in vec4 inEffectCoord;
#endif
#ifdef TEXGEN_PER_FRAGMENT
layout(location = 7) in vec4 inObjectPosition;
#endif
#ifdef VARYING_EYE_TANGENT
layout(location = 5) in vec4 inEyeTangent;
#endif
#if defined(TEXTURE_SHADING) && defined(SHADING_PER_VERTEX)
layout(location = 6) in vec2 inShadingCoord;
#endif
#ifdef LIGHTING_GL
layout(location = 8) in vec4 inFrontColor;
#ifdef LIGHTING_GL_TWO_SIDED
layout(location = 9) in vec4 inBackColor;
#endif
#endif
#ifdef LIGHTING_PER_FRAGMENT
layout(location = 10) flat in LitConstants inLitConstants; // from mesh.vert, locations 10-12
layout(location = 16) flat in vec4 inLights[2 * LIGHT_SLOTS];
#endif
#ifdef LIGHTING_PBR
layout(location = 13) flat in vec3 inEyeToWorld[3]; // the view's inverse rotation, for the maps' world lookups
#endif
#ifdef HAS_METALLIC_ROUGHNESS_TEXTURE
layout(set = SET_MATERIAL, binding = BINDING_METALLIC_ROUGHNESS_TEXTURE) uniform sampler2D metallicRoughnessTexture;
#endif
#ifdef HAS_OCCLUSION_TEXTURE
layout(set = SET_MATERIAL, binding = BINDING_OCCLUSION_TEXTURE) uniform sampler2D occlusionTexture;
#endif
#ifdef HAS_EMISSIVE_TEXTURE
layout(set = SET_MATERIAL, binding = BINDING_EMISSIVE_TEXTURE) uniform sampler2D emissiveTexture;
#endif
#if defined(BUMP) || defined(NORMAL_TEXTURE)
layout(set = SET_MATERIAL, binding = BINDING_DETAIL_TEXTURE) uniform sampler2D detailTexture; // height (bump) or tangent-space normals
#endif
#ifdef TEXTURE_SHADING
layout(set = SET_MATERIAL, binding = BINDING_SHADING_TABLE) uniform sampler2D shadingTable;
#endif
#ifdef BUMP
#include "bump.glsl"
#endif

#ifdef HAS_BASE_COLOR_TEXTURE
layout(set = SET_MATERIAL, binding = BINDING_BASE_COLOR_TEXTURE) uniform sampler2D baseColorTexture;
#endif
#ifdef TEXGEN
#ifdef EFFECT_CUBE
layout(set = SET_MATERIAL, binding = BINDING_EFFECT_TEXTURE) uniform samplerCube effectTexture;
#else
layout(set = SET_MATERIAL, binding = BINDING_EFFECT_TEXTURE) uniform sampler2D effectTexture;
#endif
#endif

layout(location = 0) out vec4 outColor;

vec4 combine(vec4 Cf, vec4 Ct) {
#if COMBINE == COMBINE_MODULATE
    return Cf * Ct;
#elif COMBINE == COMBINE_REPLACE
    return Ct;
#elif COMBINE == COMBINE_DECAL
    return vec4(mix(Cf.rgb, Ct.rgb, Ct.a), Cf.a);
#else // ADD
    return vec4(min(Cf.rgb + Ct.rgb, vec3(1.0)), Cf.a * Ct.a);
#endif
}

// The normal lighting and texture shading use: the interpolated normal, flipped on back faces
// (glTF double-sided), then perturbed by the normal texture or Blinn's bump mapping.
#ifdef VARYING_EYE_NORMAL
vec3 shadingNormal() {
    vec3 N = normalizeModerate(inEyeNormal, vec3(0.0, 0.0, 1.0), gl_FrontFacing ? 1.0 : -1.0);
#ifdef VARYING_EYE_TANGENT
    vec3 T = safeNormalize(inEyeTangent.xyz - N * dot(N, inEyeTangent.xyz), vec3(1.0, 0.0, 0.0));
    vec3 B = cross(N, T) * (inEyeTangent.w < 0.0 ? -1.0 : 1.0);
    vec3 tn = texture(detailTexture, inTexcoord.zw).xyz * 2.0 - 1.0;
    tn.xy *= material.bumpParams.y;
    N = safeNormalize(mat3(T, B, N) * tn, N);
#endif
#ifdef BUMP
    N = blinnBumpNormal(N, inEyePosition, inTexcoord.zw, detailTexture, material.bumpParams.x);
#endif
    return N;
}
#endif

#ifdef RAY_TRACED
// OBSCURA_texgen "rayTraced": the exact mirror reflection. r = reflect(u, n) in eye space with
// the interpolated normal, taken to world space and traced from the surface point, moved off
// the surface along n so the ray does not hit its own triangle.
vec3 rayTracedReflection() {
    vec3 n = safeNormalize(inEyeNormal, vec3(0.0, 0.0, 1.0));
    if (!gl_FrontFacing) n = -n;
    vec3 r = reflect(safeNormalize(inEyePosition, vec3(0.0, 0.0, -1.0)), n);
    mat3 eyeToWorld = mat3(frame.viewInverse);
    vec3 origin = (frame.viewInverse * vec4(inEyePosition, 1.0)).xyz;
    float scale = max(max(abs(origin.x), abs(origin.y)), max(abs(origin.z), 1.0));
    return rtRadiance(origin + (eyeToWorld * n) * (1e-4 * scale), eyeToWorld * r, -1);
}
#endif

void main() {
#ifdef VARYING_COLOR
    vec4 base = inColor;
#else
    vec4 base = vec4(1.0); // lit per vertex (LIGHTING_GL): the colour comes with inFrontColor
#endif
#ifdef HAS_BASE_COLOR_TEXTURE
    vec4 baseTexel = texture(baseColorTexture, inTexcoord.xy);
    base *= baseTexel;
#endif
#ifdef ALPHA_MASK
    if (base.a < material.emissiveAlphaCutoff.a) discard;
#endif
    vec4 color = base;
#ifdef VARYING_EYE_NORMAL
    vec3 N = shadingNormal(); // texgen, in the vertex shader, uses the normal as given (GL)
#endif
#ifdef LIGHTING_PER_FRAGMENT
    // The material inputs of this pixel (docs/scene-format.md, "Lighting of plain glTF materials"):
    // the factors times the metallic-roughness texel (B metal, G rough), the emissive texel and
    // the occlusion texel scaled by its strength. These textures use TEXCOORD_0 as given.
    float metallic = inLitConstants.metallicRoughness.x, roughness = inLitConstants.metallicRoughness.y;
#ifdef HAS_METALLIC_ROUGHNESS_TEXTURE
    vec4 metallicRoughnessTexel = texture(metallicRoughnessTexture, inTexcoord.zw);
    metallic *= metallicRoughnessTexel.b;
    roughness *= metallicRoughnessTexel.g;
#endif
    float occlusion = 1.0;
#ifdef HAS_OCCLUSION_TEXTURE
    occlusion = 1.0 + inLitConstants.metallicRoughness.z * (texture(occlusionTexture, inTexcoord.zw).r - 1.0);
#endif
    vec3 ke = inLitConstants.emissiveShininess.rgb;
#ifdef HAS_EMISSIVE_TEXTURE
    ke *= texture(emissiveTexture, inTexcoord.zw).rgb;
#endif
#ifdef LIGHTING_PBR
    PbrSurface surface = PbrSurface(base.rgb, metallic, roughness, occlusion);
    vec3 V = normalizeModerate(-inEyePosition, vec3(0.0, 0.0, 1.0), 1.0);
    vec3 lit = ke + pbrImageBasedLight(surface, N, V, mat3(inEyeToWorld[0], inEyeToWorld[1], inEyeToWorld[2]));
    for (int i = 0; i < lightCount(); ++i) {
        float attenuation;
        vec3 L = lightDirection(i, inLights[2 * i], inEyePosition, attenuation);
        lit += pbrReflected(surface, N, V, L) * (inLights[2 * i + 1].rgb * attenuation);
    }
    color.rgb = lit;
#else
#ifdef HAS_METALLIC_ROUGHNESS_TEXTURE
    float shininess = shininessOf(roughness);
#else
    float shininess = inLitConstants.emissiveShininess.a;
#endif
    color.rgb = evaluateLighting(inEyePosition, N, base.rgb, metallic, shininess, ke, occlusion, inLitConstants, inLights);
#endif
#endif
#ifdef LIGHTING_GL
    // Lit per vertex (gl_lighting.glsl); the side by the triangle's facing on screen, as GL's
    // two-sided lighting; then texture unit 0 (the base-colour texture, MODULATE).
#ifdef LIGHTING_GL_TWO_SIDED
    color = gl_FrontFacing ? inFrontColor : inBackColor;
#else
    color = inFrontColor;
#endif
#ifdef HAS_BASE_COLOR_TEXTURE
    color *= baseTexel;
#endif
#endif
#ifdef TEXTURE_SHADING
    // The table's colour replaces lighting; it is combined with the unlit material colour.
#ifdef SHADING_PER_VERTEX
    vec2 st = inShadingCoord; // Gouraud-interpolated, as in the original technique
#else
    vec2 st = textureShadingCoordinates(inEyePosition, N, TEXTURE_SHADING);
#endif
    color = combine(base, vec4(texture(shadingTable, st).rgb, 1.0));
#endif
#ifdef TEXGEN
#ifdef TEXGEN_PER_FRAGMENT
    TexgenInput tin;
    tin.objectPosition = inObjectPosition;
    tin.eyePosition = vec4(inEyePosition, 1.0);
    tin.eyeNormal = gl_FrontFacing ? N : -N; // the bumped normal, without lighting's back-face flip
    tin.texcoord = inTexcoord.zw;
    vec4 effectCoord = material.textureMatrix * texgenGenerate(tin, material.texgenPlanes);
#else
    vec4 effectCoord = inEffectCoord;
#endif
#ifdef EFFECT_CUBE
    vec4 texel = texture(effectTexture, texgenCubeDirection(effectCoord));
#else
    vec4 texel = texture(effectTexture, texgenProject(effectCoord));
#endif
#ifdef RAY_TRACED
    texel = vec4(rayTracedReflection(), 1.0);
#endif
    color = combine(color, texel);
#endif
#ifdef DEBUG_EYE_NORMAL
    color = vec4(N * 0.5 + 0.5, 1.0);
#endif
#ifdef DEBUG_CONSTANT_COLOR
    color = vec4(0.8, 0.8, 0.8, 1.0);
#endif
#ifdef TONE_MAP_PBR_NEUTRAL
    color.rgb = khrPbrNeutral(color.rgb);
#endif
    outColor = color;
}
