// The one place where the C++ engine and the GLSL shaders agree: enum values, descriptor sets
// and bindings, and the layouts of every uniform block and push-constant block.
//
// GLSL includes this file directly (GL_GOOGLE_include_directive); C++ includes it through
// engine/render/shader_interface.h, which first maps vec4 / ivec4 / mat4 onto GLM. It is
// written in the common subset of the two languages: #define for values, plain structs whose
// members are all vec4, ivec4 or mat4 (or arrays of them), so that std140, std430 and the C++
// layout coincide without padding rules. tests/interface/shader_interface_check.cpp checks
// every member offset and block size against glslang's reflection of the real shaders.
#ifndef OBSCURA_SHADER_INTERFACE_H
#define OBSCURA_SHADER_INTERFACE_H

// ---- Texgen modes: the values of the TEXGEN_S, TEXGEN_T, TEXGEN_R, TEXGEN_Q defines.
#define TEXGEN_NONE 0
#define TEXGEN_OBJECT_LINEAR 1
#define TEXGEN_EYE_LINEAR 2
#define TEXGEN_SPHERE_MAP 3
#define TEXGEN_REFLECTION_MAP 4
#define TEXGEN_NORMAL_MAP 5

// ---- GL texture environment: the values of the COMBINE define.
#define COMBINE_MODULATE 0
#define COMBINE_REPLACE 1
#define COMBINE_DECAL 2
#define COMBINE_ADD 3

// ---- Texture-shading models: the values of the TEXTURE_SHADING define (mesh shaders) and of
// the SHADING_TABLE_MODEL define (the table builder, shading_table.comp).
#define SHADING_MODEL_PHONG 1
#define SHADING_MODEL_SEELIGER 2

// ---- Light types: LightData.params.z.
#define MAX_LIGHTS 8
#define LIGHT_DIRECTIONAL 0
#define LIGHT_POINT 1
#define LIGHT_SPOT 2

// ---- Environment sources of the map builders: the values of the ENV_SOURCE define.
#define ENV_SKY 0
#define ENV_EQUIRECT 1
#define ENV_CUBE 2
#define ENV_UNIFORM 3 // one radiance in every direction, compiled in as ENV_UNIFORM_COLOR

// ---- Descriptor sets and bindings of the mesh pipelines.
#define SET_FRAME 0
#define SET_MATERIAL 1
#define SET_RAY_TRACE 2
#define BINDING_FRAME_UNIFORMS 0     // set SET_FRAME: FrameData
#define BINDING_MATERIAL_UNIFORMS 0  // set SET_MATERIAL: MaterialData
#define BINDING_BASE_COLOR_TEXTURE 1 // sampler2D
#define BINDING_EFFECT_TEXTURE 2     // sampler2D or samplerCube: the texgen texture
#define BINDING_DETAIL_TEXTURE 3     // sampler2D: bump height or tangent-space normals
#define BINDING_SHADING_TABLE 4      // sampler2D: the texture-shading table
#define BINDING_METALLIC_ROUGHNESS_TEXTURE 5 // sampler2D: glTF metallicRoughnessTexture (B metal, G rough)
#define BINDING_OCCLUSION_TEXTURE 6          // sampler2D: glTF occlusionTexture (R)
#define BINDING_EMISSIVE_TEXTURE 7           // sampler2D: glTF emissiveTexture (sRGB)
#define BINDING_SPECULAR_ENVIRONMENT 8       // samplerCube: pbr, the GGX-prefiltered environment
#define BINDING_IRRADIANCE 9                 // samplerCube: pbr, the diffuse irradiance (E / pi)
#define BINDING_BRDF_TABLE 10                // sampler2D: pbr, the split-sum table (scale, bias)

// ---- Bindings of the map-building compute passes (one set).
#define BINDING_MAP_OUTPUT 0      // the storage image written
#define BINDING_MAP_ENVIRONMENT 1 // the environment source sampled (equirect or cube)

// ---- Bindings of the mip downsampling pass (mip_downsample.comp, one set a level).
#define BINDING_MIP_SOURCE 0 // sampler2DArray: the level above, alone in its view
#define BINDING_MIP_TARGET 1 // image2DArray: the level written

