// The background pipeline's push constants (engine/render/background_pass.cpp mirrors them).
#ifndef OBSCURA_BACKGROUND_GLSL
#define OBSCURA_BACKGROUND_GLSL

layout(push_constant, std430) uniform BackgroundParams {
    // Vulkan clip space to world-oriented eye space: the inverse projection, then the
    // eye-to-world rotation on xyz (w kept), so a clip point maps to a homogeneous point
    // whose differences are world directions.
    mat4 clipToWorldDirection;
    vec4 sunDirection; // world, unit: the analytic sky's sun
} background;

#endif
