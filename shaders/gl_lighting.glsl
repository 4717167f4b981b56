// OpenGL 2.1's lighting equation (section 2.14.1), evaluated per vertex: the lighting mode
// "gl" of docs/scene-format.md ("Lighting of plain glTF materials"). In eye space, for a unit
// normal n at the eye-space point P:
//   c = ke + ka La + sum_i att_i spot_i (kd Ld_i max(n.VP_i, 0) + f_i ks Ls_i max(n.h_i, 0)^s)
// VP_i the unit vector to light i, h_i = normalize(VP_i + (0, 0, 1)) (non-local viewer),
// f_i = 1 where n.VP_i > 0, else 0; att_i = 1/d^2 for point and spot lights (GL's quadratic
// attenuation; range has no GL meaning), 1 for directional ones; spot_i = 1 where the cosine
// between the light's axis and the direction from the light to P is >= cos(outer cone),
// else 0 (GL's spot exponent 0); s = min(n, 128) (GL's range); a light's ambient is 0.
// c is clamped to [0, 1] per vertex, alpha = base alpha; the rasterizer interpolates it.
// From metallic-roughness: ka = base, kd = base (1 - metallic), ks = mix(0.04, base, metallic),
// base = baseColorFactor x vertex colour (the base-colour texture modulates after lighting).
//
// Limits where GL itself gives NaN or Inf (Mesa normalizes zero vectors and divides by d = 0):
// a zero normal is (0, 0, 1), facing the eye (as texgen.glsl's); a light exactly at the vertex
// has no direction there, VP = 0, and adds nothing; 1/d^2 is taken at d^2 >= 1e-30, so a light
// very near a vertex saturates it without overflow; a zero spot axis (the renderer stores it
// as 0) gives the cosine 0.
#ifndef OBSCURA_GL_LIGHTING_GLSL
#define OBSCURA_GL_LIGHTING_GLSL

const float kGlMaxShininess = 128.0;
const float kGlMinDistanceSquared = 1e-30;

vec4 glLightingColor(vec3 P, vec3 n, vec4 base) {
    float metallic = material.diffuseMetallic.a;
    vec3 ka = base.rgb;
    vec3 kd = base.rgb * (1.0 - metallic);
    vec3 ks = mix(vec3(0.04), base.rgb, metallic);
    float shininess = min(material.specularShininess.a, kGlMaxShininess);
    vec3 c = material.emissiveAlphaCutoff.rgb + ka * frame.ambientLight.rgb;
    for (int i = 0; i < frame.counts.x; ++i) {
        LightData light = frame.lights[i];
        vec3 VP = light.position.xyz;
        float att = 1.0;
        if (light.position.w != 0.0) {
            vec3 toLight = light.position.xyz - P;
            att = 1.0 / max(dot(toLight, toLight), kGlMinDistanceSquared);
            VP = safeNormalize(toLight, vec3(0.0));
            if (int(light.params.z) == LIGHT_SPOT && max(dot(-VP, light.spotDirection.xyz), 0.0) < light.spotDirection.w)
                continue;
        }
        float nDotVP = dot(n, VP);
        if (nDotVP <= 0.0) continue; // no diffuse, and f_i = 0
        vec3 h = safeNormalize(VP + vec3(0.0, 0.0, 1.0), vec3(0.0));
        vec3 term = kd * light.color.rgb * nDotVP + ks * light.color.rgb * safePow(max(dot(n, h), 0.0), shininess);
        c += att * term;
    }
    return vec4(clamp(c, 0.0, 1.0), clamp(base.a, 0.0, 1.0));
}

#endif
