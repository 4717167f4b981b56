#version 460
// The texgen test harness (tests/texgen): runs shaders/texgen.glsl, the include every mesh
// vertex shader variant uses, over a buffer of test vertices, then the texture matrix (as
// mesh.vert) and the projective divides for 2D and cube lookups (as mesh.frag). The modes are the TEXGEN_S/T/R/Q
// defines, one compiled variant per mode set, as for the mesh pipelines.
#extension GL_GOOGLE_include_directive : require
#include "common_math.glsl"
#include "texgen.glsl"

layout(local_size_x = 64) in;

struct ProbeVertex {
    vec4 objectPosition;
    vec4 eyePosition;
    vec4 eyeNormal; // xyz
    vec4 texcoord;  // xy
    vec4 planes[4]; // s, t, r, q: object planes, or eye planes already times M^-1
    mat4 textureMatrix;
};

struct ProbeResult {
    vec4 generated;   // texgenGenerate: (s, t, r, q) before the texture matrix
    vec4 transformed; // textureMatrix * generated
    vec4 projected;   // xy: texgenProject(transformed); zw: 0
    vec4 cubeDirection; // xyz: texgenCubeDirection(transformed); w: 0
};

layout(set = 0, binding = 0, std430) readonly buffer Vertices { ProbeVertex vertices[]; };
layout(set = 0, binding = 1, std430) writeonly buffer Results { ProbeResult results[]; };
layout(push_constant, std430) uniform Params { uint count; } params;

void main() {
    const uint i = gl_GlobalInvocationID.x;
    if (i >= params.count) return;
    ProbeVertex v = vertices[i];
    TexgenInput tin;
    tin.objectPosition = v.objectPosition;
    tin.eyePosition = v.eyePosition;
    tin.eyeNormal = v.eyeNormal.xyz;
    tin.texcoord = v.texcoord.xy;
    vec4 planes[4] = v.planes;
    ProbeResult r;
    r.generated = texgenGenerate(tin, planes);
    r.transformed = v.textureMatrix * r.generated;
    r.projected = vec4(texgenProject(r.transformed), 0.0, 0.0);
    r.cubeDirection = vec4(texgenCubeDirection(r.transformed), 0.0);
    results[i] = r;
}
