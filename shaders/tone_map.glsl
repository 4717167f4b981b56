// Tone mapping of the mesh pipelines' output (--tone-map, engine/render/render_plan.h: the
// TONE_MAP_PBR_NEUTRAL define); without it the linear result is clamped by the target.
#ifndef OBSCURA_TONE_MAP_GLSL
#define OBSCURA_TONE_MAP_GLSL

// The Khronos PBR Neutral tone mapper (Khronos, "PBR Neutral" specification), for
// --tone-map khr-pbr-neutral.
vec3 khrPbrNeutral(vec3 color) {
    const float startCompression = 0.8 - 0.04;
    const float desaturation = 0.15;
    float x = min(color.r, min(color.g, color.b));
    float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
    color -= offset;
    float peak = max(color.r, max(color.g, color.b));
    if (peak < startCompression) return color;
    const float d = 1.0 - startCompression;
    float newPeak = 1.0 - d * d / (peak + d - startCompression);
    color *= newPeak / peak;
    float g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
    return mix(color, vec3(newPeak), g);
}

#endif
