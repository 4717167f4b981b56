#pragma once
// The render plan: derived from the scene alone, it says which shader variants, maps and
// passes exist. It is the one place that decides the work; the renderer only executes it.
// A new effect declares here what it needs (its defines, maps and passes).
#include <array>
#include <compare>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "scene/scene.h"
#include "vk/shader_compiler.h"

namespace obscura {

enum class ColorMode { Srgb, Legacy };

// How plain lit glTF materials are lit (docs/scene-format.md, "Lighting of plain glTF
// materials"): the OpenGL lighting equation per pixel, OpenGL 2.1's fixed function per vertex,
// or glTF's own metallic-roughness BRDF with image-based light. Without a choice, a scene that
// uses an OBSCURA_* extension is lit in Fragment mode, an ordinary glTF file in Pbr.
enum class LightingMode { Fragment, Gl, Pbr };
const char* toString(LightingMode mode); // "fragment", "gl", "pbr"
std::optional<LightingMode> lightingModeFromString(const std::string& name);
LightingMode defaultLightingMode(const scene::Scene& scene);

// What the mesh pipelines do to the colour before the target stores it (--tone-map).
enum class ToneMap { None, KhrPbrNeutral };
const char* toString(ToneMap toneMap); // "none", "khr-pbr-neutral"
std::optional<ToneMap> toneMapFromString(const std::string& name);

// Debug outputs replace the fragment colour in every pipeline (tests and the bench use them).
// ConstantColor: the floor of the bench: every material drawn by one trivial unlit
// pipeline, no maps, no tables.
enum class DebugOutput { None, EyeNormal, ConstantColor };

struct PlanOptions {
    ColorMode color = ColorMode::Srgb;
    std::optional<LightingMode> lighting; // unset: defaultLightingMode(scene)
    ToneMap toneMap = ToneMap::None;
    uint32_t samples = 1; // MSAA
    DebugOutput debug = DebugOutput::None;
    int bumpDifferences = 0;                     // BUMP_DIFFERENCES: 0 the shader's default (central), 1 forward, 2 central
    std::optional<scene::Background> background; // --background: overrides the scene's
};

enum class ShadingFeature { None, Phong, Seeliger };

// What one material needs. Two materials with equal features share one pipeline.
struct MaterialFeatures {
    bool lit = true;
    // Lighting mode gl: the colour is lit per vertex (shaders/gl_lighting.glsl); double-sided
    // materials light both sides there and the fragment shader picks one by facing.
    bool glLighting = false;
    bool glTwoSided = false;
    // Lighting mode pbr: glTF's BRDF with image-based light (shaders/pbr.glsl).
    bool pbr = false;
    int specularLevels = 0; // pbr: the prefiltered cube's mip levels (SPECULAR_LEVELS)
    bool baseColorTexture = false;
    bool metallicRoughnessTexture = false; // per-pixel modes only (fragment, pbr)
    bool occlusionTexture = false;
    bool emissiveTexture = false;
    ToneMap toneMap = ToneMap::None;
    scene::AlphaMode alphaMode = scene::AlphaMode::Opaque;
    bool texgen = false;
    std::array<scene::TexgenMode, 4> texgenModes{};
    bool effectCube = false;
    scene::Combine combine = scene::Combine::Modulate;
    bool bump = false;                             // OBSCURA_bump: Blinn's perturbed normal from a height texture
    bool normalTexture = false;                    // glTF normalTexture (tangent space)
    ShadingFeature shading = ShadingFeature::None; // OBSCURA_texture_shading
    bool shadingPerVertex = false;
    bool rayTraced = false; // OBSCURA_texgen generated "rayTraced": the reflection traced per pixel
    DebugOutput debug = DebugOutput::None;
    int bumpDifferences = 0;
    // Drawn with EXT_mesh_gpu_instancing somewhere: the vertex stage reads each instance's
    // transform (otherwise the pipeline has no per-instance attributes to fetch).
    bool instanced = false;

