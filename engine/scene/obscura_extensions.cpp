#include "scene/obscura_extensions.h"

#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "util/error.h"

namespace obscura::scene {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw InputError(path + ": " + what); }

void rejectUnknownFields(const json& j, const std::string& path, const std::set<std::string>& known) {
    if (!j.is_object()) fail(path, "expected an object");
    for (const auto& [key, value] : j.items())
        if (!known.count(key) && key != "extras" && key != "extensions") fail(path + "." + key, "unknown field");
}

double number(const json& j, const std::string& path) {
    if (!j.is_number()) fail(path, "expected a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(path, "expected a finite number");
    // The renderer keeps floats: 1e300 is finite here and infinite there.
    if (std::fabs(v) > double(std::numeric_limits<float>::max()))
        fail(path, "expected a finite number (" + j.dump() + " is beyond the float range)");
    return v;
}

int integer(const json& j, const std::string& path, int lo, int hi) {
    if (!j.is_number_integer() && !(j.is_number() && std::floor(j.get<double>()) == j.get<double>()))
        fail(path, "expected an integer");
    const double v = j.get<double>();
    if (v < lo || v > hi)
        fail(path, "expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + j.dump());
    return int(v);
}

std::string string(const json& j, const std::string& path) {
    if (!j.is_string()) fail(path, "expected a string");
    return j.get<std::string>();
}

glm::vec3 rgb(const json& j, const std::string& path) {
    if (!j.is_array() || j.size() != 3) fail(path, "expected [r, g, b]");
    glm::vec3 c;
    for (int i = 0; i < 3; ++i) {
        c[i] = float(number(j[i], path + "[" + std::to_string(i) + "]"));
        if (c[i] < 0) fail(path + "[" + std::to_string(i) + "]", "expected a colour component >= 0");
    }
    return c;
}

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
constexpr EnumName<GeneratedMap> kGeneratedMapNames[] = {{GeneratedMap::SphereMap, "sphereMap"},
                                                         {GeneratedMap::CubeMap, "cubeMap"},
                                                         {GeneratedMap::PhongMap, "phongMap"},
                                                         {GeneratedMap::ContourStripes, "stripes"},
                                                         {GeneratedMap::RayTraced, "rayTraced"}};
constexpr EnumName<GeneratedMap> kImageBasedLightMapNames[] = {{GeneratedMap::IblSource, "iblSource"},
                                                               {GeneratedMap::SpecularEnvironment, "specularEnvironment"},
                                                               {GeneratedMap::Irradiance, "irradiance"},
                                                               {GeneratedMap::BrdfTable, "brdfTable"}};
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

// The string at `path` as one of names[first..]; otherwise an error listing them ("A, B or C",
// each in quotes when `quoted`).
template <class E, size_t N>
E parseName(const json& j, const std::string& path, const EnumName<E> (&names)[N], bool quoted, size_t first = 0) {
    const std::string text = string(j, path);
    if (auto value = valueOf(names, text, first)) return *value;
    std::string expected;
    for (size_t i = first; i < N; ++i) {
        if (i > first) expected += i + 1 == N ? " or " : ", ";
        expected += quoted ? "\"" + std::string(names[i].name) + "\"" : names[i].name;
    }
    fail(path, "expected " + expected + ", got \"" + text + "\"");
}

Combine parseCombine(const json& j, const std::string& path) { return parseName(j, path, kCombineNames, false); }

constexpr int kMaxMapSize = 16384;

int mapSize(const json& parent, const std::string& path) {
    if (!parent.contains("size")) return 256;
    return integer(parent["size"], path + ".size", 1, kMaxMapSize);
}

} // namespace

const char* toString(TexgenMode mode) { return nameOf(kTexgenModeNames, mode); }
const char* toString(Combine combine) { return nameOf(kCombineNames, combine); }
const char* toString(GeneratedMap map) {
    return map >= GeneratedMap::IblSource ? nameOf(kImageBasedLightMapNames, map) : nameOf(kGeneratedMapNames, map);
}
const char* toString(MapFormat format) { return nameOf(kMapFormatNames, format); }
const char* toString(EnvironmentSourceKind kind) { return nameOf(kEnvironmentSourceNames, kind); }

std::optional<GeneratedMap> generatedMapFromString(const std::string& name) { return valueOf(kGeneratedMapNames, name); }

TexgenExtension parseTexgen(const json& j, const std::string& path) {
    rejectUnknownFields(
        j, path,
        {"s", "t", "r", "q", "eyePlaneSpace", "textureMatrix", "texture", "cubeTexture", "generated", "combine", "cubeSpace"});
    TexgenExtension ext;
    const char* names[4] = {"s", "t", "r", "q"};
    ext.coords[0].plane = {1, 0, 0, 0};
    ext.coords[1].plane = {0, 1, 0, 0};
    for (int c = 0; c < 4; ++c) {
        if (!j.contains(names[c])) continue;
        const std::string cpath = path + "." + names[c];
        const json& cj = j[names[c]];
        rejectUnknownFields(cj, cpath, {"mode", "plane"});
        if (!cj.contains("mode")) fail(cpath, "missing \"mode\"");
        const TexgenMode m = parseName(cj["mode"], cpath + ".mode", kTexgenModeNames, false, /*first=*/1); // not NONE
        // GL 2.1, 2.12.4: SPHERE_MAP only for s and t; REFLECTION_MAP and NORMAL_MAP not for q.
        if (m == TexgenMode::SphereMap && c >= 2) fail(cpath + ".mode", "SPHERE_MAP is allowed only for s and t");
        if ((m == TexgenMode::ReflectionMap || m == TexgenMode::NormalMap) && c == 3)
            fail(cpath + ".mode", std::string(toString(m)) + " is allowed only for s, t and r");
        ext.coords[c].mode = m;
        if (cj.contains("plane")) {
            const json& p = cj["plane"];
            if (!p.is_array() || p.size() != 4) fail(cpath + ".plane", "expected [a, b, c, d]");
            for (int i = 0; i < 4; ++i) ext.coords[c].plane[i] = number(p[i], cpath + ".plane[" + std::to_string(i) + "]");
        }
    }
    if (j.contains("eyePlaneSpace"))
        ext.eyePlaneSpace = parseName(j["eyePlaneSpace"], path + ".eyePlaneSpace", kEyePlaneSpaceNames, true);
    if (j.contains("textureMatrix")) {
        const json& m = j["textureMatrix"];
        if (!m.is_array() || m.size() != 16) fail(path + ".textureMatrix", "expected 16 numbers (column-major)");
        for (int i = 0; i < 16; ++i)
            ext.textureMatrix[i / 4][i % 4] = number(m[i], path + ".textureMatrix[" + std::to_string(i) + "]");
    }
    const int sources = int(j.contains("texture")) + int(j.contains("cubeTexture")) + int(j.contains("generated"));
    if (sources != 1)
        fail(path, "expected exactly one of \"texture\", \"cubeTexture\", \"generated\", got " + std::to_string(sources));
    if (j.contains("texture")) {
        const json& t = j["texture"];
        if (!t.is_object() || !t.contains("index")) fail(path + ".texture", "expected { \"index\": N }");
        ext.source.kind = TextureSourceKind::Texture2D;
        ext.source.texture = integer(t["index"], path + ".texture.index", 0, 1 << 30);
    } else if (j.contains("cubeTexture")) {
        const json& t = j["cubeTexture"];
        rejectUnknownFields(t, path + ".cubeTexture", {"faces", "sampler"});
        if (!t.contains("faces") || !t["faces"].is_array() || t["faces"].size() != 6)
            fail(path + ".cubeTexture.faces", "expected six image indices (+X, -X, +Y, -Y, +Z, -Z)");
        ext.source.kind = TextureSourceKind::Cube;
        for (int i = 0; i < 6; ++i)
            ext.source.faces[i] = integer(t["faces"][i], path + ".cubeTexture.faces[" + std::to_string(i) + "]", 0, 1 << 30);
        if (t.contains("sampler")) ext.source.cubeSampler = integer(t["sampler"], path + ".cubeTexture.sampler", 0, 1 << 30);
    } else {
        ext.source.kind = TextureSourceKind::Generated;
        ext.source.generated = parseName(j["generated"], path + ".generated", kGeneratedMapNames, true);
    }
    if (j.contains("combine")) ext.combine = parseCombine(j["combine"], path + ".combine");
    if (j.contains("cubeSpace")) ext.cubeSpace = parseName(j["cubeSpace"], path + ".cubeSpace", kCubeSpaceNames, true);
    return ext;
}

BumpExtension parseBump(const json& j, const std::string& path) {
    rejectUnknownFields(j, path, {"heightTexture", "scale"});
    BumpExtension ext;
    if (!j.contains("heightTexture") || !j["heightTexture"].is_object() || !j["heightTexture"].contains("index"))
        fail(path + ".heightTexture", "expected { \"index\": N }");
    ext.heightTexture = integer(j["heightTexture"]["index"], path + ".heightTexture.index", 0, 1 << 30);
    if (j.contains("scale")) ext.scale = float(number(j["scale"], path + ".scale"));
    return ext;
}

TextureShadingExtension parseTextureShading(const json& j, const std::string& path) {
    rejectUnknownFields(j, path, {"model", "lutSize", "evaluate", "ambient", "diffuse", "specular", "shininess", "combine"});
    TextureShadingExtension ext;
    if (j.contains("model")) ext.model = parseName(j["model"], path + ".model", kShadingModelNames, true);
    if (j.contains("lutSize")) ext.tableSize = integer(j["lutSize"], path + ".lutSize", 2, kMaxMapSize);
    if (j.contains("evaluate")) ext.evaluate = parseName(j["evaluate"], path + ".evaluate", kEvaluateNames, true);
    if (j.contains("ambient")) ext.ambient = rgb(j["ambient"], path + ".ambient");
    if (j.contains("diffuse")) ext.diffuse = rgb(j["diffuse"], path + ".diffuse");
    if (j.contains("specular")) ext.specular = rgb(j["specular"], path + ".specular");
    if (j.contains("shininess")) {
        ext.shininess = float(number(j["shininess"], path + ".shininess"));
        if (ext.shininess < 0 || ext.shininess > 1e4f) fail(path + ".shininess", "expected a number in 0..10000");
    }
    if (j.contains("combine")) ext.combine = parseCombine(j["combine"], path + ".combine");
    return ext;
}

EnvironmentExtension parseEnvironment(const json& j, const std::string& path) {
    rejectUnknownFields(
        j, path, {"source", "sphereMap", "cubeMap", "phongMap", "stripes", "samples", "format", "background", "imageBasedLight"});
    EnvironmentExtension env;
    const std::string spath = path + ".source";
    env.hasSource = j.contains("source");
    if (env.hasSource) {
        const json& src = j["source"];
        if (!src.is_object() || src.size() != 1)
            fail(spath, "expected an object with exactly one of equirect, cubeFaces, procedural, scene, uniform");
        if (src.contains("equirect")) {
            const json& e = src["equirect"];
            if (!e.is_object() || !e.contains("image")) fail(spath + ".equirect", "expected { \"image\": N }");
            env.sourceKind = EnvironmentSourceKind::Equirect;
            env.equirectImage = integer(e["image"], spath + ".equirect.image", 0, 1 << 30);
        } else if (src.contains("cubeFaces")) {
            const json& f = src["cubeFaces"];
            if (!f.is_array() || f.size() != 6) fail(spath + ".cubeFaces", "expected six image indices (+X, -X, +Y, -Y, +Z, -Z)");
            env.sourceKind = EnvironmentSourceKind::CubeFaces;
            for (int i = 0; i < 6; ++i)
                env.cubeFaces[i] = integer(f[i], spath + ".cubeFaces[" + std::to_string(i) + "]", 0, 1 << 30);
        } else if (src.contains("procedural")) {
            const std::string p = string(src["procedural"], spath + ".procedural");
            if (p != "sky") fail(spath + ".procedural", "expected \"sky\", got \"" + p + "\"");
            env.sourceKind = EnvironmentSourceKind::ProceduralSky;
        } else if (src.contains("scene")) {
            const json& s = src["scene"];
            if (!s.is_object() || !s.contains("node")) fail(spath + ".scene", "expected { \"node\": N }");
            env.sourceKind = EnvironmentSourceKind::SceneNode;
            env.sceneNode = integer(s["node"], spath + ".scene.node", 0, 1 << 30);
        } else if (src.contains("uniform")) {
            env.sourceKind = EnvironmentSourceKind::Uniform;
            env.uniformRadiance = rgb(src["uniform"], spath + ".uniform");
            for (int c = 0; c < 3; ++c)
                if (env.uniformRadiance[c] < 0 || env.uniformRadiance[c] > 65504.0f)
                    fail(spath + ".uniform", "expected [r, g, b] linear radiances in 0..65504");
        } else {
            fail(spath, "expected one of equirect, cubeFaces, procedural, scene, uniform");
        }
    }
    // Maps sampled from the environment (and a background showing it) need a source; stripes
    // and the Phong map do not.
    for (const char* map : {"sphereMap", "cubeMap"})
        if (j.contains(map) && !env.hasSource)
            fail(path + "." + map, std::string("the ") + map + " is built from the environment, but " + path +
                                       " has no \"source\" (equirect, cubeFaces, procedural or scene)");
    if (j.contains("sphereMap")) {
        rejectUnknownFields(j["sphereMap"], path + ".sphereMap", {"size"});
        env.sphereMapSize = mapSize(j["sphereMap"], path + ".sphereMap");
    }
    if (j.contains("cubeMap")) {
        rejectUnknownFields(j["cubeMap"], path + ".cubeMap", {"size"});
        env.cubeMapSize = mapSize(j["cubeMap"], path + ".cubeMap");
    }
    if (j.contains("phongMap")) {
        const json& p = j["phongMap"];
        rejectUnknownFields(p, path + ".phongMap", {"size", "shininess", "specular"});
        env.phongMapSize = mapSize(p, path + ".phongMap");
        if (p.contains("shininess")) {
            env.phongShininess = float(number(p["shininess"], path + ".phongMap.shininess"));
            if (env.phongShininess < 0 || env.phongShininess > 1e4f)
                fail(path + ".phongMap.shininess", "expected a number in 0..10000");
        }
        if (p.contains("specular")) env.phongSpecular = rgb(p["specular"], path + ".phongMap.specular");
    }
    if (j.contains("stripes")) {
        const json& s = j["stripes"];
        rejectUnknownFields(s, path + ".stripes", {"size", "width"});
        env.contourStripesSize = mapSize(s, path + ".stripes");
        if (s.contains("width")) {
            env.contourStripesWidth = float(number(s["width"], path + ".stripes.width"));
            if (env.contourStripesWidth < 0 || env.contourStripesWidth > 1)
                fail(path + ".stripes.width", "expected a number in 0..1");
        }
    }
    if (j.contains("samples")) env.samples = integer(j["samples"], path + ".samples", 1, 64);
    if (j.contains("imageBasedLight")) {
        const json& ibl = j["imageBasedLight"];
        const std::string ipath = path + ".imageBasedLight";
        rejectUnknownFields(ibl, ipath,
                            {"sourceSize", "specularSize", "irradianceSize", "brdfTableSize", "samples", "brdfSamples"});
        auto& s = env.imageBasedLight;
        auto field = [&](const char* key, int& out, int lo, int hi) {
            if (ibl.contains(key)) out = integer(ibl[key], ipath + "." + key, lo, hi);
        };
        field("sourceSize", s.sourceSize, 4, 4096);
        field("specularSize", s.specularSize, 4, 4096);
        field("irradianceSize", s.irradianceSize, 1, 1024);
        field("brdfTableSize", s.brdfTableSize, 2, 1024);
        field("samples", s.samples, 1, 4096);
        field("brdfSamples", s.brdfSamples, 1, 65536);
    }
    if (j.contains("format")) env.format = parseName(j["format"], path + ".format", kMapFormatNames, true);
    if (j.contains("background")) {
        const json& b = j["background"];
        const std::string bpath = path + ".background";
        Background background;
        if (b.is_string()) {
            if (b.get<std::string>() != "environment") fail(bpath, "expected [r, g, b, a] or \"environment\", got " + b.dump());
            if (!env.hasSource) fail(bpath, "\"environment\" shows the environment, but " + path + " has no \"source\"");
            background.kind = Background::Kind::Environment;
        } else {
            if (!b.is_array() || b.size() != 4) fail(bpath, "expected [r, g, b, a] (linear) or \"environment\"");
            for (int i = 0; i < 4; ++i) {
                const std::string cpath = bpath + "[" + std::to_string(i) + "]";
                background.color[i] = float(number(b[i], cpath));
                if (background.color[i] < 0 || (i == 3 && background.color[i] > 1))
                    fail(cpath, i == 3 ? "expected an alpha in 0..1" : "expected a colour component >= 0");
            }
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
