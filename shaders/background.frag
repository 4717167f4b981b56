#version 460
// The environment seen through each pixel: environment.glsl's function of direction, the
// one the sphere and cube maps are built from (ENV_SOURCE picks the source).
#extension GL_GOOGLE_include_directive : require
#include "background.glsl"
#include "environment.glsl"

layout(location = 0) in vec4 nearPoint;
layout(location = 1) in vec4 farPoint;
layout(location = 0) out vec4 outColor;

void main() {
    const vec3 d = normalize(farPoint.xyz / farPoint.w - nearPoint.xyz / nearPoint.w);
    outColor = vec4(environmentColor(d, background.sunDirection.xyz), 1.0);
}
