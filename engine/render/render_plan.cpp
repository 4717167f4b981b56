#include "render/render_plan.h"

#include <algorithm>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "util/error.h"

namespace obscura {
using scene::AlphaMode;
using scene::GeneratedMap;
using scene::TexgenMode;

ShaderDefines MaterialFeatures::defines() const {
    ShaderDefines d;
    if (lit) d.push_back({"LIT"});
    if (baseColorTexture) d.push_back({"HAS_BASE_COLOR_TEXTURE"});
    if (alphaMode == AlphaMode::Mask) d.push_back({"ALPHA_MASK"});
    if (texgen) {
        d.push_back({"TEXGEN"});
        const char* names[4] = {"TEXGEN_S", "TEXGEN_T", "TEXGEN_R", "TEXGEN_Q"};
        for (int c = 0; c < 4; ++c)
            if (texgenModes[c] != TexgenMode::None) d.push_back({names[c], std::to_string(int(texgenModes[c]))});
        if (effectCube) d.push_back({"EFFECT_CUBE"});
        d.push_back({"COMBINE", std::to_string(int(combine))});
    }
    return d;
}

std::string MaterialFeatures::name() const {
    std::string n = lit ? "lit" : "unlit";
    if (baseColorTexture) n += "+baseColorTexture";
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
    return n;
}

const PlannedMap* RenderPlan::findMap(GeneratedMap kind) const {
    for (const auto& m : maps)
        if (m.kind == kind) return &m;
    return nullptr;
}

namespace {

MaterialFeatures featuresOf(const scene::Scene& scene, const scene::Material& m) {
    MaterialFeatures f;
    f.lit = !m.unlit;
    f.baseColorTexture = bool(m.baseColorTexture);
    f.alphaMode = m.alphaMode;
    if (m.texgen) {
        f.texgen = true;
        for (int c = 0; c < 4; ++c) f.texgenModes[c] = m.texgen->coords[c].mode;
        f.combine = m.texgen->combine;
        const auto& src = m.texgen->source;
        f.effectCube = src.kind == scene::TextureSourceKind::Cube ||
                       (src.kind == scene::TextureSourceKind::Generated && src.generated == GeneratedMap::CubeMap);
    }
    (void)scene;
    return f;
}

void requestMap(RenderPlan& plan, const scene::Scene& scene, GeneratedMap kind, int material, const std::string& where) {
    if (!scene.environment)
        throw InputError(scene.source.string() + ": " + where + " uses the generated map \"" + scene::toString(kind) +
                         "\", but the scene has no OBSCURA_environment");
    const auto& env = *scene.environment;
    for (auto& m : plan.maps)
        if (m.kind == kind) {
            if (std::find(m.materials.begin(), m.materials.end(), material) == m.materials.end()) m.materials.push_back(material);
            return;
        }
    PlannedMap map;
    map.kind = kind;
    map.samples = env.samples;
    map.format = env.format;
    auto missing = [&](const char* field) {
        return InputError(scene.source.string() + ": " + where + " uses the generated map \"" + scene::toString(kind) +
                          "\", but extensions.OBSCURA_environment has no \"" + field + "\"");
    };
    switch (kind) {
    case GeneratedMap::SphereMap:
        if (!env.sphereMapSize) throw missing("sphereMap");
        map.size = uint32_t(env.sphereMapSize);
        map.viewDependent = true;
        break;
    case GeneratedMap::CubeMap:
        if (!env.cubeMapSize) throw missing("cubeMap");
        map.size = uint32_t(env.cubeMapSize);
        break;
    case GeneratedMap::PhongMap:
        if (!env.phongMapSize) throw missing("phongMap");
        map.size = uint32_t(env.phongMapSize);
        map.viewDependent = true;
        map.lightDependent = true;
        break;
    case GeneratedMap::Stripes:
        if (!env.stripesSize) throw missing("stripes");
        map.size = uint32_t(env.stripesSize);
        map.format = scene::MapFormat::RGBA8; // black and white: 8 bits are exact
        break;
    }
    map.materials.push_back(material);
    plan.maps.push_back(map);
}

} // namespace

RenderPlan buildRenderPlan(const scene::Scene& scene, const PlanOptions& options) {
    RenderPlan plan;
    plan.options = options;
    plan.materialPipeline.assign(scene.materials.size() + 1, -1);
    std::map<MaterialFeatures, int> byFeatures;

    // Only materials that some drawn primitive uses are planned.
    std::vector<char> used(scene.materials.size() + 1, 0);
    for (const auto& inst : scene.instances)
        for (const auto& prim : scene.meshes[inst.mesh].primitives) used[size_t(prim.material + 1)] = 1;

    for (int material = -1; material < int(scene.materials.size()); ++material) {
        if (!used[size_t(material + 1)]) continue;
        const scene::Material& m = scene::materialOf(scene, material);
        const MaterialFeatures features = featuresOf(scene, m);
        auto [it, inserted] = byFeatures.emplace(features, int(plan.pipelines.size()));
        if (inserted) plan.pipelines.push_back({features.name(), features, features.defines(), {}});
        plan.pipelines[size_t(it->second)].materials.push_back(material);
        plan.materialPipeline[size_t(material + 1)] = it->second;

        const std::string where = "materials[" + std::to_string(material) + "]";
        if (m.texgen && m.texgen->source.kind == scene::TextureSourceKind::Generated)
            requestMap(plan, scene, m.texgen->source.generated, material, where + ".extensions.OBSCURA_texgen");
    }

    for (const auto& map : plan.maps) plan.passes.push_back({"build " + map.name(), "compute"});
    plan.passes.push_back({"scene", "graphics"});
    return plan;
}

std::string RenderPlan::describe() const {
    std::ostringstream out;
    out << "render plan: " << pipelines.size() << " pipeline(s), " << maps.size() << " generated map(s), "
        << passes.size() << " pass(es); colour " << (options.color == ColorMode::Srgb ? "sRGB" : "legacy")
        << ", " << options.samples << "x MSAA\n";
    out << "passes:\n";
    for (size_t i = 0; i < passes.size(); ++i) out << "  " << i + 1 << ". " << passes[i].name << " (" << passes[i].kind << ")\n";
    out << "pipelines:\n";
    for (const auto& p : pipelines) {
        out << "  " << p.name << "  [" << describeDefines(p.defines) << "]  materials:";
        for (int m : p.materials) out << " " << (m < 0 ? std::string("default") : std::to_string(m));
        out << "\n";
    }
    if (!maps.empty()) out << "maps:\n";
    for (const auto& m : maps) {
        out << "  " << m.name() << "  " << m.size << (m.kind == GeneratedMap::Stripes ? "x1" : "") << " "
            << scene::toString(m.format) << ", " << m.samples << "x" << m.samples << " samples"
            << (m.viewDependent ? ", view-dependent" : "") << (m.lightDependent ? ", light-dependent" : "") << "\n";
    }
    return out.str();
}

nlohmann::json RenderPlan::toJson() const {
    nlohmann::json j;
    j["color"] = options.color == ColorMode::Srgb ? "srgb" : "legacy";
    j["samples"] = options.samples;
    for (const auto& p : passes) j["passes"].push_back({{"name", p.name}, {"kind", p.kind}});
    for (const auto& p : pipelines) {
        nlohmann::json defines = nlohmann::json::array();
        for (const auto& d : p.defines) defines.push_back(d.value == "1" ? d.name : d.name + "=" + d.value);
        j["pipelines"].push_back({{"name", p.name}, {"defines", defines}, {"materials", p.materials}});
    }
    j["maps"] = nlohmann::json::array();
    for (const auto& m : maps)
        j["maps"].push_back({{"name", m.name()}, {"size", m.size}, {"format", scene::toString(m.format)},
                             {"samples", m.samples}, {"viewDependent", m.viewDependent},
                             {"lightDependent", m.lightDependent}, {"materials", m.materials}});
    return j;
}

} // namespace obscura
