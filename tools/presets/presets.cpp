#include "presets.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>

#include <glm/glm.hpp>

#include "default_images.h"
#include "preset_settings.h"
#include "preset_targets.h"
#include "util/error.h"

namespace obscura::presets {
namespace {

constexpr int kRepeat = 10497, kClampToEdge = 33071, kLinear = 9729, kLinearMipmapLinear = 9987;
const std::vector<std::string> kCombines = {"MODULATE", "REPLACE", "DECAL", "ADD"};

Json numbers(std::initializer_list<double> values) {
    Json a = Json::array();
    for (double v : values) a.push_back(v);
    return a;
}
Json numbers(const std::array<double, 3>& v) { return numbers({v[0], v[1], v[2]}); }

Json coordinate(const char* mode) { return Json{{"mode", mode}}; }
Json coordinate(const char* mode, const glm::dvec4& plane) {
    return Json{{"mode", mode}, {"plane", numbers({plane.x, plane.y, plane.z, plane.w})}};
}

// An image file the user named, read whole; a problem is noted (and the bytes left empty).
std::vector<uint8_t> readImageFile(const std::string& path, const std::string& option, SettingsReader& settings) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        settings.error(option, "cannot open the image '" + path + "'");
        return {};
    }
    std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const bool png = bytes.size() >= 8 && bytes[0] == 0x89 && bytes[1] == 'P' && bytes[2] == 'N' && bytes[3] == 'G';
    const bool jpeg = bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF;
    if (!png && !jpeg) {
        settings.error(option, "'" + path + "' is not a PNG or JPEG image (glTF's image formats)");
        return {};
    }
    return bytes;
}

// Width / height of a PNG from its IHDR chunk; 1 for anything else.
double pngAspect(const std::vector<uint8_t>& png) {
    if (png.size() < 24 || png[0] != 0x89) return 1.0;
    auto be32 = [&](size_t at) {
        return double((uint32_t(png[at]) << 24) | (uint32_t(png[at + 1]) << 16) | (uint32_t(png[at + 2]) << 8) | png[at + 3]);
    };
    const double w = be32(16), h = be32(20);
    return w > 0 && h > 0 ? w / h : 1.0;
}

glm::dvec3 toVec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

// The projector's texture matrix: bias * projection * view, as a GL program loads it
// (OpenGL's gluLookAt and gluPerspective; the bias maps clip [-1, 1] to [0, 1] with t flipped,
// since glTF's v runs down the image). Column-major for OBSCURA_texgen.textureMatrix.
Json projectorMatrix(glm::dvec3 eye, glm::dvec3 target, glm::dvec3 up, double fovDegrees, double aspect, double distance) {
    const glm::dvec3 f = glm::normalize(target - eye), s = glm::normalize(glm::cross(f, up)), u = glm::cross(s, f);
    glm::dmat4 view(1.0); // glm is column-major: view[column][row]
    for (int c = 0; c < 3; ++c) {
        view[c][0] = s[c];
        view[c][1] = u[c];
        view[c][2] = -f[c];
    }
    view[3] = glm::dvec4(-glm::dot(s, eye), -glm::dot(u, eye), glm::dot(f, eye), 1.0);
    const double focal = 1.0 / std::tan(glm::radians(fovDegrees) / 2), zNear = distance * 0.01, zFar = distance * 100;
    glm::dmat4 projection(0.0);
    projection[0][0] = focal / aspect;
    projection[1][1] = focal;
    projection[2][2] = (zFar + zNear) / (zNear - zFar);
    projection[2][3] = -1.0;
    projection[3][2] = 2 * zFar * zNear / (zNear - zFar);
    glm::dmat4 bias(1.0);
    bias[0][0] = 0.5, bias[1][1] = -0.5, bias[2][2] = 0.5;
    bias[3] = glm::dvec4(0.5, 0.5, 0.5, 1.0);
    const glm::dmat4 m = bias * projection * view;
    Json out = Json::array();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) out.push_back(std::fabs(m[c][r]) < 1e-12 ? 0.0 : m[c][r]);
    return out;
}

