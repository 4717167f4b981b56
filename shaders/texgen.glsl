// OpenGL 2.1 texture-coordinate generation (spec section 2.12.4), one implementation for
// every vertex shader variant and for the texgen test harness. The mode of each coordinate
// is a compile-time define (TEXGEN_S, TEXGEN_T, TEXGEN_R, TEXGEN_Q), so only the modes a
// material uses are compiled in.
#ifndef OBSCURA_TEXGEN_GLSL
#define OBSCURA_TEXGEN_GLSL

#include "shader_interface.h" // TEXGEN_* mode values

#ifndef TEXGEN_S
#define TEXGEN_S TEXGEN_NONE
#endif
#ifndef TEXGEN_T
#define TEXGEN_T TEXGEN_NONE
#endif
#ifndef TEXGEN_R
#define TEXGEN_R TEXGEN_NONE
#endif
#ifndef TEXGEN_Q
#define TEXGEN_Q TEXGEN_NONE
#endif

struct TexgenInput {
    vec4 objectPosition; // (xo, yo, zo, wo)
    vec4 eyePosition;    // (xe, ye, ze, we)
    vec3 eyeNormal;      // n after the normal matrix, not yet normalised
    vec2 texcoord;       // TEXCOORD_0, used where a coordinate is not generated
};

// Unit eye-space normal n'. Zero or unnormalisable normals: (0, 0, 1), facing the eye.
vec3 texgenUnitNormal(vec3 n) { return safeNormalize(n, vec3(0.0, 0.0, 1.0)); }

// u = e / |e|, the unit vector from the eye to the vertex. At the eye (|e| -> 0) the limit
// taken is the view direction (0, 0, -1).
vec3 texgenEyeDirection(vec4 e) {
    vec3 p = e.w != 0.0 ? e.xyz / e.w : e.xyz;
    return safeNormalize(p, vec3(0.0, 0.0, -1.0));
}

// r = u - 2 n' (n'.u)
vec3 texgenReflection(vec3 u, vec3 n) { return u - 2.0 * n * dot(n, u); }

// s = rx/m + 1/2, t = ry/m + 1/2, m = 2 sqrt(rx^2 + ry^2 + (rz+1)^2). As r -> (0,0,-1), m -> 0
// and (s,t) tends to the rim of the disc in the direction of (rx, ry); every rim point stands
// for r = (0,0,-1), so that limit is taken: the rim point along (rx, ry), or (1, 1/2) when
// rx = ry = 0. The result is clamped to [0,1].
vec2 texgenSphereMap(vec3 r) {
    float m2 = r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0);
    vec2 st;
    if (m2 > 1e-12) {
        float m = 2.0 * sqrt(m2);
        st = r.xy / m + 0.5;
    } else {
        float l = length(r.xy);
        vec2 d = l > 1e-30 ? r.xy / l : vec2(1.0, 0.0);
        st = 0.5 + 0.5 * d;
    }
    return clamp(st, 0.0, 1.0);
}

float texgenLinear(vec4 plane, vec4 p) { return dot(plane, p); }

// One coordinate of the generated (s,t,r,q). `mode` is a compile-time constant at every call,
// so the branches fold away. `plane` is the object plane for OBJECT_LINEAR, or the eye plane
// already multiplied by the inverse of the modelview in force when it was given (EYE_LINEAR).
float texgenCoordinate(int mode, int component, vec4 plane, TexgenInput tin, vec3 unitNormal, vec3 reflected,
                       vec3 sphere, float notGenerated) {
    if (mode == TEXGEN_OBJECT_LINEAR) return dot(plane, tin.objectPosition);
    if (mode == TEXGEN_EYE_LINEAR) return dot(plane, tin.eyePosition);
    if (mode == TEXGEN_SPHERE_MAP) return sphere[component];
    if (mode == TEXGEN_REFLECTION_MAP) return reflected[component];
    if (mode == TEXGEN_NORMAL_MAP) return unitNormal[component];
    return notGenerated;
}

#define TEXGEN_USES(mode) (TEXGEN_S == (mode) || TEXGEN_T == (mode) || TEXGEN_R == (mode) || TEXGEN_Q == (mode))

// (s, t, r, q) before the texture matrix.
vec4 texgenGenerate(TexgenInput tin, vec4 planes[4]) {
    vec3 unitNormal = texgenUnitNormal(tin.eyeNormal);
    vec3 reflected = vec3(0.0);
    vec3 sphere = vec3(0.0);
#if TEXGEN_USES(TEXGEN_SPHERE_MAP) || TEXGEN_USES(TEXGEN_REFLECTION_MAP)
    reflected = texgenReflection(texgenEyeDirection(tin.eyePosition), unitNormal);
#endif
#if TEXGEN_USES(TEXGEN_SPHERE_MAP)
    sphere = vec3(texgenSphereMap(reflected), 0.0);
#endif
    return vec4(texgenCoordinate(TEXGEN_S, 0, planes[0], tin, unitNormal, reflected, sphere, tin.texcoord.x),
                texgenCoordinate(TEXGEN_T, 1, planes[1], tin, unitNormal, reflected, sphere, tin.texcoord.y),
                texgenCoordinate(TEXGEN_R, 2, planes[2], tin, unitNormal, reflected, sphere, 0.0),
                texgenCoordinate(TEXGEN_Q, 2, planes[3], tin, unitNormal, reflected, sphere, 1.0));
}

// Projective divide for 2D lookups: (s/q, t/q). q -> 0 is held at +-1e-20 and the quotient
// clamped to +-1e6, so the lookup stays finite (GL itself divides by zero there).
vec2 texgenProject(vec4 tc) {
    float q = abs(tc.w) < 1e-20 ? (tc.w < 0.0 ? -1e-20 : 1e-20) : tc.w;
    return clamp(tc.xy / q, vec2(-1e6), vec2(1e6));
}

// Projective divide for cube lookups: the direction (s/q, t/q, r/q), as GL samples it. Only the
// sign of q changes a direction, so (s,t,r) is negated for q < 0 and kept otherwise (q = 0
// takes the limit q -> 0+); nothing is divided, so nothing overflows.
vec3 texgenCubeDirection(vec4 tc) { return tc.w < 0.0 ? -tc.xyz : tc.xyz; }

#endif
