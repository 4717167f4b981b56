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
#endif