// What one preset writes, decided (and checked) before the document is touched.
struct Plan {
    Json texgen;                // OBSCURA_texgen, or null
    Json textureShading;        // OBSCURA_texture_shading, or null
    Json bump;                  // OBSCURA_bump, or null
    Json environment;           // fields merged into OBSCURA_environment (null: none)
    std::vector<uint8_t> image; // an image to add (bump's height, the projector's)
    std::string imageName;
    int imageWrap = kRepeat;
    bool imageIsEnvironment = false; // the image is the equirect environment source
};

// The environment a chrome preset samples: the scene's source, or the one asked for.
void environmentSource(Plan& plan, const Json& existing, SettingsReader& settings) {
    const bool keep = existing.is_object() && existing.contains("source") && !settings.given("environment");
    if (keep) return;
    const std::string source = settings.text("environment", "sky");
    if (source == "sky") {
        plan.environment["source"] = Json{{"procedural", "sky"}};
    } else {
        plan.image = readImageFile(source, "environment", settings);
        plan.imageName = "environment";
        plan.imageIsEnvironment = true;
    }
}

// A map entry of OBSCURA_environment: the fields given, else the scene's, else the defaults.
void mapEntry(Plan& plan, const Json& existing, const char* map, const Json& fields,
              const std::vector<std::string>& givenFields) {
    Json entry = existing.is_object() && existing.contains(map) && existing[map].is_object() ? existing[map] : Json::object();
    for (const auto& [key, value] : fields.items())
        if (!entry.contains(key) || std::find(givenFields.begin(), givenFields.end(), key) != givenFields.end())
            entry[key] = value;
    plan.environment[map] = entry;
}

