// The texture-shading tables of OBSCURA_texture_shading (docs/scene-format.md), shared by the
// table-building compute pass and its CPU twin (tools/cpu_reference/map_reference.cpp).
#ifndef OBSCURA_SHADING_TABLE_GLSL
#define OBSCURA_SHADING_TABLE_GLSL
#include "common_math.glsl"

// Phong: C(s, t) = ambient + diffuse s + specular t^n, s = N.L, t = V.R in [0, 1].
vec3 phongTable(float s, float t, vec3 ambient, vec3 diffuse, vec3 specular, float n) {
    return ambient + diffuse * s + specular * safePow(t, n);
}

// Seeliger (skin): C(s, t) = ambient + diffuse s / (s + t), s = N.L, t = N.V; at s + t = 0 (0/0)
// the value is ambient, as the scene format says.
vec3 seeligerTable(float s, float t, vec3 ambient, vec3 diffuse) {
    float sum = s + t;
    return sum > 0.0 ? ambient + diffuse * (s / sum) : ambient;
}

#endif
