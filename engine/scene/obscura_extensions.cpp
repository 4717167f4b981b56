#include "scene/obscura_extensions.h"

#include <cmath>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "scene/extension_schema.h"
#include "util/error.h"

namespace obscura::scene {
namespace {

using nlohmann::json;

// Every parser below first checks its object against the extension's JSON Schema
// (scene/extension_schema.h), which says every type, enum, range, count, required and unknown
// field; what is left here converts. The rules a schema cannot say (an index names an object
// that exists, two extensions on one material) are the loader's (scene/gltf_loader.cpp).

double number(const json& j) { return j.get<double>(); }
int integer(const json& j) { return int(j.get<double>()); }

glm::vec3 rgb(const json& j) { return {float(number(j[0])), float(number(j[1])), float(number(j[2]))}; }

// Each enumeration's names, written once: read by the parser and by toString.
template <class E> struct EnumName {
    E value;
    const char* name;
};
constexpr EnumName<TexgenMode> kTexgenModeNames[] = {{TexgenMode::None, "NONE"},
                                                     {TexgenMode::ObjectLinear, "OBJECT_LINEAR"},
                                                     {TexgenMode::EyeLinear, "EYE_LINEAR"},
                                                     {TexgenMode::SphereMap, "SPHERE_MAP"},
                                                     {TexgenMode::ReflectionMap, "REFLECTION_MAP"},
                                                     {TexgenMode::NormalMap, "NORMAL_MAP"}};
constexpr EnumName<Combine> kCombineNames[] = {
    {Combine::Modulate, "MODULATE"}, {Combine::Replace, "REPLACE"}, {Combine::Decal, "DECAL"}, {Combine::Add, "ADD"}};
constexpr EnumName<MapFormat> kMapFormatNames[] = {
    {MapFormat::RGBA8, "rgba8"}, {MapFormat::RGBA16F, "rgba16f"}, {MapFormat::RGBA32F, "rgba32f"}};
constexpr EnumName<EyePlaneSpace> kEyePlaneSpaceNames[] = {{EyePlaneSpace::Eye, "eye"}, {EyePlaneSpace::World, "world"}};
constexpr EnumName<ShadingModel> kShadingModelNames[] = {{ShadingModel::Phong, "phong"}, {ShadingModel::Seeliger, "seeliger"}};
constexpr EnumName<Evaluate> kEvaluateNames[] = {{Evaluate::Vertex, "vertex"}, {Evaluate::Fragment, "fragment"}};
constexpr EnumName<CubeSpace> kCubeSpaceNames[] = {{CubeSpace::World, "world"}, {CubeSpace::Eye, "eye"}};
constexpr EnumName<EnvironmentSourceKind> kEnvironmentSourceNames[] = {{EnvironmentSourceKind::Equirect, "equirect"},
                                                                       {EnvironmentSourceKind::CubeFaces, "cubeFaces"},
                                                                       {EnvironmentSourceKind::ProceduralSky, "procedural sky"},
                                                                       {EnvironmentSourceKind::SceneNode, "scene"},
                                                                       {EnvironmentSourceKind::Uniform, "uniform"}};

template <class E, size_t N> const char* nameOf(const EnumName<E> (&names)[N], E value) {
    for (const auto& n : names)
        if (n.value == value) return n.name;
    return "?";
}

template <class E, size_t N> std::optional<E> valueOf(const EnumName<E> (&names)[N], const std::string& text, size_t first = 0) {
    for (size_t i = first; i < N; ++i)
        if (text == names[i].name) return names[i].value;
    return std::nullopt;
}

// The name at `path` (its schema allows only names[first..]).
template <class E, size_t N>
E parseName(const json& j, const std::string& path, const EnumName<E> (&names)[N], size_t first = 0) {
    if (auto value = valueOf(names, j.get<std::string>(), first)) return *value;
    throw InputError(path + ": " + j.dump() + " is not a name its JSON Schema allows"); // the schema and this table differ
}

Combine parseCombine(const json& j, const std::string& path) { return parseName(j, path, kCombineNames); }

} // namespace

const char* toString(TexgenMode mode) { return nameOf(kTexgenModeNames, mode); }
const char* toString(Combine combine) { return nameOf(kCombineNames, combine); }
const char* toString(MapFormat format) { return nameOf(kMapFormatNames, format); }
const char* toString(EnvironmentSourceKind kind) { return nameOf(kEnvironmentSourceNames, kind); }

GeneratedMapSettings generatedMapSettings(const std::optional<EnvironmentExtension>& environment, GeneratedMap kind) {
    return environment ? environment->map(kind) : defaultGeneratedMapSettings()[size_t(kind)];
}

void sampleGeneratedMap(TexgenExtension& texgen, GeneratedMap kind) {
    texgen.source.kind = TextureSourceKind::Generated;
    texgen.source.generated = kind;
    for (int c = 0; c < 4; ++c) texgen.coords[size_t(c)].mode = sceneKindOf(kind).texgenModes[size_t(c)];
}

TexgenExtension parseTexgen(const json& j, const std::string& path) {
    validateExtension(j, "OBSCURA_texgen", path); // every error of the object at once
    TexgenExtension ext;
    const char* names[4] = {"s", "t", "r", "q"};
    ext.coords[0].plane = {1, 0, 0, 0};
    ext.coords[1].plane = {0, 1, 0, 0};
    for (int c = 0; c < 4; ++c) {
        if (!j.contains(names[c])) continue;
        const json& cj = j[names[c]];
        // GL 2.1, 2.12.4 (the schema's per-coordinate enums): SPHERE_MAP only for s and t;
        // REFLECTION_MAP and NORMAL_MAP not for q.
        ext.coords[c].mode = parseName(cj["mode"], path + "." + names[c] + ".mode", kTexgenModeNames, /*first=*/1); // not NONE
        if (cj.contains("plane"))
            for (int i = 0; i < 4; ++i) ext.coords[c].plane[i] = number(cj["plane"][i]);
    }
    if (j.contains("eyePlaneSpace"))
        ext.eyePlaneSpace = parseName(j["eyePlaneSpace"], path + ".eyePlaneSpace", kEyePlaneSpaceNames);
    if (j.contains("textureMatrix"))
        for (int i = 0; i < 16; ++i) ext.textureMatrix[i / 4][i % 4] = number(j["textureMatrix"][i]);
    // Exactly one of texture, cubeTexture, generated (the schema's oneOf).
    if (j.contains("texture")) {
        ext.source.kind = TextureSourceKind::Texture2D;
        ext.source.texture = integer(j["texture"]["index"]);
    } else if (j.contains("cubeTexture")) {
        const json& t = j["cubeTexture"];
        ext.source.kind = TextureSourceKind::Cube;
        for (int i = 0; i < 6; ++i) ext.source.faces[i] = integer(t["faces"][i]);
        if (t.contains("sampler")) ext.source.cubeSampler = integer(t["sampler"]);
    } else if (j["generated"] == "rayTraced") {
        ext.source.kind = TextureSourceKind::RayTraced;
    } else if (auto kind = generatedMapFromString(j["generated"].get<std::string>())) {
        ext.source.kind = TextureSourceKind::Generated;
        ext.source.generated = *kind;
    } else { // the schema and the table of kinds (scene/generated_maps.def) differ
        throw InputError(path + ".generated: " + j["generated"].dump() + " is not a name its JSON Schema allows");
    }
    if (j.contains("combine")) ext.combine = parseCombine(j["combine"], path + ".combine");
    if (j.contains("cubeSpace")) ext.cubeSpace = parseName(j["cubeSpace"], path + ".cubeSpace", kCubeSpaceNames);
    return ext;
}

BumpExtension parseBump(const json& j, const std::string& path) {
    validateExtension(j, "OBSCURA_bump", path);
    BumpExtension ext;
    ext.heightTexture = integer(j["heightTexture"]["index"]);
    if (j.contains("scale")) ext.scale = float(number(j["scale"]));
    return ext;
}

TextureShadingExtension parseTextureShading(const json& j, const std::string& path) {
    validateExtension(j, "OBSCURA_texture_shading", path);
    TextureShadingExtension ext;
    if (j.contains("model")) ext.model = parseName(j["model"], path + ".model", kShadingModelNames);
    if (j.contains("lutSize")) ext.tableSize = integer(j["lutSize"]);
    if (j.contains("evaluate")) ext.evaluate = parseName(j["evaluate"], path + ".evaluate", kEvaluateNames);
    if (j.contains("ambient")) ext.ambient = rgb(j["ambient"]);
    if (j.contains("diffuse")) ext.diffuse = rgb(j["diffuse"]);
    if (j.contains("specular")) ext.specular = rgb(j["specular"]);
    if (j.contains("shininess")) ext.shininess = float(number(j["shininess"]));
    if (j.contains("combine")) ext.combine = parseCombine(j["combine"], path + ".combine");
    return ext;
}

EnvironmentExtension parseEnvironment(const json& j, const std::string& path) {
    // The schema also says that sphereMap, cubeMap and an "environment" background need a source
    // (stripes and the Phong map do not).
    validateExtension(j, "OBSCURA_environment", path);
    EnvironmentExtension env;
    env.hasSource = j.contains("source");
    if (env.hasSource) {
        const json& src = j["source"]; // exactly one of the five (the schema's oneOf)
        if (src.contains("equirect")) {
            env.sourceKind = EnvironmentSourceKind::Equirect;
            env.equirectImage = integer(src["equirect"]["image"]);
        } else if (src.contains("cubeFaces")) {
            env.sourceKind = EnvironmentSourceKind::CubeFaces;
            for (int i = 0; i < 6; ++i) env.cubeFaces[i] = integer(src["cubeFaces"][i]);
        } else if (src.contains("procedural")) {
            env.sourceKind = EnvironmentSourceKind::ProceduralSky;
        } else if (src.contains("scene")) {
            env.sourceKind = EnvironmentSourceKind::SceneNode;
            env.sceneNode = integer(src["scene"]["node"]);
        } else {
            env.sourceKind = EnvironmentSourceKind::Uniform;
            env.uniformRadiance = rgb(src["uniform"]);
        }
    }
    if (j.contains("samples")) env.samples = integer(j["samples"]);
    env.maps = readGeneratedMapSettings(j); // each kind reads its own (scene/maps/)
    if (j.contains("format")) env.format = parseName(j["format"], path + ".format", kMapFormatNames);
    if (j.contains("background")) {
        const json& b = j["background"];
        Background background;
        if (b.is_string()) {
            background.kind = Background::Kind::Environment;
        } else {
            for (int i = 0; i < 4; ++i) background.color[i] = float(number(b[i]));
        }
        env.background = background;
    }
    return env;
}

Background parseBackgroundOption(const std::string& text, const std::string& what) {
    Background background;
    if (text == "environment") {
        background.kind = Background::Kind::Environment;
        return background;
    }
    std::string numbers = text;
    if (numbers.size() >= 2 && numbers.front() == '[' && numbers.back() == ']') numbers = numbers.substr(1, numbers.size() - 2);
    for (char& c : numbers)
        if (c == ',') c = ' ';
    std::istringstream in(numbers);
    int count = 0;
    double v = 0;
    while (in >> v) {
        if (count == 4 || !std::isfinite(v) || v < 0 || (count == 3 && v > 1)) {
            count = -1;
            break;
        }
        background.color[count++] = float(v);
    }
    if (count != 4 || !in.eof())
        throw InputError(what + ": expected \"environment\" or four linear numbers r,g,b,a (each >= 0, alpha <= 1), got \"" +
                         text + "\"");
    return background;
}

std::string describe(const Background& background) {
    if (background.kind == Background::Kind::Environment) return "environment";
    std::ostringstream out;
    out << "[" << background.color.r << ", " << background.color.g << ", " << background.color.b << ", " << background.color.a
        << "]";
    return out.str();
}

} // namespace obscura::scene
