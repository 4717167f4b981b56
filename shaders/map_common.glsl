// Shared by the map-building compute passes: the interface, the output format and the
// sphere-map texel geometry (docs/scene-format.md, "Texel layout of a sphere map").
#ifndef OBSCURA_MAP_COMMON_GLSL
#define OBSCURA_MAP_COMMON_GLSL
#include "shader_interface.h"

#ifdef OBSCURA_CHECK_ALL_VARIANTS
#define MAP_FORMAT rgba16f
#endif
#ifndef MAP_FORMAT
#define MAP_FORMAT rgba16f
#endif
// k, the builders' k x k supersamples a texel, is compiled in (engine/render/maps/map_passes.cpp):
// lavapipe runs a loop whose count comes from a push constant as a masked SIMD loop, the
// unrolled one without its bookkeeping (a 512 sphere map at k = 2: 10.6 -> 4.7 ms to build).
#ifndef MAP_SAMPLES
#define MAP_SAMPLES 1
#endif

// Each builder declares its own push constants, one struct per kind of map in
// shader_interface.h: layout(push_constant, std430) uniform Push { SphereMapParams params; };

// Reflection direction (eye space) stored at sphere-map disc point (x, y): n = (x, y,
// sqrt(1 - x^2 - y^2)), r = reflect((0,0,-1), n). Outside the disc every point takes the rim's
// value, r = (0, 0, -1), so filtering at the rim shows no dark ring.
vec3 sphereMapReflection(vec2 disc) {
    float rr = dot(disc, disc);
    if (rr >= 1.0) return vec3(0.0, 0.0, -1.0);
    vec3 n = vec3(disc, sqrt(1.0 - rr));
    return reflect(vec3(0.0, 0.0, -1.0), n);
}

// Disc point of supersample (a, b) of texel (i, j): s = (i + (a + 1/2)/k) / N, x = 2s - 1.
vec2 sphereMapDiscPoint(uvec2 texel, uvec2 sub, int k, int N) {
    vec2 st = (vec2(texel) + (vec2(sub) + 0.5) / float(k)) / float(N);
    return 2.0 * st - 1.0;
}

#endif
