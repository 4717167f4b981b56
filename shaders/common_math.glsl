// Numeric helpers with stated domains, shared by every shader.
#ifndef OBSCURA_COMMON_MATH_GLSL
#define OBSCURA_COMMON_MATH_GLSL

// Normalize with a stated fallback: zero, denormal or non-finite vectors return `fallback`.
// Scaling by the largest component first keeps tiny but non-zero vectors normalisable.
// Denormal-only vectors are compared against FLT_MIN explicitly: whether a device flushes
// denormals is not fixed by Vulkan (lavapipe keeps them), so `m > 0` alone would differ.
// Both results are computed and one selected: lavapipe runs a branch on a per-pixel condition as
// masked SIMD with mask bookkeeping, which costs more than this arithmetic.
vec3 safeNormalize(vec3 v, vec3 fallback) {
    float m = max(max(abs(v.x), abs(v.y)), abs(v.z));
    bool degenerate = !(m >= 1.17549435e-38) || isinf(m) || isnan(m);
    vec3 w = v / m;
    vec3 normalized = w * inversesqrt(dot(w, w));
    return degenerate ? fallback : normalized;
}

// pow(x, n) with GLSL's undefined cases given values: x <= 0 gives 0 except n == 0, which gives 1
// (the limit of x^0); x > 0 as usual. Domain of use: n in [0, 1e4].
// Branch-free as safeNormalize (the discarded exp2 may be NaN; the selection drops it).
float safePow(float x, float n) {
    float p = exp2(n * log2(x));
    return n <= 0.0 ? 1.0 : (x <= 0.0 ? 0.0 : p);
}

#endif
