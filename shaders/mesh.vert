#version 460
// The mesh vertex shader: eye-space position and normal, and texgen when a material uses it.
#extension GL_GOOGLE_include_directive : require
#include "variants.glsl"
#include "common.glsl"
#include "texgen.glsl"
#if defined(TEXTURE_SHADING) || defined(LIGHTING_PER_FRAGMENT)
#include "lighting.glsl"
#endif
#ifdef LIGHTING_GL
#include "gl_lighting.glsl"
#endif

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inTexcoord;
layout(location = 3) in vec4 inColor;
layout(location = 4) in vec4 inTangent;
#ifdef INSTANCED
// Per instance (EXT_mesh_gpu_instancing; identity for ordinary nodes drawn by the same
// pipeline): the transform before draw.modelView, and its inverse transpose for normals.
layout(location = 5) in mat4 inInstanceLocal;
layout(location = 9) in mat3 inInstanceNormal;
#endif

// Only the outputs the variant's fragment stage reads (variants.glsl, VARYING_*).
#ifdef VARYING_EYE_POSITION
layout(location = 0) out vec3 outEyePosition;
#endif
#ifdef VARYING_EYE_NORMAL
layout(location = 1) out vec3 outEyeNormal;
#endif
#ifdef VARYING_TEXCOORD
layout(location = 2) out vec4 outTexcoord; // xy: base colour UV (KHR_texture_transform), zw: TEXCOORD_0
#endif
#ifdef VARYING_COLOR
layout(location = 3) out vec4 outColor; // baseColorFactor x vertex colour
#endif
#if defined(TEXGEN) && !defined(TEXGEN_PER_FRAGMENT)
layout(location = 4) out vec4 outEffectCoord; // (s, t, r, q) after the texture matrix
#endif
#ifdef TEXGEN_PER_FRAGMENT
layout(location = 7) out vec4 outObjectPosition;
#endif
#ifdef VARYING_EYE_TANGENT
layout(location = 5) out vec4 outEyeTangent;
#endif
#if defined(TEXTURE_SHADING) && defined(SHADING_PER_VERTEX)
layout(location = 6) out vec2 outShadingCoord; // (s, t) per vertex, as glTexCoord would receive them
#endif
#ifdef LIGHTING_GL
layout(location = 8) out vec4 outFrontColor; // GL's lit colour, clamped, for the front face
#ifdef LIGHTING_GL_TWO_SIDED
layout(location = 9) out vec4 outBackColor; // and with the flipped normal, for the back face
#endif
#endif
#ifdef LIGHTING_PER_FRAGMENT
// The same for every vertex of a draw: flat, so the fragment shader reads them without interpolation.
layout(location = 10) flat out LitConstants outLitConstants; // locations 10-12
layout(location = 16) flat out vec4 outLights[2 * LIGHT_SLOTS]; // position, colour of each light
#endif
#ifdef LIGHTING_PBR
layout(location = 13) flat out vec3 outEyeToWorld[3]; // locations 13-15
#endif

void main() {
    vec4 objectPosition = vec4(inPosition, 1.0);
#ifdef INSTANCED
    vec4 eyePosition = draw.modelView * (inInstanceLocal * objectPosition);
    vec3 eyeNormal = mat3(draw.normalMatrix) * (inInstanceNormal * inNormal);
    vec3 objectTangent = mat3(inInstanceLocal) * inTangent.xyz;
#else
    vec4 eyePosition = draw.modelView * objectPosition;
    vec3 eyeNormal = mat3(draw.normalMatrix) * inNormal;
    vec3 objectTangent = inTangent.xyz;
#endif
    gl_Position = frame.projection * eyePosition;
#ifdef VARYING_EYE_POSITION
    outEyePosition = eyePosition.xyz;
#endif
#ifdef VARYING_EYE_NORMAL
    outEyeNormal = eyeNormal;
#endif
#ifdef VARYING_TEXCOORD
    outTexcoord = vec4((material.baseColorUvTransform * vec4(inTexcoord, 1.0, 0.0)).xy, inTexcoord);
#endif
#ifdef VARYING_EYE_TANGENT
    outEyeTangent = vec4(mat3(draw.modelView) * objectTangent, inTangent.w);
#endif
#if defined(TEXTURE_SHADING) && defined(SHADING_PER_VERTEX)
    outShadingCoord = textureShadingCoordinates(eyePosition.xyz, safeNormalize(eyeNormal, vec3(0.0, 0.0, 1.0)),
                                                TEXTURE_SHADING);
#endif
#ifdef VARYING_COLOR
    outColor = material.baseColorFactor * inColor; // per vertex: the fragment stage reads no uniform for it
#endif
#ifdef LIGHTING_GL
    vec3 litNormal = safeNormalize(eyeNormal, vec3(0.0, 0.0, 1.0)); // GL_NORMALIZE
    vec4 base = material.baseColorFactor * inColor;
    outFrontColor = glLightingColor(eyePosition.xyz, litNormal, base);
#ifdef LIGHTING_GL_TWO_SIDED
    outBackColor = glLightingColor(eyePosition.xyz, -litNormal, base);
#endif
#endif
#ifdef LIGHTING_PER_FRAGMENT
    outLitConstants = litConstants();
    for (int i = 0; i < LIGHT_SLOTS; ++i) {
        outLights[2 * i] = frame.lights[i].position;
        outLights[2 * i + 1] = frame.lights[i].color;
    }
#endif
#ifdef LIGHTING_PBR
    for (int c = 0; c < 3; ++c) outEyeToWorld[c] = frame.viewInverse[c].xyz;
#endif
#ifdef TEXGEN_PER_FRAGMENT
    outObjectPosition = objectPosition;
#elif defined(TEXGEN)
    TexgenInput tin;
    tin.objectPosition = objectPosition;
    tin.eyePosition = eyePosition;
    tin.eyeNormal = eyeNormal;
    tin.texcoord = inTexcoord;
    outEffectCoord = material.textureMatrix * texgenGenerate(tin, material.texgenPlanes);
#endif
}
