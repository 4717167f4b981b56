// glTF 2.0's metallic-roughness BRDF (Appendix B) and the GGX importance sampling of the
// image-based-light builders, shared by pbr.glsl (per pixel) and the compute passes
// ibl_specular.comp and brdf_table.comp. a = roughness^2 throughout.
#ifndef OBSCURA_GGX_GLSL
#define OBSCURA_GGX_GLSL

const float GGX_PI = 3.14159265358979323846;
// a is kept >= 1e-4 (roughness >= 0.01): at a = 0 the GGX distribution is a delta and D is 0/0
// where N.H = 1; at 1e-4 it is a finite spike of 1 / (pi a^2) = 3.2e7.
const float GGX_MIN_ALPHA = 1e-4;

// The GGX / Trowbridge-Reitz distribution D(h) for cos(theta_h) = NdotH.
float ggxDistribution(float NdotH, float a) {
    float a2 = a * a;
    float f = NdotH * NdotH * (a2 - 1.0) + 1.0;
    return a2 / (GGX_PI * f * f);
}

// glTF's visibility term: Smith's height-correlated masking-shadowing with the 1 / (4 |N.L| |N.V|)
// of the microfacet BRDF folded in. Domain: |N.L|, |N.V| in [0, 1], a in [1e-4, 1]; the
// denominator is then >= 2 a^2 > 0 at N.L = N.V = 0.
float ggxVisibility(float NdotL, float NdotV, float a) {
    float a2 = a * a;
    float gl = abs(NdotL) + sqrt(a2 + (1.0 - a2) * NdotL * NdotL);
    float gv = abs(NdotV) + sqrt(a2 + (1.0 - a2) * NdotV * NdotV);
    return 1.0 / (gl * gv);
}

// Schlick's Fresnel as glTF writes it: F0 + (1 - F0) (1 - |V.H|)^5.
vec3 fresnelSchlick(vec3 F0, float VdotH) {
    float m = clamp(1.0 - abs(VdotH), 0.0, 1.0);
    float m2 = m * m;
    return F0 + (1.0 - F0) * (m2 * m2 * m);
}

// Point i of the n-point Hammersley set in [0, 1)^2 (radical inverse in base 2).
vec2 hammersley(uint i, uint n) {
    return vec2((float(i) + 0.5) / float(n), float(bitfieldReverse(i)) * 2.3283064365386963e-10);
}

// A half vector drawn from D(h) cos(theta_h) about the z axis (Walter et al. 2007): its pdf in
// h is D(h) NdotH.
vec3 ggxSampleHalfVector(vec2 xi, float a) {
    float a2 = a * a;
    float cosTheta = sqrt((1.0 - xi.y) / (1.0 + (a2 - 1.0) * xi.y));
    float sinTheta = sqrt(max(1.0 - cosTheta * cosTheta, 0.0));
    float phi = 2.0 * GGX_PI * xi.x;
    return vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta);
}

// An orthonormal frame whose third column is the unit vector n (Duff et al. 2017: no
// singularity at any n).
mat3 frameAround(vec3 n) {
    float s = n.z >= 0.0 ? 1.0 : -1.0;
    float a = -1.0 / (s + n.z);
    float b = n.x * n.y * a;
    return mat3(vec3(1.0 + s * n.x * n.x * a, s * b, -s * n.x), vec3(b, s + n.y * n.y * a, -n.y), n);
}

#endif