    auto operator<=>(const MaterialFeatures&) const = default;
    ShaderDefines defines() const;
    std::string name() const;
};

struct PlannedPipeline {
    std::string name;
    MaterialFeatures features;
    ShaderDefines defines;
    std::vector<int> materials; // material indices drawn with it (-1: glTF default material)
};

struct PlannedMap {
    scene::GeneratedMap kind = scene::GeneratedMap::SphereMap;
    // The map this one is filtered from (the image-based light's source cube); unset: none.
    std::optional<scene::GeneratedMap> input;
    uint32_t levels = 0; // kinds built a level at a time: the levels built (0: the whole chain)
    uint32_t size = 256;
    scene::MapFormat format = scene::MapFormat::RGBA16F;
    int samples = 1;
    bool viewDependent = false;  // rebuilt when the camera turns
    bool lightDependent = false; // rebuilt when the first light changes
    std::vector<int> materials;  // who samples it
    std::string name() const { return scene::toString(kind); }
};

// A texture-shading lookup table (OBSCURA_texture_shading); materials with equal tables share one.
struct PlannedShadingTable {
    scene::ShadingModel model = scene::ShadingModel::Phong;
    uint32_t size = 256;
    glm::vec3 ambient{0}, diffuse{0}, specular{0};
    float shininess = 0;
    scene::MapFormat format = scene::MapFormat::RGBA16F;
    std::vector<int> materials;
    std::string name;
    bool sameTable(const PlannedShadingTable& o) const {
        return model == o.model && size == o.size && ambient == o.ambient && diffuse == o.diffuse && specular == o.specular &&
               shininess == o.shininess && format == o.format;
    }
};

// What the lit shaders compile in about each light (shaders/lighting.glsl, LIGHT_KINDS), so that
// lavapipe runs neither a light loop with a run-time bound nor a test of each light's type: the
// lights in the order the frame data holds them (at most kMaxLights), or the headlight (one
// directional light) when the scene has none.
enum class LightKind { Directional = 0, Point = 1, PointWithRange = 2, Spot = 3, SpotWithRange = 4 };
std::vector<LightKind> lightKindsOf(const std::vector<scene::Light>& lights);

struct PlannedPass {
    std::string name;
    std::string kind; // "compute" or "graphics"
};

struct RenderPlan {
    PlanOptions options;
    LightingMode lighting = LightingMode::Fragment; // the mode used: the option, else the scene's default
    std::vector<PlannedPipeline> pipelines;
    std::vector<int> materialPipeline; // indexed by material + 1 (slot 0: the default material); -1 unused
    std::vector<PlannedMap> maps;
    std::vector<PlannedShadingTable> shadingTables;
    std::vector<int> materialShadingTable; // indexed by material + 1; -1: none
    std::vector<PlannedPass> passes;
    std::vector<LightKind> lights; // the layout the lit pipelines were compiled for
    bool rayTracing = false;       // some material traces the scene: the BVH is built and bound
    bool sceneEnvironment = false; // OBSCURA_environment source "scene": the cube is rendered from a node
    // What shows where no geometry is drawn. Kind::Environment: the background pipeline
    // (render/background_pass.h) draws the environment in the scene pass after the opaque
    // meshes, where they left the far plane; a colour is the clear colour.
    scene::Background background;
    std::string environmentSource; // the source's name where one is given ("procedural sky", "equirect", ...)
    bool drawsEnvironmentBackground() const { return background.kind == scene::Background::Kind::Environment; }

    int pipelineOf(int material) const { return materialPipeline[size_t(material + 1)]; }
    int shadingTableOf(int material) const { return materialShadingTable[size_t(material + 1)]; }
    const PlannedMap* findMap(scene::GeneratedMap kind) const;
    std::string describe() const;
    nlohmann::json toJson() const;
};

// Throws InputError for combinations the renderer does not support.
RenderPlan buildRenderPlan(const scene::Scene& scene, const PlanOptions& options);

} // namespace obscura
