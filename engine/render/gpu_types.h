#pragma once
// C++ mirrors of the std140 blocks in shaders/common.glsl. Every member is a vec4 or mat4,
// so the C++ and std140 layouts agree without padding rules.
#include <glm/glm.hpp>

namespace obscura {

constexpr int kMaxLights = 8;

struct GpuLight {
    glm::vec4 position{0};      // eye space; w = 0: unit direction towards the light
    glm::vec4 color{0};
    glm::vec4 spotDirection{0}; // w = cos(outer)
    glm::vec4 params{0};        // x = cos(inner), y = range, z = type
};

struct GpuFrameData {
    glm::mat4 view{1};
    glm::mat4 projection{1};
    glm::mat4 viewInverse{1};
    glm::vec4 ambientLight{0};
    GpuLight lights[kMaxLights];
    glm::ivec4 counts{0};
};

struct GpuMaterialData {
    glm::vec4 baseColorFactor{1};
    glm::vec4 emissiveAlphaCutoff{0};
    glm::vec4 specularShininess{0};
    glm::vec4 diffuseMetallic{0};
    glm::mat4 baseColorUvTransform{1};
    glm::vec4 texgenPlanes[4]{};
    glm::mat4 textureMatrix{1};
    glm::vec4 shadingAmbient{0};
    glm::vec4 shadingDiffuse{0};
    glm::vec4 shadingSpecular{0};
    glm::vec4 bumpParams{0};
};

struct GpuDrawData {
    glm::mat4 modelView{1};
    glm::mat4 normalMatrix{1};
};
static_assert(sizeof(GpuDrawData) == 128, "push constants must fit the 128-byte minimum");

// One element of the instance-rate vertex buffer (mesh.vert's inInstance*): the instance's
// transform before the draw's modelView (EXT_mesh_gpu_instancing; identity for ordinary
// nodes) and its inverse transpose for normals (the columns of a mat3, w unused).
struct GpuInstance {
    glm::mat4 local{1};
    glm::vec4 normalColumns[3]{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
};
static_assert(sizeof(GpuInstance) == 112);

} // namespace obscura
