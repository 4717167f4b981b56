// Numeric helpers with stated domains, shared by every shader.
#ifndef OBSCURA_COMMON_MATH_GLSL
#define OBSCURA_COMMON_MATH_GLSL

// Normalize with a stated fallback: zero, denormal or non-finite vectors (a component Inf or NaN)
// return `fallback`. The vector is first scaled by an exact power of two that brings its largest
// component into [2, 4) (from the exponent bits, no division), so tiny but non-zero vectors stay
// normalisable and huge ones do not overflow dot(w, w). The tests are on the largest component's
// exponent bits: zero means zero or denormal, whether or not a device flushes denormals (Vulkan does
// not fix it; lavapipe keeps them), all ones means Inf or NaN.
// Both results are computed and one selected: lavapipe runs a branch on a per-pixel condition as
// masked SIMD with mask bookkeeping, which costs more than this arithmetic.
vec3 safeNormalize(vec3 v, vec3 fallback) {
    uvec3 magnitudes = floatBitsToUint(v) & 0x7FFFFFFFu; // ordered as the |v_i| they encode
    uint exponentBits = max(max(magnitudes.x, magnitudes.y), magnitudes.z) & 0x7F800000u;
    bool degenerate = exponentBits == 0u || exponentBits == 0x7F800000u;
    // 2^(128 - e) for the largest component's biased exponent e in [1, 254]: a normal float.
    vec3 w = v * uintBitsToFloat(0x7F800000u - exponentBits);
    vec3 normalized = w * inversesqrt(dot(w, w));
    return degenerate ? fallback : normalized;
}

// Normalize a vector of moderate length, |v| in [1e-15, 1e15], and multiply by `side` (+1 or -1,
// folded into the scale); outside that range (zero, Inf and NaN included) `fallback * side`.
// Cheaper than safeNormalize (no scaling): for the fragment shader's interpolated normal, whose
// vertex normals come through a normal matrix scaled into a moderate range
// (engine/render/normal_matrix.h), and the direction to the eye. Selected, not branched on.
vec3 normalizeModerate(vec3 v, vec3 fallback, float side) {
    float d = dot(v, v);
    bool moderate = d >= 1e-30 && d <= 1e30; // false for NaN
    return moderate ? v * (side * inversesqrt(d)) : fallback * side;
}

// pow(x, n) with GLSL's undefined cases given values: x <= 0 gives 0 except n == 0, which gives 1
// (the limit of x^0); x > 0 as usual. Domain of use: n in [0, 1e4].
// Branch-free as safeNormalize (the discarded exp2 may be NaN; the selection drops it).
float safePow(float x, float n) {
    float p = exp2(n * log2(x));
    return n <= 0.0 ? 1.0 : (x <= 0.0 ? 0.0 : p);
}

#endif
