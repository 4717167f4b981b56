#version 460
// The mesh vertex shader: eye-space position and normal, and texgen when a material uses it.
#extension GL_GOOGLE_include_directive : require
#include "variants.glsl"
#include "common.glsl"
#include "texgen.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inTexcoord;
layout(location = 3) in vec4 inColor;
layout(location = 4) in vec4 inTangent;

layout(location = 0) out vec3 outEyePosition;
layout(location = 1) out vec3 outEyeNormal;
layout(location = 2) out vec2 outTexcoord;
layout(location = 3) out vec4 outColor;
#ifdef TEXGEN
layout(location = 4) out vec4 outEffectCoord; // (s, t, r, q) after the texture matrix
#endif

void main() {
    vec4 objectPosition = vec4(inPosition, 1.0);
    vec4 eyePosition = draw.modelView * objectPosition;
    vec3 eyeNormal = mat3(draw.normalMatrix) * inNormal;
    gl_Position = frame.projection * eyePosition;
    outEyePosition = eyePosition.xyz;
    outEyeNormal = eyeNormal;
    outTexcoord = (material.baseColorUvTransform * vec4(inTexcoord, 1.0, 0.0)).xy;
    outColor = inColor;
#ifdef TEXGEN
    TexgenInput tin;
    tin.objectPosition = objectPosition;
    tin.eyePosition = eyePosition;
    tin.eyeNormal = eyeNormal;
    tin.texcoord = inTexcoord;
    outEffectCoord = material.textureMatrix * texgenGenerate(tin, material.texgenPlanes);
#endif
}
