// Numeric helpers with stated domains, shared by every shader.
#ifndef OBSCURA_COMMON_MATH_GLSL
#define OBSCURA_COMMON_MATH_GLSL

// Normalize with a stated fallback: zero, denormal or non-finite vectors return `fallback`.
// Scaling by the largest component first keeps tiny but non-zero vectors normalisable.
// Denormal-only vectors are compared against FLT_MIN explicitly: whether a device flushes
// denormals is not fixed by Vulkan (lavapipe keeps them), so `m > 0` alone would differ.
vec3 safeNormalize(vec3 v, vec3 fallback) {
    float m = max(max(abs(v.x), abs(v.y)), abs(v.z));
    if (!(m >= 1.17549435e-38) || isinf(m) || isnan(m)) return fallback;
    v /= m;
    return v * inversesqrt(dot(v, v));
}

// pow(x, n) with GLSL's undefined cases given values: x <= 0 gives 0 except n == 0, which gives 1
// (the limit of x^0); x > 0 as usual. Domain of use: n in [0, 1e4].
float safePow(float x, float n) {
    if (n <= 0.0) return 1.0;
    if (x <= 0.0) return 0.0;
    return exp2(n * log2(x));
}

#endif
