#pragma once
// The OBSCURA_* glTF extensions (shared/scene-format.md, docs/scene-format.md), as typed
// structs, and their parsers. Every parse error names the JSON path and what was expected.
#include <array>
#include <optional>
#include <string>

#include <glm/glm.hpp>
#include <nlohmann/json_fwd.hpp>

#include "scene/generated_map.h"
#include "scene/texgen_mode.h"

namespace obscura::scene {

enum class EyePlaneSpace { Eye, World };
// The space of cube lookups: "world" takes the coordinates from eye to world first
// (T = textureMatrix * R_view^-1), "eye" is GL's own (T = textureMatrix).
enum class CubeSpace { World, Eye };
enum class Combine { Modulate, Replace, Decal, Add };
const char* toString(Combine combine);

struct TexgenCoordinate {
    TexgenMode mode = TexgenMode::None;
    glm::dvec4 plane{0}; // GL's defaults: s (1,0,0,0), t (0,1,0,0), r and q (0,0,0,0)
};

// Where a texgen'd texture comes from: a glTF texture, six glTF images, a map a compute pass
// builds (scene/generated_map.h), or no texture at all: the scene's colour along the reflected
// ray, traced per pixel (OBSCURA_texgen generated "rayTraced").
enum class TextureSourceKind { Texture2D, Cube, Generated, RayTraced };

struct TextureSource {
    TextureSourceKind kind = TextureSourceKind::Texture2D;
    int texture = -1;                                 // Texture2D: glTF texture index
    std::array<int, 6> faces{};                       // Cube: glTF image indices +X -X +Y -Y +Z -Z
    int cubeSampler = -1;                             // Cube: optional glTF sampler
    GeneratedMap generated = GeneratedMap::SphereMap; // Generated only
    bool generatedKind(GeneratedMap kind) const { return this->kind == TextureSourceKind::Generated && generated == kind; }
};

struct TexgenExtension {
    std::array<TexgenCoordinate, 4> coords; // s, t, r, q
    EyePlaneSpace eyePlaneSpace = EyePlaneSpace::Eye;
    glm::dmat4 textureMatrix{1};
    TextureSource source;
    Combine combine = Combine::Modulate;
    CubeSpace cubeSpace = CubeSpace::World;
};

struct BumpExtension {
    int heightTexture = -1;
    float scale = 1.0f;
};

enum class ShadingModel { Phong, Seeliger };
enum class Evaluate { Vertex, Fragment };

struct TextureShadingExtension {
    ShadingModel model = ShadingModel::Phong;
    int tableSize = 256; // the shading table's N x N (JSON "lutSize")
    Evaluate evaluate = Evaluate::Vertex;
    glm::vec3 ambient{0.1f}, diffuse{0.7f}, specular{0.5f};
    float shininess = 32.0f;
    Combine combine = Combine::Modulate;
};

enum class EnvironmentSourceKind { Equirect, CubeFaces, ProceduralSky, SceneNode, Uniform };

// Texel formats of generated maps (an accuracy knob).
enum class MapFormat { RGBA8, RGBA16F, RGBA32F };
const char* toString(MapFormat format);

// What shows where no geometry is drawn: a linear colour, or the environment seen through
// each pixel (the function the maps are built from).
struct Background {
    enum class Kind { Color, Environment };
    Kind kind = Kind::Color;
    glm::vec4 color{0, 0, 0, 1}; // linear; Kind::Color only
    bool operator==(const Background&) const = default;
};
// "environment", or "r,g,b,a" / "[r, g, b, a]" (linear): the --background option; throws
// InputError naming `what` otherwise.
Background parseBackgroundOption(const std::string& text, const std::string& what);
std::string describe(const Background& background);

struct EnvironmentExtension {
    // false where the scene gives no "source" (the parser sets it); needed only by sphereMap,
    // cubeMap and an "environment" background.
    bool hasSource = true;
    EnvironmentSourceKind sourceKind = EnvironmentSourceKind::ProceduralSky;
    int equirectImage = -1;
    std::array<int, 6> cubeFaces{};
    int sceneNode = -1;
    glm::vec3 uniformRadiance{1.0f}; // Uniform: the same linear radiance in every direction
    int samples = 1;                 // k: k*k supersamples per texel of the maps whose kind gives no samples of its own
    MapFormat format = MapFormat::RGBA16F;
    std::optional<Background> background; // absent: the defaults of the colour mode (render_plan.h)
    // Each kind of generated map's settings (scene/generated_map.h), indexed by GeneratedMap.
    std::array<GeneratedMapSettings, kGeneratedMapCount> maps = defaultGeneratedMapSettings();
    const GeneratedMapSettings& map(GeneratedMap kind) const { return maps[size_t(kind)]; }
    GeneratedMapSettings& map(GeneratedMap kind) { return maps[size_t(kind)]; }
    // A scene made in code asks for a map as its "sphereMap": {"size": N} would.
    void request(GeneratedMap kind, int size) { map(kind).requested = true, map(kind).size = size; }
};
// A kind's settings in the scene: its OBSCURA_environment's, else the kind's defaults.
GeneratedMapSettings generatedMapSettings(const std::optional<EnvironmentExtension>& environment, GeneratedMap kind);
// `texgen` made to sample the generated map `kind` as GL would: its source, and the coordinates'
// modes its kind gives (GeneratedMapScene::texgenModes; planes unchanged).
void sampleGeneratedMap(TexgenExtension& texgen, GeneratedMap kind);
const char* toString(EnvironmentSourceKind kind);

// Parsers. `path` is the JSON path of the object, e.g. "materials[2].extensions.OBSCURA_texgen",
// used in error messages; they throw InputError.
TexgenExtension parseTexgen(const nlohmann::json& j, const std::string& path);
BumpExtension parseBump(const nlohmann::json& j, const std::string& path);
TextureShadingExtension parseTextureShading(const nlohmann::json& j, const std::string& path);
EnvironmentExtension parseEnvironment(const nlohmann::json& j, const std::string& path);

} // namespace obscura::scene