Plan planPreset(PresetKind kind, const scene::Scene& scene, const Json& existingEnvironment, SettingsReader& settings) {
    Plan plan;
    plan.environment = Json::object();
    const glm::dvec3 boundsMin = glm::dvec3(scene.boundsMin), boundsMax = glm::dvec3(scene.boundsMax);
    const glm::dvec3 center = (boundsMin + boundsMax) * 0.5;
    const double radius = std::max(glm::length(boundsMax - boundsMin) * 0.5, 1e-6);
    auto combine = [&](const char* fallback) { return settings.choice("combine", fallback, kCombines); };
    auto given = [&](const char* option, const char* field) {
        return settings.given(option) ? std::vector<std::string>{field} : std::vector<std::string>{};
    };
    switch (kind) {
    case PresetKind::ChromeSphere:
    case PresetKind::ChromeCube: {
        const bool sphere = kind == PresetKind::ChromeSphere;
        const int size = settings.integer("map-size", 256, 1, 16384);
        environmentSource(plan, existingEnvironment, settings);
        mapEntry(plan, existingEnvironment, sphere ? "sphereMap" : "cubeMap", Json{{"size", size}}, given("map-size", "size"));
        const char* mode = sphere ? "SPHERE_MAP" : "REFLECTION_MAP";
        plan.texgen = Json{{"s", coordinate(mode)}, {"t", coordinate(mode)}};
        if (!sphere) plan.texgen["r"] = coordinate(mode);
        plan.texgen["generated"] = sphere ? "sphereMap" : "cubeMap";
        plan.texgen["combine"] = combine("REPLACE");
        break;
    }
    case PresetKind::Contours: {
        const auto plane = settings.vec4("plane", {0, 1, 0, 0});
        const glm::dvec3 normal(plane[0], plane[1], plane[2]);
        const double length = glm::length(normal);
        if (settings.given("plane") && !(length > 0)) settings.error("plane", "the normal (A, B, C) is zero");
        const glm::dvec3 unit = length > 0 ? normal / length : glm::dvec3(0, 1, 0);
        const double extent = std::fabs(unit.x) * (boundsMax.x - boundsMin.x) + std::fabs(unit.y) * (boundsMax.y - boundsMin.y) +
                              std::fabs(unit.z) * (boundsMax.z - boundsMin.z);
        const double spacing = settings.number("spacing", extent > 0 ? extent / 10 : 1.0, 0.0, kUnbounded, true);
        const double width = settings.number("line-width", 0.2, 0.0, 1.0);
        const int size = settings.integer("map-size", 256, 1, 16384);
        const double d = length > 0 ? plane[3] / length : 0.0;
        // s = signed distance to the plane in world units / spacing; the stripes texture repeats each unit.
        plan.texgen = Json{{"s", coordinate("EYE_LINEAR", glm::dvec4(unit / spacing, d / spacing))},
                           {"t", coordinate("EYE_LINEAR", glm::dvec4(0, 0, 0, 0.5))},
                           {"eyePlaneSpace", "world"},
                           {"generated", "stripes"},
                           {"combine", combine("MODULATE")}};
        Json stripes{{"size", size}, {"width", width}};
        std::vector<std::string> fields = given("map-size", "size");
        if (settings.given("line-width")) fields.push_back("width");
        mapEntry(plan, existingEnvironment, "stripes", stripes, fields);
        break;
    }
    case PresetKind::TextureShading:
    case PresetKind::Skin: {
        const bool phong = kind == PresetKind::TextureShading;
        plan.textureShading = Json{
            {"model", phong ? "phong" : "seeliger"},
            {"evaluate", settings.choice("evaluate", "fragment", {"vertex", "fragment"})},
            {"lutSize", settings.integer("lut-size", 256, 2, 16384)},
            {"ambient",
             numbers(settings.vec3(
                 "ambient", phong ? std::array<double, 3>{0.1, 0.1, 0.1} : std::array<double, 3>{0.05, 0.03, 0.03}, 0, 65504))},
            {"diffuse",
             numbers(settings.vec3("diffuse", phong ? std::array<double, 3>{0.7, 0.7, 0.7} : std::array<double, 3>{0.9, 0.6, 0.5},
                                   0, 65504))}};
        if (phong) {
            plan.textureShading["specular"] = numbers(settings.vec3("specular", {0.5, 0.5, 0.5}, 0, 65504));
            plan.textureShading["shininess"] = settings.number("shininess", 32, 0, 10000);
        }
        plan.textureShading["combine"] = combine("MODULATE");
        break;
    }
    case PresetKind::PhongMap: {
        Json phongMap{{"size", settings.integer("map-size", 256, 1, 16384)},
                      {"shininess", settings.number("shininess", 60, 0, 10000)},
                      {"specular", numbers(settings.vec3("specular", {1, 1, 1}, 0, 65504))}};
        std::vector<std::string> fields = given("map-size", "size");
        if (settings.given("shininess")) fields.push_back("shininess");
        if (settings.given("specular")) fields.push_back("specular");
        mapEntry(plan, existingEnvironment, "phongMap", phongMap, fields);
        plan.texgen = Json{{"s", coordinate("SPHERE_MAP")},
                           {"t", coordinate("SPHERE_MAP")},
                           {"generated", "phongMap"},
                           {"combine", combine("ADD")}};
        break;
    }
    case PresetKind::Bump: {
        const double scale = settings.number("scale", 0.02 * radius, -kUnbounded, kUnbounded);
        plan.image =
            settings.given("height") ? readImageFile(settings.text("height", ""), "height", settings) : defaultBumpHeightPng();
        plan.imageName = "bump height";
        plan.bump = Json{{"heightTexture", Json::object()}, {"scale", scale}};
        break;
    }
    case PresetKind::Projective: {
        const glm::dvec3 target =
            toVec(settings.vec3("projector-target", {center.x, center.y, center.z}, -kUnbounded, kUnbounded));
        const glm::dvec3 fallbackEye = target + glm::dvec3(0.5, 0.7, 1.6) * (radius * 2.0);
        const glm::dvec3 eye =
            toVec(settings.vec3("projector-position", {fallbackEye.x, fallbackEye.y, fallbackEye.z}, -kUnbounded, kUnbounded));
        const glm::dvec3 up = toVec(settings.vec3("projector-up", {0, 1, 0}, -kUnbounded, kUnbounded));
        const double distance = glm::length(target - eye);
        const double fallbackFov = glm::degrees(2 * std::atan(radius / std::max(distance, 1e-9)));
        const double fov = settings.number("projector-fov", std::clamp(fallbackFov, 1.0, 120.0), 0.0, 180.0, true);
        if (fov >= 180.0) settings.error("projector-fov", "expected a number (exclusive) 0..180 (exclusive), got 180");
        bool ok = true;
        if (!(distance > 0)) {
            settings.error("projector-position", "the projector is at its target");
            ok = false;
        } else if (glm::length(glm::cross(glm::normalize(target - eye), up)) < 1e-6) {
            settings.error("projector-up", "parallel to the direction the projector looks in");
            ok = false;
        }
        plan.image =
            settings.given("image") ? readImageFile(settings.text("image", ""), "image", settings) : defaultProjectorImagePng();
        plan.imageName = "projected image";
        plan.imageWrap = kClampToEdge;
        const double aspect = pngAspect(plan.image);
        // (s, t, r, q) = the world position (planes fixed in the world), then the projector's matrix.
        plan.texgen = Json{{"s", coordinate("EYE_LINEAR", {1, 0, 0, 0})},
                           {"t", coordinate("EYE_LINEAR", {0, 1, 0, 0})},
                           {"r", coordinate("EYE_LINEAR", {0, 0, 1, 0})},
                           {"q", coordinate("EYE_LINEAR", {0, 0, 0, 1})},
                           {"eyePlaneSpace", "world"},
                           {"textureMatrix", ok ? projectorMatrix(eye, target, up, fov, aspect, distance) : Json::array()},
                           {"texture", Json::object()},
                           {"combine", combine("MODULATE")}};
        break;
    }
    }
    return plan;
}

