// Feature defines of the mesh pipelines (set by the render plan, engine/render/render_plan.cpp).
// OBSCURA_CHECK_ALL_VARIANTS turns most of them on at once for the build-time glslangValidator check.
#ifndef OBSCURA_VARIANTS_GLSL
#define OBSCURA_VARIANTS_GLSL
#ifdef OBSCURA_CHECK_ALL_VARIANTS
#define LIT 1
#define HAS_BASE_COLOR_TEXTURE 1
#define HAS_METALLIC_ROUGHNESS_TEXTURE 1
#define HAS_OCCLUSION_TEXTURE 1
#define HAS_EMISSIVE_TEXTURE 1
#define TONE_MAP_PBR_NEUTRAL 1
#define ALPHA_MASK 1
#define TEXGEN 1
#define TEXGEN_S 3
#define TEXGEN_T 3
#define TEXGEN_R 2
#define TEXGEN_Q 1
#define COMBINE 0
#define BUMP 1
#define TEXTURE_SHADING SHADING_MODEL_PHONG
#define SHADING_PER_VERTEX 1
#define LIGHTING_GL 1
#define LIGHTING_GL_TWO_SIDED 1
#define LIGHT_COUNT 3
#define LIGHT_KINDS 0, 2, 4
#define INSTANCED 1
#endif

#include "shader_interface.h" // COMBINE_* values
#ifndef COMBINE
#define COMBINE COMBINE_MODULATE
#endif

// The lighting equation per fragment (lighting.glsl's evaluateLighting), with its constants passed
// from the vertex shader in flat inputs.
#if defined(LIT) && !defined(TEXTURE_SHADING)
#define LIGHTING_PER_FRAGMENT 1
#endif

// Bump mapping with texgen: the texture coordinates come from the perturbed normal, so texgen
// runs per fragment (the reflection of a bumpy mirror); otherwise per vertex, as in GL.
#if defined(BUMP) && defined(TEXGEN)
#define TEXGEN_PER_FRAGMENT 1
#endif

// The varyings a variant's fragment stage reads; mesh.vert writes only these (each one costs
// set-up per triangle and interpolation per pixel). Checked for every variant the plan makes by
// tests/interface (VaryingsPerVariant): nothing the vertex stage writes goes unread.
// Eye-space position: lighting per pixel, bump, texture shading per pixel, texgen per
// fragment, the ray-traced reflection.
#if defined(LIGHTING_PER_FRAGMENT) || defined(BUMP) || (defined(TEXTURE_SHADING) && !defined(SHADING_PER_VERTEX)) || \
    defined(TEXGEN_PER_FRAGMENT) || defined(RAY_TRACED)
#define VARYING_EYE_POSITION 1
#endif
// Eye-space normal: the shading normal's users (and the ray-traced reflection).
#if defined(LIGHTING_PER_FRAGMENT) || (defined(TEXTURE_SHADING) && !defined(SHADING_PER_VERTEX)) || \
    defined(DEBUG_EYE_NORMAL) || defined(TEXGEN_PER_FRAGMENT) || defined(RAY_TRACED)
#define VARYING_EYE_NORMAL 1
#endif
// The tangent: the normal texture perturbs the shading normal only where there is one.
#if defined(NORMAL_TEXTURE) && defined(VARYING_EYE_NORMAL)
#define VARYING_EYE_TANGENT 1
#endif
// TEXCOORD_0 and the base colour's transformed UV: the textures that are sampled.
#if defined(HAS_BASE_COLOR_TEXTURE) || (defined(VARYING_EYE_NORMAL) && (defined(NORMAL_TEXTURE) || defined(BUMP))) || \
    (defined(LIGHTING_PER_FRAGMENT) &&                                                                        \
     (defined(HAS_METALLIC_ROUGHNESS_TEXTURE) || defined(HAS_OCCLUSION_TEXTURE) || defined(HAS_EMISSIVE_TEXTURE))) || \
    defined(TEXGEN_PER_FRAGMENT)
#define VARYING_TEXCOORD 1
#endif
// The material colour (baseColorFactor x vertex colour, multiplied in the vertex stage): GL's
// lighting computes its colour per vertex and needs it only for the alpha test and texture shading.
#if !defined(LIGHTING_GL) || defined(ALPHA_MASK) || defined(TEXTURE_SHADING)
#define VARYING_COLOR 1
#endif
#endif
