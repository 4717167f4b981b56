#version 460
// Test harness of shaders/raytrace.glsl (tests/scene_environment): the closest hit of each
// ray in a buffer, for comparison with the CPU twin in engine/raytrace/bvh.cpp.
#extension GL_GOOGLE_include_directive : require
#include "raytrace.glsl"

layout(local_size_x = 64) in;

struct ProbeRay {
    vec4 origin;    // w = tMin
    vec4 direction; // w = tMax
};
struct ProbeHit {
    vec4 baryT;     // xyz barycentrics, w = t
    ivec4 triangle; // x = triangle index or -1
};

layout(set = 1, binding = 0, std430) readonly buffer Rays { ProbeRay rays[]; };
layout(set = 1, binding = 1, std430) writeonly buffer Hits { ProbeHit hits[]; };
layout(push_constant, std430) uniform Params { ivec4 countSkip; } params; // x = rays, y = skip node

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= uint(params.countSkip.x)) return;
    ProbeRay ray = rays[i];
    RtHit h = rtTraceClosest(ray.origin.xyz, ray.direction.xyz, ray.origin.w, ray.direction.w, params.countSkip.y);
    hits[i].baryT = vec4(h.bary, h.t);
    hits[i].triangle = ivec4(h.triangle, 0, 0, 0);
}