std::string joined(const std::vector<std::string>& items, const std::string& separator) {
    std::string out;
    for (size_t i = 0; i < items.size(); ++i) out += (i ? separator : "") + items[i];
    return out;
}

} // namespace

const std::vector<PresetInfo>& presetTable() {
    static const std::vector<PresetInfo> table = {
        {PresetKind::ChromeSphere,
         "chrome-sphere",
         "chrome by a sphere map of the environment (OBSCURA_texgen SPHERE_MAP)",
         {"environment", "map-size", "combine"}},
        {PresetKind::ChromeCube,
         "chrome-cube",
         "chrome by a cube map of the environment (OBSCURA_texgen REFLECTION_MAP)",
         {"environment", "map-size", "combine"}},
        {PresetKind::Contours,
         "contours",
         "contour lines: black stripes every spacing along a plane's normal (texgen EYE_LINEAR)",
         {"plane", "spacing", "line-width", "map-size", "combine"}},
        {PresetKind::TextureShading,
         "texture-shading",
         "Phong lighting from a 2D table (OBSCURA_texture_shading phong)",
         {"ambient", "diffuse", "specular", "shininess", "lut-size", "evaluate", "combine"}},
        {PresetKind::Skin,
         "skin",
         "Seeliger skin from a 2D table (OBSCURA_texture_shading seeliger)",
         {"ambient", "diffuse", "lut-size", "evaluate", "combine"}},
        {PresetKind::PhongMap,
         "phong-map",
         "the first light's highlight from a sphere map added to the colour (phongMap)",
         {"shininess", "specular", "map-size", "combine"}},
        {PresetKind::Bump, "bump", "Blinn bump mapping from a height image (OBSCURA_bump)", {"height", "scale"}},
        {PresetKind::Projective,
         "projective",
         "an image projected from a projector (texgen EYE_LINEAR in the world, q divide)",
         {"image", "projector-position", "projector-target", "projector-up", "projector-fov", "combine"}},
    };
    return table;
}

const PresetInfo& presetNamed(const std::string& name) {
    std::vector<std::string> names;
    for (const auto& p : presetTable()) {
        if (p.name == name) return p;
        names.push_back(p.name);
    }
    throw InputError("unknown preset '" + name + "' (expected " + joined(names, ", ") + ")");
}

