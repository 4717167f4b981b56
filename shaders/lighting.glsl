// The OpenGL lighting equation, per fragment in eye space:
//   I = ke + ka La + sum_i att_i spot_i (kd Ld_i max(N.L_i, 0) + ks Ls_i max(V.R_i, 0)^n)
// (OpenGL 2.1 section 2.14.1, with the specular term only where N.L > 0.)
#ifndef OBSCURA_LIGHTING_GLSL
#define OBSCURA_LIGHTING_GLSL

// The render plan compiles the lights in (engine/render/render_plan.cpp, lightKindsOf):
// LIGHT_COUNT and LIGHT_KINDS, one kind per light in frame.lights order. With them the loop has a
// constant bound and each light's kind is a constant, so lavapipe unrolls the loop and keeps only
// the code of that kind: no masked loop over a run-time count, no run-time test of the type.
// Without them (a shader built outside a plan) both come from the frame data.
#define LIGHT_KIND_DIRECTIONAL 0
#define LIGHT_KIND_POINT 1
#define LIGHT_KIND_POINT_RANGE 2
#define LIGHT_KIND_SPOT 3
#define LIGHT_KIND_SPOT_RANGE 4
// LIGHT_COUNT 0: the pbr mode of a scene without lights (no headlight there); the shaders keep
// one unused slot, since GLSL has no arrays of size 0.
#if defined(LIGHT_COUNT) && LIGHT_COUNT > 0
const int kLightKinds[LIGHT_COUNT] = int[LIGHT_COUNT](LIGHT_KINDS);
#endif

int lightKind(int i) {
#if defined(LIGHT_COUNT) && LIGHT_COUNT > 0
    return kLightKinds[i];
#elif defined(LIGHT_COUNT)
    return LIGHT_KIND_DIRECTIONAL;
#else
    LightData light = frame.lights[i];
    if (light.position.w == 0.0) return LIGHT_KIND_DIRECTIONAL;
    int kind = int(light.params.z) == LIGHT_SPOT ? LIGHT_KIND_SPOT : LIGHT_KIND_POINT;
    return light.params.y > 0.0 ? kind + 1 : kind;
#endif
}

int lightCount() {
#ifdef LIGHT_COUNT
    return LIGHT_COUNT;
#else
    return frame.counts.x;
#endif
}

// Light slots the per-fragment lighting receives from the vertex shader: the compiled-in lights, or
// all MAX_LIGHTS when the count is read from the frame data.
#if defined(LIGHT_COUNT) && LIGHT_COUNT > 0
#define LIGHT_SLOTS LIGHT_COUNT
#elif defined(LIGHT_COUNT)
#define LIGHT_SLOTS 1
#else
#define LIGHT_SLOTS MAX_LIGHTS
#endif

// Unit vector from point P (eye space) to light i of the given kind, and its attenuation at P.
// `position` is the light's LightData.position (w = 0: xyz is the direction towards it); the range
// and cone, read only for the kinds that have them, come from the frame data.
vec3 lightDirection(int i, vec4 position, vec3 P, out float attenuation) {
    int kind = lightKind(i);
    attenuation = 1.0;
    if (kind == LIGHT_KIND_DIRECTIONAL) return position.xyz;
    vec3 toLight = position.xyz - P;
    float d2 = max(dot(toLight, toLight), 1e-12);
    float d = sqrt(d2);
    // KHR_lights_punctual: inverse square, windowed smoothly to zero at the range.
    attenuation = 1.0 / d2;
    if (kind == LIGHT_KIND_POINT_RANGE || kind == LIGHT_KIND_SPOT_RANGE) {
        float ratio = d / frame.lights[i].params.y;
        attenuation *= clamp(1.0 - ratio * ratio * ratio * ratio, 0.0, 1.0);
    }
    vec3 L = toLight / d;
    if (kind == LIGHT_KIND_SPOT || kind == LIGHT_KIND_SPOT_RANGE) {
        LightData light = frame.lights[i];
        float cosOuter = light.spotDirection.w, cosInner = light.params.x;
        float cd = dot(-L, light.spotDirection.xyz);
#ifdef LIGHTING_PBR
        // KHR_lights_punctual's own cone: linear in the cosine between the two angles, squared.
        float t = clamp((cd - cosOuter) / max(cosInner - cosOuter, 1e-3), 0.0, 1.0);
        attenuation *= t * t;
#else
        attenuation *= smoothstep(cosOuter, max(cosInner, cosOuter + 1e-4), cd);
#endif
    }
    return L;
}

