// Blinn bump mapping (J. F. Blinn, "Simulation of wrinkled surfaces", 1978), in eye space.
// For the surface S(u,v) displaced outwards, S + B n^ with n = S_u x S_v, the first-order
// normal is n + B_u (n^ x S_v) - B_v (n^ x S_u) (docs/scene-format.md, OBSCURA_bump). The seed
// formula's opposite signs correspond to B pointing inwards.
//
// S_u and S_v come from the screen-space derivatives of the eye position and TEXCOORD_0, so
// they carry the mesh's own UV parameterisation (glTF v runs down the image, and dS/dv with it);
// they are constant over a triangle. Where the parameterisation is degenerate (zero UV area,
// S_u parallel to S_v) the normal is left unperturbed. BUMP_DIFFERENCES 1: forward, 2: central
// (default) differences of the height texture, one texel apart.
#ifndef OBSCURA_BUMP_GLSL
#define OBSCURA_BUMP_GLSL

#ifndef BUMP_DIFFERENCES
#define BUMP_DIFFERENCES 2
#endif

vec3 blinnBumpNormal(vec3 N, vec3 P, vec2 uv, sampler2D heightTexture, float heightScale) {
    vec3 dPdx = dFdx(P), dPdy = dFdy(P);
    vec2 dUVdx = dFdx(uv), dUVdy = dFdy(uv);
    float det = dUVdx.x * dUVdy.y - dUVdx.y * dUVdy.x;
    if (!(abs(det) > 1e-20)) return N;
    vec3 Su = (dPdx * dUVdy.y - dPdy * dUVdx.y) / det;
    vec3 Sv = (dPdy * dUVdx.x - dPdx * dUVdy.x) / det;
    vec3 n = cross(Su, Sv);
    float area = length(n);
    if (!(area > 0.0) || isinf(area)) return N;
    // Mirrored UVs (S_u x S_v against the shading normal) flip the perturbation's sign.
    float orientation = dot(n, N) < 0.0 ? -1.0 : 1.0;

    vec2 texel = 1.0 / vec2(textureSize(heightTexture, 0));
#if BUMP_DIFFERENCES == 1
    float B0 = texture(heightTexture, uv).r;
    float Bu = (texture(heightTexture, uv + vec2(texel.x, 0.0)).r - B0) / texel.x;
    float Bv = (texture(heightTexture, uv + vec2(0.0, texel.y)).r - B0) / texel.y;
#else
    float Bu = (texture(heightTexture, uv + vec2(texel.x, 0.0)).r - texture(heightTexture, uv - vec2(texel.x, 0.0)).r) /
               (2.0 * texel.x);
    float Bv = (texture(heightTexture, uv + vec2(0.0, texel.y)).r - texture(heightTexture, uv - vec2(0.0, texel.y)).r) /
               (2.0 * texel.y);
#endif
    Bu *= heightScale;
    Bv *= heightScale;
    // Huge gradients stay finite: the normal tilts towards the tangent plane, never past it.
    vec3 perturbed = area * N + orientation * (Bu * cross(N, Sv) - Bv * cross(N, Su));
    return safeNormalize(perturbed, N);
}

#endif
