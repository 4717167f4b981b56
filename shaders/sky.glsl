// The analytic sky of OBSCURA_environment {"procedural": "sky"} (docs/scene-format.md):
// linear RGB for a unit world direction d (y up). Its exact value in any direction makes it
// the reference for the accuracy benchmark; tools/cpu_reference/map_reference.cpp is the C++ twin.
#ifndef OBSCURA_SKY_GLSL
#define OBSCURA_SKY_GLSL

const vec3 SKY_ZENITH = vec3(0.10, 0.30, 0.80);
const vec3 SKY_HORIZON = vec3(0.70, 0.80, 0.95);
const vec3 SKY_GROUND = vec3(0.30, 0.25, 0.20);
const vec3 SKY_SUN = vec3(10.0, 9.5, 8.0);
const float SKY_COS_SUN_RADIUS = 0.99939082701909573; // cos(2 degrees)

vec3 skyColor(vec3 d, vec3 sunDirection) {
    if (dot(d, sunDirection) >= SKY_COS_SUN_RADIUS) return SKY_SUN;
    if (d.y >= 0.0) return SKY_HORIZON + (SKY_ZENITH - SKY_HORIZON) * sqrt(d.y);
    return SKY_HORIZON + (SKY_GROUND - SKY_HORIZON) * min(1.0, -8.0 * d.y);
}

#endif
