#version 460
// The environment background: one triangle covering the screen at the far plane. Each corner
// carries two points of its view ray, unprojected at two depths; they are linear in the
// screen position, so the interpolated points give every pixel's exact view direction
// (perspective and orthographic cameras alike).
#extension GL_GOOGLE_include_directive : require
#include "background.glsl"

layout(location = 0) out vec4 nearPoint;
layout(location = 1) out vec4 farPoint;

void main() {
    const vec2 corner = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2) * 2.0 - 1.0; // (-1,-1) (3,-1) (-1,3)
    nearPoint = background.clipToWorldDirection * vec4(corner, 0.0, 1.0);
    farPoint = background.clipToWorldDirection * vec4(corner, 0.5, 1.0);
    gl_Position = vec4(corner, 1.0, 1.0);
}
