#pragma once
// The loaded scene, in plain C++ and GLM: what glTF and the OBSCURA_* extensions say,
// flattened for rendering. Knows nothing of Vulkan.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/obscura_extensions.h"

namespace obscura::scene {

// One vertex layout for every mesh; absent attributes get their glTF defaults.
struct Vertex {
    glm::vec3 position{0};
    glm::vec3 normal{0, 0, 1};
    glm::vec2 uv0{0};
    glm::vec4 color{1};
    glm::vec4 tangent{1, 0, 0, 1};
};
static_assert(sizeof(Vertex) == 64);

struct Primitive {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices; // triangle list
    int material = -1;             // -1: the glTF default material
    bool hasTangents = false;
    bool hasVertexColors = false;
    bool hasTexcoords = false;
    glm::vec3 boundsMin{0}, boundsMax{0};
};

struct Mesh {
    std::string name;
    std::vector<Primitive> primitives;
};

struct MeshInstance {
    int mesh = 0;
    int node = 0;
    glm::mat4 world{1};
    // EXT_mesh_gpu_instancing: a node's instances are consecutive in Scene::instances and share
    // `batch` (the index of the first of them), and the renderer draws them with one instanced
    // draw: `nodeWorld` per draw, `local` (the instance's translation, rotation, scale) per
    // instance; world == nodeWorld * local. -1: an ordinary node.
    int batch = -1;
    glm::mat4 nodeWorld{1}, local{1};
};

struct TextureRef {
    int texture = -1; // index into Scene::textures; -1: none
    int texCoord = 0;
    glm::mat3 uvTransform{1}; // KHR_texture_transform
    explicit operator bool() const { return texture >= 0; }
};

enum class AlphaMode { Opaque, Mask, Blend };

struct Material {
    std::string name;
    glm::vec4 baseColorFactor{1};
    TextureRef baseColorTexture;
    float metallic = 1.0f;
    float roughness = 1.0f;
    glm::vec3 emissiveFactor{0};
    TextureRef metallicRoughnessTexture; // B metal, G rough (linear)
    TextureRef normalTexture;
    float normalScale = 1.0f;
    TextureRef occlusionTexture; // R (linear)
    float occlusionStrength = 1.0f;
    TextureRef emissiveTexture;    // sRGB
    float emissiveStrength = 1.0f; // KHR_materials_emissive_strength
    glm::vec3 emissive() const { return emissiveFactor * emissiveStrength; }
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;
    bool unlit = false; // KHR_materials_unlit
    std::optional<TexgenExtension> texgen;
    std::optional<BumpExtension> bump;
    std::optional<TextureShadingExtension> textureShading;
};

struct Image {
    std::string name;
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba8; // 8-bit images (PNG, JPEG)
    std::vector<float> rgba32f; // high dynamic range images (Radiance .hdr)
    bool isHdr() const { return !rgba32f.empty(); }
};

// glTF sampler codes (GL enums), kept as in the file; the renderer maps them to Vulkan.
struct Sampler {
    int magFilter = -1; // -1: unspecified (linear)
    int minFilter = -1; // -1: unspecified (trilinear)
    int wrapS = 10497, wrapT = 10497;
};

struct Texture {
    int image = -1;
    int sampler = -1; // -1: default sampler
};

struct Camera {
    enum class Type { Perspective, Orthographic } type = Type::Perspective;
    std::string name;
    float yfov = 0.8f;
    float aspectRatio = 0.0f; // 0: the output image's
    float znear = 0.1f;
    float zfar = 0.0f; // 0: infinite (perspective only)
    float xmag = 1.0f, ymag = 1.0f;
    glm::mat4 world{1}; // camera-to-world
};

struct Light {
    enum class Type { Directional, Point, Spot } type = Type::Directional;
    glm::vec3 color{1};
    float intensity = 1.0f;
    float range = 0.0f; // 0: infinite
    float innerConeAngle = 0.0f, outerConeAngle = 0.7853982f;
    glm::vec3 position{0};         // world
    glm::vec3 direction{0, 0, -1}; // world, the direction the light travels
};

struct Scene {
    std::filesystem::path source;
    std::vector<Mesh> meshes;
    std::vector<MeshInstance> instances;
    std::vector<Material> materials;
    std::vector<Texture> textures;
    std::vector<Sampler> samplers;
    std::vector<Image> images;
    std::vector<Camera> cameras; // in node order: cameras[0] is "the camera"
    std::vector<Light> lights;   // in node order: lights[0] is "the first light"
    std::optional<EnvironmentExtension> environment;
    // Some OBSCURA_* extension is used (extensionsUsed, or one on a material or the root): the
    // scene is lit in `fragment` mode by default, an ordinary glTF file in `pbr` (render_plan.h).
    bool usesObscuraExtensions = false;
    glm::vec3 boundsMin{0}, boundsMax{0}; // world-space bounds of every instance
    bool hasGeometry() const { return !instances.empty(); }
};

// The material a primitive draws with (-1 is glTF's default material).
const Material& materialOf(const Scene& scene, int index);

} // namespace obscura::scene
