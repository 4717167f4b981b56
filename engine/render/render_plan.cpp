#include "render/render_plan.h"

#include <algorithm>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "render/gpu_types.h"
#include "render/maps/map_kind.h"
#include "util/error.h"
#include "util/log.h"
#include "vk/resources.h"

namespace obscura {
using scene::AlphaMode;
using scene::GeneratedMap;
using scene::TexgenMode;

const char* toString(LightingMode mode) {
    switch (mode) {
    case LightingMode::Fragment: return "fragment";
    case LightingMode::Gl: return "gl";
    case LightingMode::Pbr: return "pbr";
    }
    return "?";
}

std::optional<LightingMode> lightingModeFromString(const std::string& name) {
    for (LightingMode mode : {LightingMode::Fragment, LightingMode::Gl, LightingMode::Pbr})
        if (name == toString(mode)) return mode;
    return std::nullopt;
}

LightingMode defaultLightingMode(const scene::Scene& scene) {
    // A scene made in code says what it uses by its content, not by extensionsUsed.
    bool obscura = scene.usesObscuraExtensions || scene.environment.has_value();
    for (const auto& m : scene.materials) obscura |= m.texgen || m.bump || m.textureShading;
    return obscura ? LightingMode::Fragment : LightingMode::Pbr;
}

const char* toString(ToneMap toneMap) { return toneMap == ToneMap::KhrPbrNeutral ? "khr-pbr-neutral" : "none"; }

std::optional<ToneMap> toneMapFromString(const std::string& name) {
    if (name == "none") return ToneMap::None;
    if (name == "khr-pbr-neutral") return ToneMap::KhrPbrNeutral;
    return std::nullopt;
}

// The scene's enums travel to the shaders as define values; these are the values
// shaders/shader_interface.h gives the GLSL.
static_assert(int(TexgenMode::None) == TEXGEN_NONE && int(TexgenMode::ObjectLinear) == TEXGEN_OBJECT_LINEAR &&
              int(TexgenMode::EyeLinear) == TEXGEN_EYE_LINEAR && int(TexgenMode::SphereMap) == TEXGEN_SPHERE_MAP &&
              int(TexgenMode::ReflectionMap) == TEXGEN_REFLECTION_MAP && int(TexgenMode::NormalMap) == TEXGEN_NORMAL_MAP);
static_assert(int(scene::Combine::Modulate) == COMBINE_MODULATE && int(scene::Combine::Replace) == COMBINE_REPLACE &&
              int(scene::Combine::Decal) == COMBINE_DECAL && int(scene::Combine::Add) == COMBINE_ADD);

ShaderDefines MaterialFeatures::defines() const {
    ShaderDefines d;
    if (lit && !glLighting) d.push_back({"LIT"});
    if (glLighting) d.push_back({"LIGHTING_GL"});
    if (glTwoSided) d.push_back({"LIGHTING_GL_TWO_SIDED"});
    if (pbr) d.push_back({"LIGHTING_PBR"});
    if (pbr) d.push_back({"SPECULAR_LEVELS", std::to_string(specularLevels)});
    if (baseColorTexture) d.push_back({"HAS_BASE_COLOR_TEXTURE"});
    if (metallicRoughnessTexture) d.push_back({"HAS_METALLIC_ROUGHNESS_TEXTURE"});
    if (occlusionTexture) d.push_back({"HAS_OCCLUSION_TEXTURE"});
    if (emissiveTexture) d.push_back({"HAS_EMISSIVE_TEXTURE"});
    if (toneMap == ToneMap::KhrPbrNeutral) d.push_back({"TONE_MAP_PBR_NEUTRAL"});
    if (alphaMode == AlphaMode::Mask) d.push_back({"ALPHA_MASK"});
    if (texgen) {
        d.push_back({"TEXGEN"});
        const char* names[4] = {"TEXGEN_S", "TEXGEN_T", "TEXGEN_R", "TEXGEN_Q"}; // values: shader_interface.h
        for (int c = 0; c < 4; ++c)
            if (texgenModes[c] != TexgenMode::None) d.push_back({names[c], std::to_string(int(texgenModes[c]))});
        if (effectCube) d.push_back({"EFFECT_CUBE"});
    }
    if (bump) d.push_back({"BUMP"});
    if (bump && bumpDifferences > 0) d.push_back({"BUMP_DIFFERENCES", std::to_string(bumpDifferences)});
    if (normalTexture) d.push_back({"NORMAL_TEXTURE"});
    if (shading != ShadingFeature::None) {
        d.push_back(
            {"TEXTURE_SHADING", std::to_string(shading == ShadingFeature::Phong ? SHADING_MODEL_PHONG : SHADING_MODEL_SEELIGER)});
        if (shadingPerVertex) d.push_back({"SHADING_PER_VERTEX"});
    }
    if (texgen || shading != ShadingFeature::None) d.push_back({"COMBINE", std::to_string(int(combine))});
    if (rayTraced) d.push_back({"RAY_TRACED"});
    if (debug == DebugOutput::EyeNormal) d.push_back({"DEBUG_EYE_NORMAL"});
    if (debug == DebugOutput::ConstantColor) d.push_back({"DEBUG_CONSTANT_COLOR"});
    if (instanced) d.push_back({"INSTANCED"});
    return d;
}

std::string MaterialFeatures::name() const {
    std::string n = !lit ? "unlit" : glLighting ? (glTwoSided ? "lit(gl,two-sided)" : "lit(gl)") : pbr ? "lit(pbr)" : "lit";
    if (baseColorTexture) n += "+baseColorTexture";
    if (metallicRoughnessTexture) n += "+metallicRoughnessTexture";
    if (occlusionTexture) n += "+occlusionTexture";
    if (emissiveTexture) n += "+emissiveTexture";
    if (alphaMode == AlphaMode::Mask) n += "+mask";
    if (alphaMode == AlphaMode::Blend) n += "+blend";
    if (texgen) {
        n += "+texgen(";
        const char* coords = "strq";
        bool first = true;
        for (int c = 0; c < 4; ++c) {
            if (texgenModes[c] == TexgenMode::None) continue;
            n += std::string(first ? "" : ",") + coords[c] + "=" + scene::toString(texgenModes[c]);
            first = false;
        }
        n += std::string(")") + (effectCube ? "+cube" : "+2d") + "+" + scene::toString(combine);
    }
    if (bump) n += "+bump";
    if (normalTexture) n += "+normalTexture";
    if (shading != ShadingFeature::None)
        n += std::string("+textureShading(") + (shading == ShadingFeature::Phong ? "phong" : "seeliger") + "," +
             (shadingPerVertex ? "vertex" : "fragment") + ")+" + scene::toString(combine);
    if (bump && bumpDifferences == 1) n += "(forward)";
    if (rayTraced) n += "+rayTraced";
    if (debug == DebugOutput::EyeNormal) n += "+debugEyeNormal";
    if (debug == DebugOutput::ConstantColor) n += "+debugConstantColor";
    if (instanced) n += "+instanced";
    if (toneMap == ToneMap::KhrPbrNeutral) n += "+toneMap(khr-pbr-neutral)";
    return n;
}

const PlannedMap* RenderPlan::findMap(GeneratedMap kind) const {
    for (const auto& m : maps)
        if (m.kind == kind) return &m;
    return nullptr;
}

namespace {

// Effect combinations the shaders do not implement are refused here, naming the material
// (docs/techniques.md lists the supported ones).
void checkCombination(const scene::Scene& scene, const scene::Material& m, int material) {
    const std::string where = scene.source.string() + ": materials[" + std::to_string(material) + "]";
    if (m.bump && m.normalTexture)
        throw InputError(where +
                         ": OBSCURA_bump and normalTexture together are not supported (both perturb the normal); keep one");
    if (m.bump && m.textureShading && m.textureShading->evaluate == scene::Evaluate::Vertex)
        throw InputError(where + ": OBSCURA_bump with OBSCURA_texture_shading evaluate \"vertex\" is not supported "
                                 "(per-vertex s, t cannot see a per-pixel normal); use evaluate \"fragment\"");
}

// The prefiltered specular cube's mip levels, one a roughness step: down to 4 x 4 texels a face
// (a 128 cube: 6 levels, roughness 0, 0.2, ... 1). Smaller levels cannot hold even the widest
// lobe: on 1 x 1 faces the seamless filter blends six values, and roughness 1 came out 4 % off
// there (tests/lighting/pbr_accuracy_test.cpp).
int specularLevelsOf(const scene::Scene& scene) {
    const auto size = uint32_t(scene::generatedMapSettings(scene.environment, GeneratedMap::SpecularEnvironment).size);
    const int full = int(mipLevelCount(size, size));
    return std::max(full - 2, 1);
}

MaterialFeatures featuresOf(const scene::Scene& scene, const scene::Material& m, const PlanOptions& options,
                            LightingMode lighting) {
    MaterialFeatures f;
    f.debug = options.debug;
    if (options.debug == DebugOutput::ConstantColor) { // the floor: only what depth and blending need
        f.lit = false;
        f.alphaMode = m.alphaMode == scene::AlphaMode::Blend ? m.alphaMode : scene::AlphaMode::Opaque;
        return f;
    }
    f.bump = m.bump.has_value();
    f.bumpDifferences = f.bump ? options.bumpDifferences : 0;
    f.normalTexture = bool(m.normalTexture);
    if (m.textureShading) {
        f.shading = m.textureShading->model == scene::ShadingModel::Phong ? ShadingFeature::Phong : ShadingFeature::Seeliger;
        f.shadingPerVertex = m.textureShading->evaluate == scene::Evaluate::Vertex;
        f.combine = m.textureShading->combine;
    }
    f.lit = !m.unlit;
    // GL's lighting per vertex applies to plain lit materials: texture shading replaces
    // lighting, and Blinn's bump is a per-pixel normal, so those keep their own.
    f.toneMap = options.toneMap;
    if (lighting == LightingMode::Gl && f.lit && !m.textureShading && !m.bump) {
        f.glLighting = true;
        f.glTwoSided = m.doubleSided;
        f.normalTexture = false; // not used in gl mode (the contract)
    }
    // The other material textures apply where lighting is per pixel (fragment, pbr).
    const bool perPixelLit = f.lit && !f.glLighting && !m.textureShading;
    if (lighting == LightingMode::Pbr && perPixelLit) {
        f.pbr = true;
        f.specularLevels = specularLevelsOf(scene);
    }
    f.metallicRoughnessTexture = perPixelLit && bool(m.metallicRoughnessTexture);
    f.occlusionTexture = perPixelLit && bool(m.occlusionTexture);
    f.emissiveTexture = perPixelLit && bool(m.emissiveTexture);
    f.baseColorTexture = bool(m.baseColorTexture);
    f.alphaMode = m.alphaMode;
    if (m.texgen) {
        f.texgen = true;
        for (int c = 0; c < 4; ++c) f.texgenModes[c] = m.texgen->coords[c].mode;
        f.combine = m.texgen->combine;
        const auto& src = m.texgen->source;
        const MapKind* built = builtMapKindOf(src);
        f.effectCube = src.kind == scene::TextureSourceKind::Cube || (built && built->shape == MapKind::Shape::Cube);
        f.rayTraced = src.kind == scene::TextureSourceKind::RayTraced;
    }
    return f;
}

// A map of `kind` for `material`, planned once, from the settings the scene gives the kind
// (scene/generated_map.h) and what its MapKind says; a kind filtered from another plans that one
// first. A texgen source's kind needs its object in OBSCURA_environment; the pbr mode's have
// defaults.
void requestMap(RenderPlan& plan, const scene::Scene& scene, GeneratedMap kind, int material, const std::string& where) {
    for (auto& m : plan.maps)
        if (m.kind == kind) {
            if (std::find(m.materials.begin(), m.materials.end(), material) == m.materials.end()) m.materials.push_back(material);
            return;
        }
    const scene::GeneratedMapScene& named = scene::sceneKindOf(kind);
    const std::string uses = scene.source.string() + ": " + where + " uses the generated map \"" + named.name + "\", but ";
    if (named.use == scene::MapUse::Texgen && !scene.environment) throw InputError(uses + "the scene has no OBSCURA_environment");
    const scene::GeneratedMapSettings settings = scene::generatedMapSettings(scene.environment, kind);
    if (!settings.requested) throw InputError(uses + "extensions.OBSCURA_environment has no \"" + named.environmentField + "\"");
    const MapKind& built = mapKindOf(kind);
    if (built.input) requestMap(plan, scene, *built.input, material, where);
    const scene::EnvironmentExtension env = scene.environment ? *scene.environment : scene::EnvironmentExtension{};
    PlannedMap map;
    map.kind = kind;
    map.input = built.input;
    map.size = uint32_t(settings.size);
    map.samples = settings.samples ? settings.samples : env.samples;
    map.format = built.format ? *built.format : env.format;
    if (built.buildsEachLevel) map.levels = uint32_t(specularLevelsOf(scene));
    map.viewDependent = built.followsViewRotation;
    map.lightDependent = built.followsLight;
    map.materials.push_back(material);
    plan.maps.push_back(map);
}

// The pbr mode's image-based light (docs/scene-format.md, "pbr"): every kind of MapUse::PbrLighting
// (the environment as a mipmapped cube, the GGX-prefiltered specular cube and the irradiance
// filtered from it, and the split-sum table). From the scene's OBSCURA_environment.source, else
// the analytic sky.
void requestImageBasedLight(RenderPlan& plan, const scene::Scene& scene, int material) {
    for (size_t i = 0; i < scene::kGeneratedMapCount; ++i)
        if (scene::sceneKindOf(GeneratedMap(i)).use == scene::MapUse::PbrLighting)
            requestMap(plan, scene, GeneratedMap(i), material, "the pbr lighting mode");
}

void requestShadingTable(RenderPlan& plan, const scene::Scene& scene, const scene::TextureShadingExtension& ts, int material) {
    PlannedShadingTable table;
    table.model = ts.model;
    table.size = uint32_t(ts.tableSize);
    table.ambient = ts.ambient;
    table.diffuse = ts.diffuse;
    table.specular = ts.specular;
    table.shininess = ts.shininess;
    if (scene.environment) table.format = scene.environment->format;
    for (size_t i = 0; i < plan.shadingTables.size(); ++i)
        if (plan.shadingTables[i].sameTable(table)) {
            plan.shadingTables[i].materials.push_back(material);
            plan.materialShadingTable[size_t(material + 1)] = int(i);
            return;
        }
    table.name = std::string(ts.model == scene::ShadingModel::Phong ? "phongTable" : "seeligerTable") +
                 std::to_string(plan.shadingTables.size());
    table.materials.push_back(material);
    plan.materialShadingTable[size_t(material + 1)] = int(plan.shadingTables.size());
    plan.shadingTables.push_back(table);
}

// The background (docs/scene-format.md): the option, else the scene's, else the colour mode's
// default: legacy clears to opaque black (GL's clear colour, alpha 1), sRGB shows the
// environment where a source is given, else 0.05 grey.
scene::Background resolveBackground(const scene::Scene& scene, const PlanOptions& options) {
    const auto* env = scene.environment ? &*scene.environment : nullptr;
    scene::Background b;
    if (options.background)
        b = *options.background;
    else if (env && env->background)
        b = *env->background;
    else if (options.color == ColorMode::Legacy)
        b.color = {0, 0, 0, 1};
    else if (env && env->hasSource)
        b.kind = scene::Background::Kind::Environment;
    else
        b.color = {0.05f, 0.05f, 0.05f, 1};
    if (b.kind == scene::Background::Kind::Environment && (!env || !env->hasSource))
        throw InputError(scene.source.string() + ": --background environment shows the environment, but the scene " +
                         (env ? "gives no extensions.OBSCURA_environment.source" : "has no OBSCURA_environment"));
    return b;
}

} // namespace

std::vector<LightKind> lightKindsOf(const std::vector<scene::Light>& lights) {
    std::vector<LightKind> kinds;
    for (const auto& l : lights) {
        if (kinds.size() == size_t(kMaxLights)) break;
        const bool range = l.range > 0.0f;
        switch (l.type) {
        case scene::Light::Type::Directional: kinds.push_back(LightKind::Directional); break;
        case scene::Light::Type::Point: kinds.push_back(range ? LightKind::PointWithRange : LightKind::Point); break;
        case scene::Light::Type::Spot: kinds.push_back(range ? LightKind::SpotWithRange : LightKind::Spot); break;
        }
    }
    if (kinds.empty()) kinds.push_back(LightKind::Directional); // the headlight
    return kinds;
}

RenderPlan buildRenderPlan(const scene::Scene& scene, const PlanOptions& options) {
    RenderPlan plan;
    plan.options = options;
    plan.materialPipeline.assign(scene.materials.size() + 1, -1);
    plan.materialShadingTable.assign(scene.materials.size() + 1, -1);
    std::map<MaterialFeatures, int> byFeatures;
    plan.lights = lightKindsOf(scene.lights);
    plan.lighting = options.lighting ? *options.lighting : defaultLightingMode(scene);

    // Only materials that some drawn primitive uses are planned.
    std::vector<char> used(scene.materials.size() + 1, 0), instanced(scene.materials.size() + 1, 0);
    for (const auto& inst : scene.instances)
        for (const auto& prim : scene.meshes[inst.mesh].primitives) {
            used[size_t(prim.material + 1)] = 1;
            if (inst.batch >= 0) instanced[size_t(prim.material + 1)] = 1;
        }

    for (int material = -1; material < int(scene.materials.size()); ++material) {
        if (!used[size_t(material + 1)]) continue;
        const scene::Material& m = scene::materialOf(scene, material);
        checkCombination(scene, m, material);
        MaterialFeatures features = featuresOf(scene, m, options, plan.lighting);
        features.instanced = instanced[size_t(material + 1)] != 0;
        auto [it, inserted] = byFeatures.emplace(features, int(plan.pipelines.size()));
        if (inserted) {
            ShaderDefines defines = features.defines();
            if (features.lit || features.shading != ShadingFeature::None) {
                // pbr has no headlight: a scene without lights is lit by its environment alone.
                const bool none = features.pbr && scene.lights.empty();
                std::string kinds;
                for (LightKind k : plan.lights) kinds += (kinds.empty() ? "" : ",") + std::to_string(int(k));
                defines.push_back({"LIGHT_COUNT", none ? "0" : std::to_string(plan.lights.size())});
                if (!none) defines.push_back({"LIGHT_KINDS", kinds});
            }
            plan.pipelines.push_back({features.name(), features, std::move(defines), {}});
        }
        plan.pipelines[size_t(it->second)].materials.push_back(material);
        plan.materialPipeline[size_t(material + 1)] = it->second;

        if (features.debug == DebugOutput::ConstantColor) continue; // no maps, no tables
        const std::string where = "materials[" + std::to_string(material) + "]";
        if (features.rayTraced)
            plan.rayTracing = true;
        else if (m.texgen && m.texgen->source.kind == scene::TextureSourceKind::Generated)
            requestMap(plan, scene, m.texgen->source.generated, material, where + ".extensions.OBSCURA_texgen");
        if (m.textureShading) requestShadingTable(plan, scene, *m.textureShading, material);
        if (features.pbr) requestImageBasedLight(plan, scene, material);
    }

    const bool anyLit =
        std::any_of(plan.pipelines.begin(), plan.pipelines.end(), [](const PlannedPipeline& p) { return p.features.lit; });
    if (anyLit && scene.lights.size() > size_t(kMaxLights))
        warnOnce("too many lights " + scene.source.string(), scene.source.string() + ": " + std::to_string(scene.lights.size()) +
                                                                 " lights; lighting uses the first " +
                                                                 std::to_string(kMaxLights) + " (OpenGL 2.1's guaranteed count)");

    plan.background = resolveBackground(scene, options);
    if (scene.environment && scene.environment->hasSource)
        plan.environmentSource = scene::toString(scene.environment->sourceKind);
    // The scene as environment: its cube is rendered first, when a map or the background is built from it.
    const bool sceneSource = scene.environment && scene.environment->hasSource &&
                             scene.environment->sourceKind == scene::EnvironmentSourceKind::SceneNode;
    for (const auto& map : plan.maps)
        if (sceneSource && mapKindOf(map.kind).samplesEnvironment) plan.sceneEnvironment = true;
    if (sceneSource && plan.drawsEnvironmentBackground()) plan.sceneEnvironment = true;
    if (plan.sceneEnvironment) plan.passes.push_back({"build sceneCube", "graphics"});
    for (const auto& map : plan.maps) plan.passes.push_back({"build " + map.name(), "compute"});
    for (const auto& table : plan.shadingTables) plan.passes.push_back({"build " + table.name, "compute"});
    plan.passes.push_back({"scene", "graphics"});
    return plan;
}

std::string RenderPlan::describe() const {
    std::ostringstream out;
    out << "render plan: " << pipelines.size() << " pipeline(s), " << maps.size() + shadingTables.size() << " generated map(s), "
        << passes.size() << " pass(es); colour " << (options.color == ColorMode::Srgb ? "sRGB" : "legacy") << ", lighting "
        << toString(lighting) << (options.lighting ? "" : " (the scene's default)") << ", tone map " << toString(options.toneMap)
        << ", " << options.samples << "x MSAA\n";
    out << "background: " << scene::describe(background)
        << (drawsEnvironmentBackground() ? " (" + environmentSource + ", the background pipeline drawn after the opaque meshes)"
                                         : std::string(" (the clear colour)"))
        << "\n";
    out << "passes:\n";
    for (size_t i = 0; i < passes.size(); ++i) out << "  " << i + 1 << ". " << passes[i].name << " (" << passes[i].kind << ")\n";
    out << "pipelines:\n";
    for (const auto& p : pipelines) {
        out << "  " << p.name << "  [" << describeDefines(p.defines) << "]  materials:";
        for (int m : p.materials) out << " " << (m < 0 ? std::string("default") : std::to_string(m));
        out << "\n";
    }
    if (!maps.empty() || !shadingTables.empty()) out << "maps:\n";
    for (const auto& m : maps) {
        out << "  " << m.name() << "  " << m.size << (mapKindOf(m.kind).shape == MapKind::Shape::Row ? "x1" : "") << " "
            << scene::toString(m.format) << ", "
            << (mapKindOf(m.kind).samplesEnvironment || scene::sceneKindOf(m.kind).use == scene::MapUse::Texgen
                    ? std::to_string(m.samples) + "x" + std::to_string(m.samples) + " samples"
                    : std::to_string(m.samples) + " importance samples a texel")
            << (m.viewDependent ? ", view-dependent" : "") << (m.lightDependent ? ", light-dependent" : "")
            << (m.input ? std::string(", filtered from ") + scene::toString(*m.input) : std::string()) << "\n";
    }
    for (const auto& l : shadingTables)
        out << "  " << l.name << "  " << l.size << "x" << l.size << " " << scene::toString(l.format) << ", "
            << (l.model == scene::ShadingModel::Phong ? "phong" : "seeliger") << " lookup table, light-independent\n";
    return out.str();
}

nlohmann::json RenderPlan::toJson() const {
    nlohmann::json j;
    j["color"] = options.color == ColorMode::Srgb ? "srgb" : "legacy";
    j["lighting"] = toString(lighting);
    j["toneMap"] = toString(options.toneMap);
    j["samples"] = options.samples;
    if (drawsEnvironmentBackground())
        j["background"] = "environment";
    else
        j["background"] = {background.color.r, background.color.g, background.color.b, background.color.a};
    for (const auto& p : passes) j["passes"].push_back({{"name", p.name}, {"kind", p.kind}});
    for (const auto& p : pipelines) {
        nlohmann::json defines = nlohmann::json::array();
        for (const auto& d : p.defines) defines.push_back(d.value == "1" ? d.name : d.name + "=" + d.value);
        j["pipelines"].push_back({{"name", p.name}, {"defines", defines}, {"materials", p.materials}});
    }
    j["maps"] = nlohmann::json::array();
    for (const auto& m : maps)
        j["maps"].push_back({{"name", m.name()},
                             {"size", m.size},
                             {"format", scene::toString(m.format)},
                             {"samples", m.samples},
                             {"viewDependent", m.viewDependent},
                             {"lightDependent", m.lightDependent},
                             {"materials", m.materials}});
    for (const auto& l : shadingTables)
        j["maps"].push_back({{"name", l.name},
                             {"size", l.size},
                             {"format", scene::toString(l.format)},
                             {"samples", 1},
                             {"viewDependent", false},
                             {"lightDependent", false},
                             {"materials", l.materials}});
    return j;
}

} // namespace obscura