// The material and light constants of the lighting equation, as the mesh vertex shader passes them
// to the fragment shader in flat inputs (mesh.vert). In a fragment shader lavapipe reads a member
// of a uniform block with a per-lane gather and a bounds check (about 20 instructions per component
// for 8 pixels); a flat input is one broadcast per block of pixels. The vertex shader reads the blocks
// once per vertex instead.
struct LitConstants {
    vec4 emissiveShininess; // rgb = ke (the emissive factor times its strength), a = n (fragment mode)
    vec4 metallicRoughness; // x = metallic, y = roughness, z = occlusion strength (the factors)
    vec4 ambientLight;      // rgb = La
};

LitConstants litConstants() {
    LitConstants c;
    c.emissiveShininess = vec4(material.emissiveAlphaCutoff.rgb, material.specularShininess.a);
    c.metallicRoughness = material.metallicRoughness;
    c.ambientLight = vec4(frame.ambientLight.rgb, 0.0);
    return c;
}

// The exponent of the lighting equation from glTF's roughness (docs/scene-format.md):
// n = clamp(2 / a^2 - 2, 1, 10^4), a = roughness^2 (a kept >= 1e-3 as on the CPU,
// engine/render/material_bindings.cpp).
float shininessOf(float roughness) {
    float a = max(roughness * roughness, 1e-3);
    return clamp(2.0 / (a * a) - 2.0, 1.0, 1e4);
}

// The OpenGL lighting equation per pixel, fragment mode: kd = base (1 - metallic),
// ks = mix(0.04, base, metallic), ka = base, with base the base colour of this pixel (factor,
// vertex colour and texel). ke and the ambient's occlusion factor come in already per pixel.
// lights[2i] = light i's position (LightData.position), lights[2i + 1] = its colour.
vec3 evaluateLighting(vec3 P, vec3 N, vec3 base, float metallic, float shininess, vec3 ke, float ambientOcclusion,
                      LitConstants c, vec4 lights[2 * LIGHT_SLOTS]) {
    vec3 V = normalizeModerate(-P, vec3(0.0, 0.0, 1.0), 1.0); // a point within 1e-15 of the eye sees it along +z
    vec3 kd = base * (1.0 - metallic);
    vec3 ks = mix(vec3(0.04), base, metallic);
    vec3 color = ke + base * c.ambientLight.rgb * ambientOcclusion;
    for (int i = 0; i < lightCount(); ++i) {
        float attenuation;
        vec3 L = lightDirection(i, lights[2 * i], P, attenuation);
        float NdotL = dot(N, L);
        vec3 R = 2.0 * NdotL * N - L;
        vec3 Ld = lights[2 * i + 1].rgb * attenuation;
        vec3 contribution = kd * Ld * NdotL + ks * Ld * safePow(max(dot(V, R), 0.0), shininess);
        // Selected, not branched on (see safeNormalize): nothing where the light is behind or out of reach.
        color += (NdotL <= 0.0 || attenuation <= 0.0) ? vec3(0.0) : contribution;
    }
    return color;
}

// Texture-shading coordinates (docs/scene-format.md, OBSCURA_texture_shading) for the first
// light: s = N.L and, for SHADING_MODEL_PHONG, t = V.R with R = 2 (N.L) N - L, or, for SHADING_MODEL_SEELIGER
// (Seeliger), t = N.V; both clamped to [0, 1]. For Phong, t is 0 where N.L <= 0: as in OpenGL's
// lighting equation, no highlight on the side facing away from the light.
vec2 textureShadingCoordinates(vec3 P, vec3 N, int model) {
    float attenuation;
    vec3 L = lightDirection(0, frame.lights[0].position, P, attenuation);
    vec3 V = safeNormalize(-P, vec3(0.0, 0.0, 1.0));
    float NdotL = dot(N, L);
    float s = clamp(NdotL, 0.0, 1.0);
    float t;
    if (model == SHADING_MODEL_PHONG) {
        vec3 R = 2.0 * NdotL * N - L;
        t = NdotL > 0.0 ? clamp(dot(V, R), 0.0, 1.0) : 0.0;
    } else {
        t = clamp(dot(N, V), 0.0, 1.0);
    }
    return vec2(s, t);
}

#endif