PresetResult applyPreset(GltfDocument& document, const scene::Scene& scene, const PresetRequest& request) {
    const PresetInfo* info = nullptr;
    for (const auto& p : presetTable())
        if (p.kind == request.kind) info = &p;
    std::vector<std::string> errors;
    for (const auto& argument : request.unknownArguments)
        errors.push_back("'" + argument + "': not an argument of obscura-scene apply (--help lists them)");
    for (const auto& [name, value] : request.settings)
        if (std::find(info->options.begin(), info->options.end(), name) == info->options.end())
            errors.push_back("--" + name + ": not a setting of " + info->name + " (it takes " +
                             (info->options.empty() ? std::string("none") : "--" + joined(info->options, ", --")) + ")");
    SettingsReader settings(request.settings, errors);
    Json& root = document.json;
    const Json existingEnvironment = root.contains("extensions") && root["extensions"].contains("OBSCURA_environment")
                                         ? root["extensions"]["OBSCURA_environment"]
                                         : Json();
    Plan plan = planPreset(request.kind, scene, existingEnvironment, settings);
    const ResolvedTargets targets = resolveTargets(root, request.targets, errors);
    if (request.kind == PresetKind::Bump)
        for (const auto& ref : targets.primitives) {
            const Json& primitive = root["meshes"][size_t(ref.mesh)]["primitives"][size_t(ref.primitive)];
            if (!primitive.contains("attributes") || !primitive["attributes"].contains("TEXCOORD_0"))
                errors.push_back("meshes[" + std::to_string(ref.mesh) + "].primitives[" + std::to_string(ref.primitive) + "]" +
                                 (root["meshes"][size_t(ref.mesh)].contains("name")
                                      ? " ('" + root["meshes"][size_t(ref.mesh)]["name"].get<std::string>() + "')"
                                      : std::string()) +
                                 ": bump needs TEXCOORD_0 (dS/du and dS/dv come from it), and the primitive has none");
        }
    if (targets.primitives.empty() && targets.materials.empty() && errors.empty())
        errors.push_back("nothing to apply " + info->name + " to: the file has no meshes");
    if (!errors.empty())
        throw InputError(document.name + ": " + std::to_string(errors.size()) + (errors.size() == 1 ? " problem" : " problems") +
                         " with preset " + info->name + ":\n  " + joined(errors, "\n  "));

    // Everything is checked: write.
    if (!plan.image.empty()) {
        const int image = addImage(document, plan.image, plan.imageName);
        if (plan.imageIsEnvironment) {
            plan.environment["source"] = Json{{"equirect", Json{{"image", image}}}};
        } else {
            const int texture = addTexture(document, image, plan.imageWrap, kLinearMipmapLinear, kLinear);
            if (!plan.bump.is_null()) plan.bump["heightTexture"]["index"] = texture;
            if (!plan.texgen.is_null()) plan.texgen["texture"]["index"] = texture;
        }
    }
    if (!plan.environment.empty()) {
        if (!root.contains("extensions")) root["extensions"] = Json::object();
        Json& environment = root["extensions"]["OBSCURA_environment"];
        if (!environment.is_object()) environment = Json::object();
        for (const auto& [key, value] : plan.environment.items()) environment[key] = value;
        useExtension(document, "OBSCURA_environment");
    }
    PresetResult result;
    result.materials = commitTargets(root, targets);
    for (const int index : result.materials) {
        Json& material = root["materials"][size_t(index)];
        if (!material.contains("extensions")) material["extensions"] = Json::object();
        Json& extensions = material["extensions"];
        // OBSCURA_texgen and OBSCURA_texture_shading both make the one effect texture's coordinates.
        if (!plan.texgen.is_null()) {
            extensions.erase("OBSCURA_texture_shading");
            extensions["OBSCURA_texgen"] = plan.texgen;
        }
        if (!plan.textureShading.is_null()) {
            extensions.erase("OBSCURA_texgen");
            extensions["OBSCURA_texture_shading"] = plan.textureShading;
        }
        if (!plan.bump.is_null()) {
            extensions["OBSCURA_bump"] = plan.bump;
            // Both perturb the normal; the render plan refuses the two together.
            if (material.contains("normalTexture")) {
                material.erase("normalTexture");
                result.notes.push_back("materials[" + std::to_string(index) +
                                       "]: its normalTexture was removed (bump replaces it)");
            }
        }
    }
    if (!plan.texgen.is_null()) useExtension(document, "OBSCURA_texgen");
    if (!plan.textureShading.is_null()) useExtension(document, "OBSCURA_texture_shading");
    if (!plan.bump.is_null()) useExtension(document, "OBSCURA_bump");
    return result;
}

} // namespace obscura::presets
