// The environment in a world direction, for the map-building compute passes. ENV_SOURCE picks
// the source at compile time: ENV_SKY, ENV_EQUIRECT, ENV_CUBE or ENV_UNIFORM (shader_interface.h;
// the uniform radiance is compiled in as ENV_UNIFORM_COLOR, engine/render/maps/environment_source.cpp).
#ifndef OBSCURA_ENVIRONMENT_GLSL
#define OBSCURA_ENVIRONMENT_GLSL
#include "sky.glsl"

#include "shader_interface.h" // ENV_* source values
#ifndef ENV_SOURCE
#define ENV_SOURCE ENV_SKY
#endif
#ifndef ENV_UNIFORM_COLOR
#define ENV_UNIFORM_COLOR vec3(1.0)
#endif

#if ENV_SOURCE == ENV_EQUIRECT
layout(set = 0, binding = BINDING_MAP_ENVIRONMENT) uniform sampler2D environmentImage;
#elif ENV_SOURCE == ENV_CUBE
layout(set = 0, binding = BINDING_MAP_ENVIRONMENT) uniform samplerCube environmentImage;
#endif

const float ENV_PI = 3.14159265358979323846;

// Equirectangular layout: u = 1/2 + atan(x, -z) / 2pi (the image centre looks down -Z, +X to
// its right), v = acos(y) / pi (row 0 is straight up).
vec2 equirectCoordinates(vec3 d) {
    return vec2(0.5 + atan(d.x, -d.z) / (2.0 * ENV_PI), acos(clamp(d.y, -1.0, 1.0)) / ENV_PI);
}

vec3 environmentColor(vec3 d, vec3 sunDirection) {
#if ENV_SOURCE == ENV_EQUIRECT
    return textureLod(environmentImage, equirectCoordinates(d), 0.0).rgb;
#elif ENV_SOURCE == ENV_CUBE
    return textureLod(environmentImage, d, 0.0).rgb;
#elif ENV_SOURCE == ENV_UNIFORM
    return ENV_UNIFORM_COLOR;
#else
    return skyColor(d, sunDirection);
#endif
}

#endif
