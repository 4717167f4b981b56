// Shared interface of the mesh pipelines: per-frame data (set 0), per-material data
// (set 1) and the per-draw push constants. Mirrored by engine/render/gpu_types.h.
#ifndef OBSCURA_COMMON_GLSL
#define OBSCURA_COMMON_GLSL
#include "common_math.glsl"

#define MAX_LIGHTS 8
#define LIGHT_DIRECTIONAL 0
#define LIGHT_POINT 1
#define LIGHT_SPOT 2

struct LightData {
    vec4 position;      // eye space; w = 0: xyz is the unit direction towards the light
    vec4 color;         // rgb = colour * intensity
    vec4 spotDirection; // eye space, the direction the light travels; w = cos(outer cone)
    vec4 params;        // x = cos(inner cone), y = range (0: infinite), z = type
};

layout(set = 0, binding = 0, std140) uniform FrameData {
    mat4 view;
    mat4 projection;
    mat4 viewInverse;
    vec4 ambientLight; // rgb, the global ambient La
    LightData lights[MAX_LIGHTS];
    ivec4 counts;      // x = number of lights
} frame;

layout(set = 1, binding = 0, std140) uniform MaterialData {
    vec4 baseColorFactor;
    vec4 emissiveAlphaCutoff;  // rgb emissive, a = alpha cutoff
    vec4 specularShininess;    // rgb ks, a = n
    vec4 diffuseMetallic;      // rgb kd, a = unused
    mat4 baseColorUvTransform; // KHR_texture_transform (upper-left 3x3)
    vec4 texgenPlanes[4];      // s, t, r, q: object planes, or eye planes already in eye space
    mat4 textureMatrix;        // applied to (s,t,r,q); includes eye-to-world for world cube maps
    vec4 shadingAmbient;       // texture shading: ambient, diffuse, specular (w = shininess)
    vec4 shadingDiffuse;
    vec4 shadingSpecular;
    vec4 bumpParams;           // x = height scale, y = normal scale, zw = height texel size
} material;

layout(push_constant, std430) uniform DrawData {
    mat4 modelView;   // object to eye, composed in double precision on the CPU
    mat4 normalMatrix; // inverse transpose of modelView's 3x3, in the upper-left
} draw;

#endif
