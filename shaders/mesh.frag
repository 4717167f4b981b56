#version 460
// The mesh fragment shader: material colour, lighting, then the effect texture combined as
// OpenGL's texture environment does (texture unit 0's result is the fragment colour for unit 1).
#extension GL_GOOGLE_include_directive : require
#include "variants.glsl"
#include "common.glsl"
#include "lighting.glsl"
#include "texgen.glsl"

layout(location = 0) in vec3 inEyePosition;
layout(location = 1) in vec3 inEyeNormal;
layout(location = 2) in vec2 inTexcoord;
layout(location = 3) in vec4 inColor;
#ifdef TEXGEN
layout(location = 4) in vec4 inEffectCoord;
#endif

#ifdef HAS_BASE_COLOR_TEXTURE
layout(set = 1, binding = 1) uniform sampler2D baseColorTexture;
#endif
#ifdef TEXGEN
#ifdef EFFECT_CUBE
layout(set = 1, binding = 2) uniform samplerCube effectTexture;
#else
layout(set = 1, binding = 2) uniform sampler2D effectTexture;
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

void main() {
    vec4 base = material.baseColorFactor * inColor;
#ifdef HAS_BASE_COLOR_TEXTURE
    base *= texture(baseColorTexture, inTexcoord);
#endif
#ifdef ALPHA_MASK
    if (base.a < material.emissiveAlphaCutoff.a) discard;
#endif
    vec4 color = base;
#ifdef LIT
    // Lighting flips the normal on back faces (glTF double-sided); texgen does not.
    vec3 N = safeNormalize(inEyeNormal, vec3(0.0, 0.0, 1.0));
    if (!gl_FrontFacing) N = -N;
    vec3 kd = material.diffuseMetallic.rgb * inColor.rgb;
#ifdef HAS_BASE_COLOR_TEXTURE
    kd *= texture(baseColorTexture, inTexcoord).rgb;
#endif
    color.rgb = material.emissiveAlphaCutoff.rgb +
                evaluateLighting(inEyePosition, N, base.rgb, kd, material.specularShininess.rgb,
                                 material.specularShininess.a);
#endif
#ifdef TEXGEN
#ifdef EFFECT_CUBE
    vec4 texel = texture(effectTexture, inEffectCoord.xyz);
#else
    vec4 texel = texture(effectTexture, texgenProject(inEffectCoord));
#endif
    color = combine(color, texel);
#endif
    outColor = color;
}
