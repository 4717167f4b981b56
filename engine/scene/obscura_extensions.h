#pragma once
// The OBSCURA_* glTF extensions (shared/scene-format.md, docs/scene-format.md), as typed
// structs, and their parsers. Every parse error names the JSON path and what was expected.
#include <array>
#include <optional>
#include <string>

#include <glm/glm.hpp>
#include <nlohmann/json_fwd.hpp>

namespace obscura::scene {

enum class TexgenMode { None, ObjectLinear, EyeLinear, SphereMap, ReflectionMap, NormalMap };
const char* toString(TexgenMode mode);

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

enum class TextureSourceKind { Texture2D, Cube, Generated };

// The names of the maps the compute passes build (OBSCURA_environment). RayTraced is no map:
// the texel is the scene's colour along the reflected ray, traced per pixel.
// The maps built by compute passes. The first five are what OBSCURA_texgen's "generated" names
// (RayTraced is traced per pixel, no map); the image-based light's four serve the pbr lighting
// mode and are not named in scenes.
enum class GeneratedMap {
    SphereMap,
    CubeMap,
    PhongMap,
    ContourStripes,
    RayTraced,
    IblSource,           // the environment as a mipmapped cube, what the next two are filtered from
    SpecularEnvironment, // GGX-prefiltered, one mip level per roughness step
    Irradiance,          // the diffuse irradiance E / pi
    BrdfTable,           // the split-sum scale and bias over (N.V, roughness)
};
const char* toString(GeneratedMap map);
std::optional<GeneratedMap> generatedMapFromString(const std::string& name);

struct TextureSource {
    TextureSourceKind kind = TextureSourceKind::Texture2D;
    int texture = -1;           // Texture2D: glTF texture index
    std::array<int, 6> faces{}; // Cube: glTF image indices +X -X +Y -Y +Z -Z
    int cubeSampler = -1;       // Cube: optional glTF sampler
    GeneratedMap generated = GeneratedMap::SphereMap;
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

// The maps of the `pbr` lighting mode's image-based light (docs/scene-format.md, "pbr"):
// OBSCURA_environment.imageBasedLight, the defaults where a scene gives none.
struct ImageBasedLightSettings {
    int sourceSize = 128;    // the environment cube the others are filtered from (mipmapped)
    int specularSize = 128;  // the GGX-prefiltered cube, one mip level per roughness step
    int irradianceSize = 32; // the diffuse irradiance cube
    int brdfTableSize = 64;  // the split-sum table over (N.V, roughness)
    int samples = 64;        // importance samples per texel of the specular and irradiance maps
    int brdfSamples = 256;   // importance samples per texel of the BRDF table
};

struct EnvironmentExtension {
    // false where the scene gives no "source" (the parser sets it); needed only by sphereMap,
    // cubeMap and an "environment" background.
    bool hasSource = true;
    EnvironmentSourceKind sourceKind = EnvironmentSourceKind::ProceduralSky;
    int equirectImage = -1;
    std::array<int, 6> cubeFaces{};
    int sceneNode = -1;
    glm::vec3 uniformRadiance{1.0f}; // Uniform: the same linear radiance in every direction
    // Present only when the scene asks for the map; 0 otherwise.
    int sphereMapSize = 0;
    int cubeMapSize = 0;
    int phongMapSize = 0;
    float phongShininess = 32.0f;
    glm::vec3 phongSpecular{1.0f};
    int contourStripesSize = 0;
    float contourStripesWidth = 0.5f;
    int samples = 1; // k: k*k supersamples per texel
    MapFormat format = MapFormat::RGBA16F;
    std::optional<Background> background; // absent: the defaults of the colour mode (render_plan.h)
    ImageBasedLightSettings imageBasedLight;
};
const char* toString(EnvironmentSourceKind kind);

// Parsers. `path` is the JSON path of the object, e.g. "materials[2].extensions.OBSCURA_texgen",
// used in error messages; they throw InputError.
TexgenExtension parseTexgen(const nlohmann::json& j, const std::string& path);
BumpExtension parseBump(const nlohmann::json& j, const std::string& path);
TextureShadingExtension parseTextureShading(const nlohmann::json& j, const std::string& path);
EnvironmentExtension parseEnvironment(const nlohmann::json& j, const std::string& path);

} // namespace obscura::scene