// ---- Uniform blocks of the mesh pipelines.
struct LightData {
    vec4 position;      // eye space; w = 0: xyz is the unit direction towards the light
    vec4 color;         // rgb = colour * intensity
    vec4 spotDirection; // eye space, the direction the light travels; w = cos(outer cone)
    vec4 params;        // x = cos(inner cone), y = range (0: infinite), z = LIGHT_* type
};

struct FrameData { // set SET_FRAME, binding BINDING_FRAME_UNIFORMS, std140
    mat4 projection;
    mat4 viewInverse;  // eye to world (ray tracing)
    vec4 ambientLight; // rgb, the global ambient La
    LightData lights[MAX_LIGHTS];
    ivec4 counts;      // x = number of lights
};

struct MaterialData { // set SET_MATERIAL, binding BINDING_MATERIAL_UNIFORMS, std140
    vec4 baseColorFactor;
    vec4 emissiveAlphaCutoff;  // rgb emissive, a = alpha cutoff
    vec4 specularShininess;    // rgb ks, a = n
    vec4 diffuseMetallic;      // rgb kd, a = metallic
    mat4 baseColorUvTransform; // KHR_texture_transform (upper-left 3x3)
    vec4 texgenPlanes[4];      // s, t, r, q: object planes, or eye planes already in eye space
    mat4 textureMatrix;        // applied to (s,t,r,q); includes eye-to-world for world cube maps
    vec4 shadingAmbient;       // texture shading: ambient, diffuse, specular (w = shininess)
    vec4 shadingDiffuse;
    vec4 shadingSpecular;
    vec4 bumpParams;           // x = height scale, y = normal scale
    vec4 metallicRoughness;    // x = metallic, y = roughness, z = occlusion strength (factors)
};

struct DrawData { // push constants of the mesh pipelines, std430, at most 128 bytes
    mat4 modelView;    // object to eye, composed in double precision on the CPU
    mat4 normalMatrix; // inverse transpose of modelView's 3x3, in the upper-left
};

// ---- Push constants of the map-building compute passes, one struct per kind of map (each at
// most 128 bytes). sizes: x = map size N, y = k (k*k supersamples per texel; the builders
// use k as compiled in, MAP_SAMPLES in map_common.glsl).
struct EnvironmentMapParams { // sphere map, cube map, the scene cube's sky
    vec4 eyeToWorld[3]; // columns of the inverse view's rotation (sphere maps are view-dependent)
    vec4 sunDirection;  // world, unit: the analytic sky's sun
    ivec4 sizes;
};

struct PhongMapParams {
    vec4 eyeToWorld[3];     // columns of the inverse view's rotation
    vec4 lightDirection;    // eye, unit: towards the first light
    vec4 specularShininess; // rgb specular colour, a = shininess
    ivec4 sizes;
};

struct ShadingTableParams {
    vec4 ambient;           // rgb
    vec4 diffuse;           // rgb
    vec4 specularShininess; // rgb specular, a = shininess (Phong only)
    ivec4 sizes;
};

struct ContourStripesParams {
    vec4 stripeWidth; // x = w: texel i is black where (i + 0.5) / N < w
    ivec4 sizes;
};

// The image-based light of the pbr lighting mode (ibl_specular.comp, ibl_irradiance.comp,
// brdf_table.comp). sizes: x = the map's size N (the level's, for the specular cube), y = the
// importance samples per texel, z = the mip level built, w = the level count.
struct ImageBasedLightParams {
    vec4 roughnessSource; // x = the level's roughness, y = the source cube's face size (level 0)
    ivec4 sizes;
};

// ---- Push constants of the background pipeline (background.vert, background.frag).
struct BackgroundParams {
    // Vulkan clip space to world-oriented eye space: the inverse projection, then the
    // eye-to-world rotation on xyz (w kept), so a clip point maps to a homogeneous point
    // whose differences are world directions.
    mat4 clipToWorldDirection;
    vec4 sunDirection; // world, unit: the analytic sky's sun
};

#endif
